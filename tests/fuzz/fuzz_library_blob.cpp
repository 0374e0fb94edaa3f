// libFuzzer target: decoding a clip stored in the library (motion/library.h
// decodeStoredClip), as a damaged or hostile library file would present it.
// Input: 8 bytes frame time (double), 4 bytes frame count, then the stored
// hierarchy text, a NUL, and the channels blob. A decoded clip must have the
// stated frames and finite values; a refusal must say why.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "motion/library.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 12) return 0;
  double frameTime;
  std::int32_t frames;
  std::memcpy(&frameTime, data, 8);
  std::memcpy(&frames, data + 8, 4);
  std::string rest(reinterpret_cast<const char*>(data + 12), size - 12);
  size_t nul = rest.find('\0');
  std::string hierarchy = rest.substr(0, nul);
  std::string blob = nul == std::string::npos ? std::string() : rest.substr(nul + 1);
  auto c = ms::decodeStoredClip(hierarchy, frameTime, frames, blob, "fuzz.sqlite");
  if (!c) {
    if (c.error().message.empty()) std::abort();
    return 0;
  }
  if (c->frameCount != frames || c->translations.size() != size_t(frames) * c->jointCount()) std::abort();
  for (const auto& q : c->rotations)
    if (!std::isfinite(q.w) || !std::isfinite(q.x)) std::abort();
  return 0;
}
