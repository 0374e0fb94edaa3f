// libFuzzer target: the sketch document parser; accepted documents must
// serialize and parse back to the same text.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sketch/document.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  auto d = ms::parseSketch(text, "fuzz.msketch.json");
  if (!d.ok()) {
    if (d.error().message.empty()) std::abort();
    return 0;
  }
  (void)ms::validateSketch(*d);
  std::string once = ms::serializeSketch(*d);
  auto back = ms::parseSketch(once, "rt.msketch.json");
  if (!back.ok() || ms::serializeSketch(*back) != once) std::abort();
  return 0;
}
