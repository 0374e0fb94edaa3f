#include "puppet/profile_json.h"

namespace ms::puppet {

Expected<nlohmann::json> openProfileJson(std::string_view text, const std::string& file, const std::string& format) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error{file, 0, "", "expected a JSON object"};
  if (j.value("format", std::string()) != format) return Error{file, 0, "format", "expected \"" + format + "\""};
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
    return Error{file, 0, "version", "expected 1"};
  return j;
}

std::optional<Error> readProfileInteger(const nlohmann::json& j, const char* key, int lo, int hi, int& out,
                                        const std::string& file) {
  if (!j.contains(key)) return std::nullopt;
  const nlohmann::json& v = j[key];
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
    return Error{file, 0, key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
  out = v.get<int>();
  return std::nullopt;
}

}  // namespace ms::puppet
