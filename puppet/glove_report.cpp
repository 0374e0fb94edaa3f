#include "puppet/glove_report.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "puppet/profile_json.h"

namespace ms::puppet {

namespace {

GloveProfile fiveDtBase(const char* name) {
  GloveProfile p;
  p.name = name;
  p.vendorId = 0x5d70;
  p.reportSize = 64;
  for (int i = 0; i < 16; ++i) p.sensors.push_back({2 * i, 2, true, true, 1.0 / 4096});
  p.flat.assign(16, 0.0);
  p.fist.assign(16, 1.0);
  return p;
}

}  // namespace

GloveProfile fiveDtUltra14Profile() {
  // Sensors 0..13: thumb near, far, thumb/index; index near, far, index/middle; ... little near, far.
  GloveProfile p = fiveDtBase("5DT Data Glove 14 Ultra");
  p.fingerSensor = {0, 1, 3, 4, 6, 7, 9, 10, 12, 13};
  return p;
}

GloveProfile fiveDtUltra5Profile() {
  GloveProfile p = fiveDtBase("5DT Data Glove 5 Ultra");
  p.productId = 0x0010;
  p.fingerSensor = {0, 0, 3, 3, 6, 6, 9, 9, 12, 12};  // one sensor per finger drives both its joints
  return p;
}

GloveProfile fiveDtProfileForProduct(int productId) {
  GloveProfile p = (productId & 0x0010) ? fiveDtUltra5Profile() : fiveDtUltra14Profile();
  p.productId = productId;
  if (productId & 0x0001) p.name += " (left)";
  return p;
}

std::optional<std::vector<double>> parseGloveReport(const GloveProfile& p, std::span<const std::uint8_t> report) {
  std::vector<double> v;
  if (!parseGloveReportInto(p, report, v)) return std::nullopt;
  return v;
}

bool parseGloveReportInto(const GloveProfile& p, std::span<const std::uint8_t> report, std::vector<double>& v) {
  if (p.reportId >= 0) {
    if (report.empty() || report[0] != std::uint8_t(p.reportId)) return false;
    report = report.subspan(1);
  }
  if (p.reportSize > 0 && report.size() != size_t(p.reportSize)) return false;
  v.resize(p.sensors.size());
  for (size_t i = 0; i < p.sensors.size(); ++i) {
    const SensorField& f = p.sensors[i];
    if (f.offset < 0 || (f.width != 1 && f.width != 2 && f.width != 4)) return false;
    if (size_t(f.offset) + size_t(f.width) > report.size()) return false;
    std::uint32_t u = 0;
    for (int b = 0; b < f.width; ++b) {
      std::uint32_t byte = report[f.offset + (f.bigEndian ? b : f.width - 1 - b)];
      u = (u << 8) | byte;
    }
    double x;
    if (f.isSigned) {
      int bits = 8 * f.width;
      std::int64_t s = std::int64_t(u);
      if (bits < 64 && (u >> (bits - 1)) & 1u) s -= std::int64_t(1) << bits;
      x = double(s);
    } else {
      x = double(u);
    }
    v[i] = x * f.scale;
  }
  return true;
}

GloveAngles gloveAngles(const GloveProfile& p, const std::vector<double>& sensors) {
  GloveAngles a{};
  for (int k = 0; k < kGloveAngles; ++k) {
    int s = p.fingerSensor[k];
    if (s < 0 || size_t(s) >= sensors.size()) continue;
    double lo = size_t(s) < p.flat.size() ? p.flat[s] : 0.0;
    double hi = size_t(s) < p.fist.size() ? p.fist[s] : 1.0;
    double span = hi - lo;
    double u = std::abs(span) > 1e-12 ? (sensors[s] - lo) / span : 0.0;
    if (!std::isfinite(u)) u = 0;
    a[k] = std::clamp(u, 0.0, 1.0) * p.maxBendDeg;
  }
  return a;
}

void calibrateGlove(GloveProfile& p, const std::vector<double>& flatHand, const std::vector<double>& fistHand) {
  size_t n = p.sensors.size();
  p.flat.resize(n, 0.0);
  p.fist.resize(n, 1.0);
  for (size_t i = 0; i < n && i < flatHand.size() && i < fistHand.size(); ++i) {
    p.flat[i] = flatHand[i];
    p.fist[i] = fistHand[i];
  }
}

Expected<GloveProfile> parseGloveProfile(std::string_view text, const std::string& file) {
  using nlohmann::json;
  Expected<json> opened = openProfileJson(text, file, "motionsketch.glove_profile");
  if (!opened) return opened.error();
  json j = std::move(*opened);
  auto bad = [&](const std::string& field, const std::string& msg) { return Error{file, 0, field, msg}; };
  GloveProfile p;
  auto integer = [&](const char* k, int lo, int hi, int& out) { return readProfileInteger(j, k, lo, hi, out, file); };
  if (j.contains("name") && j["name"].is_string()) p.name = j["name"].get<std::string>();
  for (auto e : {integer("vendor_id", 0, 0xffff, p.vendorId), integer("product_id", 0, 0xffff, p.productId),
                 integer("report_id", -1, 255, p.reportId), integer("report_size", 0, 4096, p.reportSize)})
    if (e) return *e;
  if (!j.contains("sensors") || !j["sensors"].is_array() || j["sensors"].empty() || j["sensors"].size() > 256)
    return bad("sensors", "expected 1 to 256 sensors");
  for (size_t i = 0; i < j["sensors"].size(); ++i) {
    const json& s = j["sensors"][i];
    std::string f = "sensors[" + std::to_string(i) + "]";
    if (!s.is_object()) return bad(f, "expected an object");
    SensorField sf;
    if (!s.contains("offset") || !s["offset"].is_number_integer() || s["offset"].get<long long>() < 0 ||
        s["offset"].get<long long>() > 4096)
      return bad(f + ".offset", "expected a byte offset in [0, 4096]");
    sf.offset = s["offset"].get<int>();
    if (s.contains("width")) {
      if (!s["width"].is_number_integer()) return bad(f + ".width", "expected 1, 2 or 4");
      sf.width = s["width"].get<int>();
      if (sf.width != 1 && sf.width != 2 && sf.width != 4) return bad(f + ".width", "expected 1, 2 or 4");
    }
    if (s.contains("endian")) {
      std::string e = s["endian"].is_string() ? s["endian"].get<std::string>() : "";
      if (e != "big" && e != "little") return bad(f + ".endian", "expected \"big\" or \"little\"");
      sf.bigEndian = e == "big";
    }
    if (s.contains("signed")) {
      if (!s["signed"].is_boolean()) return bad(f + ".signed", "expected true or false");
      sf.isSigned = s["signed"].get<bool>();
    }
    if (s.contains("scale")) {
      if (!s["scale"].is_number() || !std::isfinite(s["scale"].get<double>()))
        return bad(f + ".scale", "expected a finite number");
      sf.scale = s["scale"].get<double>();
    }
    p.sensors.push_back(sf);
  }
  const int n = int(p.sensors.size());
  if (!j.contains("fingers") || !j["fingers"].is_array() || j["fingers"].size() != kGloveAngles)
    return bad("fingers", "expected 10 sensor indices");
  for (int k = 0; k < kGloveAngles; ++k) {
    const json& v = j["fingers"][k];
    if (!v.is_number_integer() || v.get<long long>() < -1 || v.get<long long>() >= n)
      return bad("fingers[" + std::to_string(k) + "]", "expected a sensor index or -1");
    p.fingerSensor[k] = v.get<int>();
  }
  p.flat.assign(n, 0.0);
  p.fist.assign(n, 1.0);
  for (const char* k : {"flat", "fist"}) {
    if (!j.contains(k)) continue;
    if (!j[k].is_array() || int(j[k].size()) != n) return bad(k, "expected one value per sensor");
    for (int i = 0; i < n; ++i) {
      if (!j[k][i].is_number() || !std::isfinite(j[k][i].get<double>()))
        return bad(std::string(k) + "[" + std::to_string(i) + "]", "expected a finite number");
      (std::string_view(k) == "flat" ? p.flat : p.fist)[i] = j[k][i].get<double>();
    }
  }
  if (j.contains("max_bend_deg")) {
    if (!j["max_bend_deg"].is_number() || !(j["max_bend_deg"].get<double>() > 0) ||
        j["max_bend_deg"].get<double>() > 360)
      return bad("max_bend_deg", "expected degrees in (0, 360]");
    p.maxBendDeg = j["max_bend_deg"].get<double>();
  }
  return p;
}

std::string gloveProfileToJson(const GloveProfile& p) {
  nlohmann::json j = {{"format", "motionsketch.glove_profile"},
                      {"version", 1},
                      {"name", p.name},
                      {"vendor_id", p.vendorId},
                      {"product_id", p.productId},
                      {"report_id", p.reportId},
                      {"report_size", p.reportSize},
                      {"fingers", p.fingerSensor},
                      {"flat", p.flat},
                      {"fist", p.fist},
                      {"max_bend_deg", p.maxBendDeg}};
  j["sensors"] = nlohmann::json::array();
  for (const auto& s : p.sensors)
    j["sensors"].push_back({{"offset", s.offset},
                            {"width", s.width},
                            {"endian", s.bigEndian ? "big" : "little"},
                            {"signed", s.isSigned},
                            {"scale", s.scale}});
  return j.dump(2) + "\n";
}

}  // namespace ms::puppet
