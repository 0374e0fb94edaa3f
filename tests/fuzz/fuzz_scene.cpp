// libFuzzer target: scene files (nl/scene.h) must never crash, whatever the bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "nl/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  auto s = ms::nl::parseScene(text, "fuzz.scene.json");
  if (s) {
    for (const auto& c : s->characters) (void)s->character(c.name);
    (void)ms::nl::checkCharacterTypes(*s, {"human"}, "fuzz.scene.json");
  } else {
    (void)s.error().str();
  }
  return 0;
}
