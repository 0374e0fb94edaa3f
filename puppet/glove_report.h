// Data-glove HID reports: a profile says where each sensor sits in a report
// (byte offset, width, byte order, sign, scale) and which sensor drives each
// of the ten glove angles; parsing is a pure function over the bytes.
//
// Built-in: the 5DT Data Glove Ultra family (DEVICES.md: vendor 0x5d70,
// 64-byte reports of 16 signed 16-bit big-endian values scaled by 1/4096;
// the 5-sensor glove uses values 0, 3, 6, 9, 12, the 14-sensor glove 0..13).
// Profile file (`*.glove-profile.json`):
//   {"format": "motionsketch.glove_profile", "version": 1, "name": "...",
//    "vendor_id": 23920, "product_id": 0, "report_id": -1, "report_size": 64,
//    "sensors": [{"offset": 0, "width": 2, "endian": "big", "signed": true, "scale": 0.000244140625}, ...],
//    "fingers": [10 sensor indices, thumb first, proximal then middle; -1 = none],
//    "flat": [per sensor], "fist": [per sensor], "max_bend_deg": 90}
// A sensor value v (after scale) maps to (v - flat) / (fist - flat) * max_bend_deg, clamped to [0, max_bend].
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "motion/error.h"
#include "puppet/mapping_table.h"

namespace ms::puppet {

struct SensorField {
  int offset = 0;  // byte offset in the report (after the report id byte, if the profile has one)
  int width = 2;   // 1, 2 or 4 bytes
  bool bigEndian = true;
  bool isSigned = true;
  double scale = 1.0 / 4096;
};

struct GloveProfile {
  std::string name;
  int vendorId = 0, productId = 0;  // 0 = any (matching in enumeration only)
  int reportId = -1;                // first byte must equal this and is skipped; -1 = unnumbered reports
  int reportSize = 0;               // exact size required when > 0 (after the id); else at least the fields' end
  std::vector<SensorField> sensors;
  std::array<int, kGloveAngles> fingerSensor{};  // sensor index per glove angle, -1 = none (angle 0)
  std::vector<double> flat, fist;                // calibration per sensor (scaled units)
  double maxBendDeg = 90;
};

GloveProfile fiveDtUltra14Profile();
GloveProfile fiveDtUltra5Profile();
// The built-in profile for a 5DT product id (bit 0x0010 set = 5 sensors).
GloveProfile fiveDtProfileForProduct(int productId);

Expected<GloveProfile> parseGloveProfile(std::string_view text, const std::string& fileName);
std::string gloveProfileToJson(const GloveProfile& p);

// Sensor values (scaled) of one report; nullopt when it is too short, of the
// wrong size or id. Never reads outside `report`.
std::optional<std::vector<double>> parseGloveReport(const GloveProfile& p, std::span<const std::uint8_t> report);
// The same into `out` (resized to the sensor count; no allocation once it has the room); false as nullopt above
// (out then holds no meaningful values).
bool parseGloveReportInto(const GloveProfile& p, std::span<const std::uint8_t> report, std::vector<double>& out);
// The ten glove angles (degrees) from sensor values, through the calibration.
GloveAngles gloveAngles(const GloveProfile& p, const std::vector<double>& sensors);

// Calibration from a flat hand and a fist (sensor values of each).
void calibrateGlove(GloveProfile& p, const std::vector<double>& flatHand, const std::vector<double>& fistHand);

}  // namespace ms::puppet
