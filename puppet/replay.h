// Device replay files (`*.glove.jsonl`, docs/CONTRACTS.md): one JSON object
// a line, in time order --
//   {"t": s, "fingers": [10 degrees, thumb first, proximal then middle],
//    "tracker": {"pos": [x, y, z] cm, Y up, "euler": [x, y, z] degrees}}
// or raw device reports {"t": s, "hid": "hex"} / {"t": s, "usb": "hex"},
// parsed by the same code that reads a live device. Optional "table": k
// switches the puppet mapping table. Blank lines are ignored; unknown keys
// are ignored. A bad line is an Error naming the file and line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motion/error.h"
#include "puppet/glove_report.h"
#include "puppet/input.h"
#include "puppet/tracker_record.h"

namespace ms::puppet {

struct ReplayEvent {
  double t = 0;  // seconds
  std::optional<GloveAngles> fingers;
  std::optional<Vec3> trackerPos;    // cm
  std::optional<Vec3> trackerEuler;  // degrees
  std::optional<std::vector<std::uint8_t>> hid, usb;
  int table = -1;  // -1 = unchanged
};

// nullopt for a blank line; an Error for a bad one.
Expected<std::optional<ReplayEvent>> parseReplayLine(std::string_view line, const std::string& fileName, int lineNo);
// Every event of a replay; t must not decrease.
Expected<std::vector<ReplayEvent>> parseReplay(std::string_view text, const std::string& fileName);
Expected<std::vector<ReplayEvent>> readReplayFile(const std::string& path);

// Hex bytes ("0a1b", "0a 1b", "0A:1B"); nullopt when malformed.
std::optional<std::vector<std::uint8_t>> parseHex(std::string_view s);
std::string toHex(const std::vector<std::uint8_t>& bytes);

// One replay line for an input state (the recorder's format).
std::string replayLine(double t, const PuppetInput& in);

// Applies events to the device state: decoded values first from raw reports.
struct DecodeStats {
  long long events = 0;
  long long gloveReports = 0, gloveReportsSkipped = 0;
  long long usbTransfers = 0;
  TrackerParseStats tracker;
};
class InputDecoder {
 public:
  InputDecoder(GloveProfile glove, TrackerProfile tracker) : glove_(std::move(glove)), tracker_(std::move(tracker)) {}
  void apply(const ReplayEvent& e, PuppetInput& in);
  DecodeStats stats() const;
  const GloveProfile& glove() const { return glove_; }
  GloveProfile& glove() { return glove_; }
  // Sensor values (scaled) of the last good glove report; empty before one.
  const std::vector<double>& lastSensors() const { return sensors_; }

 private:
  GloveProfile glove_;
  TrackerStreamParser tracker_;
  DecodeStats stats_;
  std::vector<TrackerRecord> records_;
  std::vector<double> sensors_, scratch_;  // the last good report's sensors; the one being parsed
};

}  // namespace ms::puppet
