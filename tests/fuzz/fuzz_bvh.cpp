// libFuzzer target: the BVH parser must reject or accept any bytes without
// crashing, hanging or leaking; accepted files must be self-consistent and
// survive a write/read round trip.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "motion/bvh.h"
#include "motion/forward_kinematics.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto d = ms::parseBvh(text, "fuzz.bvh");
  if (!d.ok()) {
    if (d.error().message.empty() || d.error().line <= 0) std::abort();
    return 0;
  }
  if (d->channels.size() != size_t(d->frameCount) * size_t(d->skeleton->channelCount())) std::abort();
  if (d->frameCount <= 64 && d->skeleton->jointCount() <= 64) {
    ms::Clip c = ms::clipFromChannels(d->skeleton, d->frameTime, d->frameCount, d->channels);
    (void)ms::clipPositions(c);
    auto back = ms::parseBvh(ms::writeBvh(c), "rt.bvh");
    if (!back.ok() || back->frameCount != d->frameCount) std::abort();
  }
  return 0;
}
