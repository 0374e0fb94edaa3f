#include "puppet/calibration_store.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "motion/file_io.h"

namespace ms::puppet {

namespace {
constexpr const char* kFormat = "motionsketch.glove_calibration";
constexpr size_t kMaxSensors = 256;
}  // namespace

std::string deviceKey(int vendorId, int productId, const std::string& serial) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04x:%04x:", unsigned(vendorId) & 0xffff, unsigned(productId) & 0xffff);
  return buf + serial;
}

std::string calibrationStorePath() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  std::filesystem::path base;
  if (xdg && *xdg)
    base = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home)
    base = std::filesystem::path(home) / ".config";
  else
    return "";
  return (base / "motionsketch" / "glove_calibration.json").string();
}

Expected<CalibrationStore> parseCalibrationStore(std::string_view text, const std::string& file) {
  auto bad = [&](const std::string& field, const std::string& msg) { return Error{file, 0, field, msg}; };
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return bad("", "not valid JSON");
  if (!j.is_object()) return bad("", "expected a JSON object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != kFormat)
    return bad("format", std::string("expected \"") + kFormat + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<long long>() != 1)
    return bad("version", "expected 1");
  CalibrationStore s;
  if (!j.contains("devices")) return s;
  if (!j["devices"].is_object()) return bad("devices", "expected an object keyed by device");
  for (auto it = j["devices"].begin(); it != j["devices"].end(); ++it) {
    std::string f = "devices." + it.key();
    if (!it->is_object()) return bad(f, "expected {\"flat\": [...], \"fist\": [...]}");
    SensorCalibration c;
    for (const char* k : {"flat", "fist"}) {
      if (!it->contains(k) || !(*it)[k].is_array() || (*it)[k].size() > kMaxSensors)
        return bad(f + "." + k, "expected an array of at most 256 numbers");
      auto& out = std::string_view(k) == "flat" ? c.flat : c.fist;
      for (size_t i = 0; i < (*it)[k].size(); ++i) {
        const auto& v = (*it)[k][i];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          return bad(f + "." + k + "[" + std::to_string(i) + "]", "expected a finite number");
        out.push_back(v.get<double>());
      }
    }
    if (c.flat.size() != c.fist.size()) return bad(f, "flat and fist must have as many values");
    s[it.key()] = std::move(c);
  }
  return s;
}

std::string calibrationStoreToJson(const CalibrationStore& s) {
  nlohmann::json d = nlohmann::json::object();
  for (const auto& [k, c] : s) d[k] = {{"flat", c.flat}, {"fist", c.fist}};
  nlohmann::json j = {{"format", kFormat}, {"version", 1}, {"devices", d}};
  return j.dump(2) + "\n";
}

Expected<CalibrationStore> readCalibrationStore(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return CalibrationStore{};
  auto text = readWholeFile(path, 16 << 20);
  if (!text) return text.error();
  return parseCalibrationStore(*text, path);
}

std::optional<Error> saveDeviceCalibration(const std::string& path, const std::string& key,
                                           const SensorCalibration& c) {
  if (path.empty()) return Error{"", 0, "", "no config folder (set XDG_CONFIG_HOME or HOME)"};
  if (c.flat.size() != c.fist.size()) return Error{path, 0, "devices." + key, "flat and fist differ in length"};
  auto s = readCalibrationStore(path);
  if (!s) return s.error();  // a bad file is not overwritten
  (*s)[key] = c;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  return writeFileAtomic(path, calibrationStoreToJson(*s));
}

std::optional<SensorCalibration> loadDeviceCalibration(const std::string& path, const std::string& key,
                                                       std::string* error) {
  if (path.empty()) return std::nullopt;
  auto s = readCalibrationStore(path);
  if (!s) {
    if (error) *error = s.error().str();
    return std::nullopt;
  }
  auto it = s->find(key);
  if (it == s->end()) return std::nullopt;
  return it->second;
}

}  // namespace ms::puppet
