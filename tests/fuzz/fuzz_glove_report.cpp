// libFuzzer target: glove report parsing (built-in 5DT profiles and a
// little-endian numbered-report profile) and the calibration; a report is
// decoded or refused, the angles stay within [0, max bend].
#include <cstdint>
#include <cstdlib>
#include <span>

#include "puppet/glove_report.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ms::puppet;
  static GloveProfile profiles[3] = {fiveDtUltra14Profile(), fiveDtUltra5Profile(), [] {
                                       GloveProfile p = fiveDtUltra14Profile();
                                       p.reportId = 1;
                                       p.reportSize = 0;
                                       for (auto& s : p.sensors) s.bigEndian = false, s.width = 4, s.isSigned = false;
                                       return p;
                                     }()};
  std::span<const std::uint8_t> bytes(data, size);
  for (const auto& p : profiles) {
    auto v = parseGloveReport(p, bytes);
    if (!v) continue;
    if (v->size() != p.sensors.size()) std::abort();
    for (double a : gloveAngles(p, *v))
      if (!(a >= 0 && a <= p.maxBendDeg)) std::abort();
  }
  return 0;
}
