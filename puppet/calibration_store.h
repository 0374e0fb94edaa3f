// Glove calibrations saved per device (flat hand and fist sensor values,
// puppet/glove_report.h), in one small JSON file in the user's config folder:
//   $XDG_CONFIG_HOME/motionsketch/glove_calibration.json (else ~/.config/...)
//   {"format": "motionsketch.glove_calibration", "version": 1,
//    "devices": {"5d70:0011:SN123": {"flat": [..], "fist": [..]}, "virtual": {...}}}
// Keys: "vendor:product:serial" in hex (serial may be empty), "virtual", or
// "replay:" + the replay file's path. Written atomically; a bad file is an
// Error naming the file and field.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motion/error.h"

namespace ms::puppet {

struct SensorCalibration {
  std::vector<double> flat, fist;  // one value per sensor (scaled units), same length
};
using CalibrationStore = std::map<std::string, SensorCalibration>;

std::string deviceKey(int vendorId, int productId, const std::string& serial);  // "5d70:0011:SN123"
// The file's path from XDG_CONFIG_HOME / HOME; empty when neither is set.
std::string calibrationStorePath();

Expected<CalibrationStore> parseCalibrationStore(std::string_view text, const std::string& fileName);
std::string calibrationStoreToJson(const CalibrationStore& s);
// A missing file is an empty store.
Expected<CalibrationStore> readCalibrationStore(const std::string& path);
// Reads the file (if any), sets `key`, writes it back atomically (folders created).
std::optional<Error> saveDeviceCalibration(const std::string& path, const std::string& key, const SensorCalibration& c);
// The saved calibration of `key`, if the file has one (a bad file reads as none; error set).
std::optional<SensorCalibration> loadDeviceCalibration(const std::string& path, const std::string& key,
                                                       std::string* error = nullptr);

}  // namespace ms::puppet
