// Reading the sketch file's optional blocks (`motion`, `keys`): typed fields
// that throw a ParseError naming the field, and taking a block out of the
// document's unknown top-level keys. Internal to sketch/.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "motion/error.h"

namespace ms::sketch_json {

using Json = nlohmann::json;

struct ParseError {
  std::string field, message;
};

inline const Json& member(const Json& o, const char* key, const std::string& field) {
  auto it = o.find(key);
  if (it == o.end()) throw ParseError{field + "." + key, "missing"};
  return *it;
}

inline double number(const Json& v, const std::string& field) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw ParseError{field, "expected a finite number"};
  return v.get<double>();
}

inline int integer(const Json& v, const std::string& field, long long lo, long long hi) {
  if (!v.is_number_integer()) throw ParseError{field, "expected an integer"};
  const auto x = v.get<long long>();
  if (x < lo || x > hi)
    throw ParseError{field, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi)};
  return int(x);
}

// An array of `size` values (size_t(-1): any size).
inline const Json& array(const Json& v, const std::string& field, size_t size) {
  if (!v.is_array()) throw ParseError{field, "expected an array"};
  if (size != size_t(-1) && v.size() != size)
    throw ParseError{field, "expected " + std::to_string(size) + " values, found " + std::to_string(v.size())};
  return v;
}

// Block `key` of the unknown top-level keys (taken out of `extras`), read by
// read(json) -> T; none when absent; a ParseError becomes an Error naming
// fileName and the field.
template <class T, class Read>
std::optional<Expected<T>> takeBlock(std::string& extras, const char* key, const std::string& fileName, Read read) {
  if (extras.empty()) return std::nullopt;
  Json e = Json::parse(extras, nullptr, false);
  if (!e.is_object() || !e.contains(key)) return std::nullopt;
  Json j = std::move(e[key]);
  e.erase(key);
  extras = e.empty() ? std::string() : e.dump();
  try {
    return Expected<T>(read(j));
  } catch (const ParseError& p) {
    return Expected<T>(Error{fileName, 0, p.field, p.message});
  }
}

}  // namespace ms::sketch_json
