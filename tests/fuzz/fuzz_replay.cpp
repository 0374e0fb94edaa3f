// libFuzzer target: device replay files (*.glove.jsonl) and their decoding
// (raw hid/usb lines through the glove and tracker parsers); a bad line is
// an error naming its line, never a crash.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "puppet/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ms::puppet;
  std::string text(reinterpret_cast<const char*>(data), size);
  auto events = parseReplay(text, "fuzz.glove.jsonl");
  if (!events.ok()) {
    if (events.error().line <= 0 || events.error().message.empty()) std::abort();
    return 0;
  }
  InputDecoder d(fiveDtUltra14Profile(), TrackerProfile{});
  PuppetInput in;
  for (const auto& e : *events) d.apply(e, in);
  if (d.stats().events != (long long)events->size()) std::abort();
  return 0;
}
