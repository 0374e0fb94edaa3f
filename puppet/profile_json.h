#pragma once
// The JSON frame shared by the device profiles (glove and tracker): an
// object with "format" and "version" 1, and integer fields in a range.
// Errors name the file and the field.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "motion/error.h"

namespace ms::puppet {

// The profile's JSON object, when it is one of `format`, version 1.
Expected<nlohmann::json> openProfileJson(std::string_view text, const std::string& file, const std::string& format);

// Field `key` of j into `out` when present; an error when it is not an
// integer in [lo, hi]. Absent: nothing changes.
std::optional<Error> readProfileInteger(const nlohmann::json& j, const char* key, int lo, int hi, int& out,
                                        const std::string& file);

}  // namespace ms::puppet
