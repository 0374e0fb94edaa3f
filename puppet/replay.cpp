#include "puppet/replay.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "motion/file_io.h"

namespace ms::puppet {

std::optional<std::vector<std::uint8_t>> parseHex(std::string_view s) {
  std::vector<std::uint8_t> out;
  int hi = -1;
  for (char c : s) {
    int v;
    if (c >= '0' && c <= '9')
      v = c - '0';
    else if (c >= 'a' && c <= 'f')
      v = c - 'a' + 10;
    else if (c >= 'A' && c <= 'F')
      v = c - 'A' + 10;
    else if (c == ' ' || c == ':' || c == '-' || c == '\t') {
      if (hi >= 0) return std::nullopt;  // separators only between whole bytes
      continue;
    } else {
      return std::nullopt;
    }
    if (hi < 0)
      hi = v;
    else
      out.push_back(std::uint8_t(hi << 4 | v)), hi = -1;
  }
  if (hi >= 0) return std::nullopt;
  return out;
}

std::string toHex(const std::vector<std::uint8_t>& bytes) {
  static const char* d = "0123456789abcdef";
  std::string s;
  s.reserve(bytes.size() * 2);
  for (auto b : bytes) s += d[b >> 4], s += d[b & 15];
  return s;
}

Expected<std::optional<ReplayEvent>> parseReplayLine(std::string_view line, const std::string& file, int lineNo) {
  using nlohmann::json;
  auto bad = [&](const std::string& field, const std::string& msg) { return Error{file, lineNo, field, msg}; };
  if (line.find_first_not_of(" \t\r\n") == std::string_view::npos) return std::optional<ReplayEvent>{};
  json j = json::parse(line, nullptr, false);
  if (j.is_discarded()) return bad("", "not valid JSON");
  if (!j.is_object()) return bad("", "expected a JSON object");
  ReplayEvent e;
  if (!j.contains("t") || !j["t"].is_number() || !std::isfinite(j["t"].get<double>()))
    return bad("t", "expected the time in seconds");
  e.t = j["t"].get<double>();
  auto vec = [&](const json& a, size_t n, const std::string& f, double* out) -> std::optional<Error> {
    if (!a.is_array() || a.size() != n) return bad(f, "expected " + std::to_string(n) + " numbers");
    for (size_t i = 0; i < n; ++i) {
      if (!a[i].is_number() || !std::isfinite(a[i].get<double>()))
        return bad(f + "[" + std::to_string(i) + "]", "expected a finite number");
      out[i] = a[i].get<double>();
    }
    return std::nullopt;
  };
  if (j.contains("fingers")) {
    GloveAngles g{};
    if (auto err = vec(j["fingers"], kGloveAngles, "fingers", g.data())) return *err;
    e.fingers = g;
  }
  if (j.contains("tracker")) {
    const json& tr = j["tracker"];
    if (!tr.is_object()) return bad("tracker", "expected {\"pos\": [x, y, z], \"euler\": [x, y, z]}");
    if (tr.contains("pos")) {
      double v[3];
      if (auto err = vec(tr["pos"], 3, "tracker.pos", v)) return *err;
      e.trackerPos = Vec3{v[0], v[1], v[2]};
    }
    if (tr.contains("euler")) {
      double v[3];
      if (auto err = vec(tr["euler"], 3, "tracker.euler", v)) return *err;
      e.trackerEuler = Vec3{v[0], v[1], v[2]};
    }
    if (!e.trackerPos && !e.trackerEuler) return bad("tracker", "expected pos or euler");
  }
  for (const char* k : {"hid", "usb"}) {
    if (!j.contains(k)) continue;
    if (!j[k].is_string()) return bad(k, "expected a string of hex bytes");
    auto bytes = parseHex(j[k].get_ref<const std::string&>());
    if (!bytes) return bad(k, "expected hex bytes (two digits each)");
    (std::string_view(k) == "hid" ? e.hid : e.usb) = std::move(*bytes);
  }
  if (j.contains("table")) {
    if (!j["table"].is_number_integer() || j["table"].get<long long>() < 0 || j["table"].get<long long>() > 63)
      return bad("table", "expected a table index 0..63");
    e.table = j["table"].get<int>();
  }
  return std::optional<ReplayEvent>(std::move(e));
}

Expected<std::vector<ReplayEvent>> parseReplay(std::string_view text, const std::string& file) {
  std::vector<ReplayEvent> out;
  size_t pos = 0;
  int lineNo = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++lineNo;
    auto e = parseReplayLine(text.substr(pos, end - pos), file, lineNo);
    if (!e) return e.error();
    if (e->has_value()) {
      if (!out.empty() && (*e)->t < out.back().t)
        return Error{file, lineNo, "t", "time goes back (lines must be in time order)"};
      out.push_back(std::move(**e));
    }
    pos = end + 1;
  }
  return out;
}

Expected<std::vector<ReplayEvent>> readReplayFile(const std::string& path) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  return parseReplay(*text, path);
}

std::string replayLine(double t, const PuppetInput& in) {
  nlohmann::json j = {{"t", t},
                      {"fingers", in.fingersDeg},
                      {"tracker",
                       {{"pos", {in.trackerPosCm.x, in.trackerPosCm.y, in.trackerPosCm.z}},
                        {"euler", {in.trackerEulerDeg.x, in.trackerEulerDeg.y, in.trackerEulerDeg.z}}}}};
  if (in.table != 0) j["table"] = in.table;
  return j.dump();
}

void InputDecoder::apply(const ReplayEvent& e, PuppetInput& in) {
  ++stats_.events;
  if (e.fingers) in.fingersDeg = *e.fingers;
  if (e.trackerPos) in.trackerPosCm = *e.trackerPos;
  if (e.trackerEuler) in.trackerEulerDeg = *e.trackerEuler;
  if (e.table >= 0) in.table = e.table;
  if (e.hid) {
    if (parseGloveReportInto(glove_, *e.hid, scratch_)) {
      ++stats_.gloveReports;
      sensors_.swap(scratch_);
      in.fingersDeg = gloveAngles(glove_, sensors_);
    } else {
      ++stats_.gloveReportsSkipped;
    }
  }
  if (e.usb) {
    ++stats_.usbTransfers;
    records_.clear();
    tracker_.feed(*e.usb, records_, true);
    if (!records_.empty()) {
      in.trackerPosCm = records_.back().positionCm;
      in.trackerEulerDeg = records_.back().eulerDeg;
    }
  }
}

DecodeStats InputDecoder::stats() const {
  DecodeStats s = stats_;
  s.tracker = tracker_.stats();
  return s;
}

}  // namespace ms::puppet
