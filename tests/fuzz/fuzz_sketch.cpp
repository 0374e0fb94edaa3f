// libFuzzer target: the sketch document parser, and the motion and the key
// poses saved with a sketch (sketch/saved_motion.h, saved_keys.h) in its extras; accepted documents and
// motions must serialize and parse back to the same text.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sketch/document.h"
#include "sketch/saved_keys.h"
#include "sketch/saved_motion.h"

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
  auto motion = ms::takeSavedMotion(d->extras, "fuzz.msketch.json");
  if (motion && !motion->ok() && motion->error().message.empty()) std::abort();
  if (motion && motion->ok()) {
    const std::string saved = ms::extrasWithSavedMotion(d->extras, &**motion);
    std::string again = saved;
    auto reread = ms::takeSavedMotion(again);
    if (!reread || !reread->ok() || ms::extrasWithSavedMotion(again, &**reread) != saved) std::abort();
  }
  auto keys = ms::takeSavedKeys(d->extras, "fuzz.msketch.json");
  if (keys && !keys->ok() && keys->error().message.empty()) std::abort();
  if (keys && keys->ok()) {
    const std::string saved = ms::extrasWithSavedKeys(d->extras, &**keys);
    std::string again = saved;
    auto reread = ms::takeSavedKeys(again);
    if (!reread || !reread->ok() || ms::extrasWithSavedKeys(again, &**reread) != saved) std::abort();
  }
  return 0;
}
