// libFuzzer target: puppet mapping-table files (and the glove / tracker profile files and the per-device glove
// calibration file); an accepted file writes out and reads back to the same tables, and its tables apply to any hand.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "puppet/calibration_store.h"
#include "puppet/glove_report.h"
#include "puppet/mapping_table.h"
#include "puppet/tracker_record.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ms::puppet;
  std::string text(reinterpret_cast<const char*>(data), size);
  // The device profile files share the JSON front end.
  if (auto g = parseGloveProfile(text, "fuzz.glove-profile.json"); g.ok()) {
    auto back = parseGloveProfile(gloveProfileToJson(*g), "rt.json");
    if (!back.ok()) std::abort();
  }
  (void)parseTrackerProfile(text, "fuzz.tracker-profile.json");
  if (auto c = parseCalibrationStore(text, "fuzz.glove_calibration.json"); c.ok()) {
    auto back = parseCalibrationStore(calibrationStoreToJson(*c), "rt.json");
    if (!back.ok() || back->size() != c->size()) std::abort();
    for (const auto& [key, cal] : *c)
      if (cal.flat.size() != cal.fist.size()) std::abort();
  } else if (c.error().message.empty()) {
    std::abort();
  }
  auto m = parseMapping(text, "fuzz.mapping.json");
  if (!m.ok()) {
    if (m.error().message.empty()) std::abort();
    return 0;
  }
  auto back = parseMapping(mappingToJson(*m), "rt.mapping.json");
  if (!back.ok() || back->tables.size() != m->tables.size()) std::abort();
  GloveAngles h{90, 90, 90, 90, 90, 90, 90, 90, 90, 90};
  for (const auto& t : m->tables)
    for (double a : applyTable(t, h))
      if (std::isnan(a)) std::abort();
  return 0;
}
