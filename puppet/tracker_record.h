// 6-DOF tracker binary records (Polhemus Liberty / Patriot class, DEVICES.md):
// an 8-byte header -- two-letter tag, station, command, error, reserved,
// uint16 little-endian payload size -- then little-endian float32 fields.
// A profile says which tags are accepted and where position and orientation
// sit in the payload; the stream parser resynchronises on the tag, so
// garbage and truncated records are counted and skipped.
//
// Axis mapping into motionsketch's frame (cm, Y up, Euler degrees x = pitch,
// y = heading, z = roll) is per profile; the defaults are *unconfirmed* on a
// real device (Polhemus: X forward, Z down; O*,2,4 = position, azimuth-elevation-roll).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "motion/error.h"
#include "motion/math.h"

namespace ms::puppet {

struct TrackerProfile {
  std::string name = "Polhemus Liberty/Patriot binary (O*,2,4,1)";
  int vendorId = 0x0f44, productId = 0;  // 0 = any
  std::vector<std::string> tags = {"LY", "PA", "LU"};
  int station = 0;                                  // 0 = every station
  int positionOffset = 0;                           // payload byte offset of 3 float32; -1 = none
  int eulerOffset = 12;                             // payload byte offset of 3 float32 degrees; -1 = none
  double positionScale = 1.0;                       // cm per device unit (2.54 for inches)
  std::array<int, 3> positionAxis = {1, 2, 0};      // our x, y, z take device axis ...
  std::array<double, 3> positionSign = {1, -1, 1};  // ... times this sign
  std::array<int, 3> eulerAxis = {1, 0, 2};         // our pitch, heading, roll take device angle ...
  std::array<double, 3> eulerSign = {1, -1, 1};
  int maxPayload = 512;  // larger sizes are taken as garbage
};

Expected<TrackerProfile> parseTrackerProfile(std::string_view text, const std::string& fileName);

struct TrackerRecord {
  int station = 0;
  Vec3 positionCm;
  Vec3 eulerDeg;  // x pitch, y heading, z roll
};

struct TrackerParseStats {
  long long records = 0;       // good records
  long long badRecords = 0;    // a tag with an impossible size, short payload or non-finite values
  long long bytesSkipped = 0;  // bytes dropped while resynchronising
};

// Incremental parser over a byte stream (bulk transfers may split records).
class TrackerStreamParser {
 public:
  explicit TrackerStreamParser(TrackerProfile p = {}) : profile_(std::move(p)) {}
  // Appends every complete record in `bytes` (plus what was buffered) to `out`. A record is given
  // once the next one's tag follows it, or (transferEnd) when it ends exactly where the transfer
  // ends, as a device's bulk transfer does.
  void feed(std::span<const std::uint8_t> bytes, std::vector<TrackerRecord>& out, bool transferEnd = false);
  // End of stream: the records still buffered (a record is only given once what follows it is
  // known), then drops and counts what is left.
  void finish(std::vector<TrackerRecord>& out);
  const TrackerParseStats& stats() const { return stats_; }
  const TrackerProfile& profile() const { return profile_; }

 private:
  void parse(std::vector<TrackerRecord>& out, bool atEnd, bool transferEnd);
  TrackerProfile profile_;
  std::vector<std::uint8_t> buf_;
  TrackerParseStats stats_;
};

// One whole buffer, for tests and fuzzing.
std::vector<TrackerRecord> parseTrackerRecords(const TrackerProfile& p, std::span<const std::uint8_t> bytes,
                                               TrackerParseStats* stats = nullptr);
// The bytes of one record as a device sends it (position cm, Euler degrees in the device's axes).
std::vector<std::uint8_t> encodeTrackerRecord(const TrackerProfile& p, int station, const std::array<float, 3>& pos,
                                              const std::array<float, 3>& euler);
// Inverse of the profile's axis mapping: our frame to the device's.
void toDeviceAxes(const TrackerProfile& p, Vec3 posCm, Vec3 eulerDeg, std::array<float, 3>& pos,
                  std::array<float, 3>& euler);

}  // namespace ms::puppet
