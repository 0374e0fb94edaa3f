#include "puppet/tracker_record.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "puppet/profile_json.h"

namespace ms::puppet {

namespace {

constexpr int kHeader = 8;

float readF32(const std::uint8_t* p) {
  std::uint32_t u =
      std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
void writeF32(std::vector<std::uint8_t>& out, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(u >> (8 * i)));
}

bool tagAt(const TrackerProfile& p, const std::uint8_t* b) {
  for (const auto& t : p.tags)
    if (t.size() == 2 && b[0] == std::uint8_t(t[0]) && b[1] == std::uint8_t(t[1])) return true;
  return false;
}

int neededPayload(const TrackerProfile& p) {
  int n = 0;
  if (p.positionOffset >= 0) n = std::max(n, p.positionOffset + 12);
  if (p.eulerOffset >= 0) n = std::max(n, p.eulerOffset + 12);
  return n;
}

}  // namespace

void TrackerStreamParser::feed(std::span<const std::uint8_t> bytes, std::vector<TrackerRecord>& out, bool transferEnd) {
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
  parse(out, false, transferEnd);
}

void TrackerStreamParser::parse(std::vector<TrackerRecord>& out, bool atEnd, bool transferEnd) {
  size_t i = 0;
  const size_t n = buf_.size();
  const int need = neededPayload(profile_);
  while (i + 2 <= n) {
    if (!tagAt(profile_, &buf_[i])) {
      ++i, ++stats_.bytesSkipped;
      continue;
    }
    if (i + kHeader > n) {
      if (!atEnd) break;  // wait for the rest of the header
      ++i, ++stats_.bytesSkipped;
      continue;
    }
    const std::uint8_t* h = &buf_[i];
    int size = int(h[6]) | int(h[7]) << 8;
    if (size > profile_.maxPayload || size < need) {
      ++stats_.badRecords;
      ++i, ++stats_.bytesSkipped;  // a tag by chance: resynchronise after it
      continue;
    }
    if (i + kHeader + size_t(size) > n) {
      if (!atEnd) break;    // wait for the payload
      ++stats_.badRecords;  // truncated at the end of the stream
      ++i, ++stats_.bytesSkipped;
      continue;
    }
    // A tag met by chance in the data is told from a record by what follows: the next record's
    // tag (after an optional CR/LF) or the end of the stream; until that is known, wait.
    size_t e = i + kHeader + size_t(size);
    for (int k = 0; k < 2 && e < n && (buf_[e] == '\r' || buf_[e] == '\n'); ++k) ++e;
    if (e + 2 > n && !atEnd && !(transferEnd && e == n)) break;
    if (e + 2 <= n && !tagAt(profile_, &buf_[e])) {
      ++stats_.badRecords;
      ++i, ++stats_.bytesSkipped;
      continue;
    }
    const std::uint8_t* pl = h + kHeader;
    TrackerRecord r;
    r.station = h[2];
    float pos[3] = {0, 0, 0}, eul[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      if (profile_.positionOffset >= 0) pos[k] = readF32(pl + profile_.positionOffset + 4 * k);
      if (profile_.eulerOffset >= 0) eul[k] = readF32(pl + profile_.eulerOffset + 4 * k);
    }
    bool finite = true;
    for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(pos[k]) && std::isfinite(eul[k]);
    if (!finite || std::abs(pos[0]) > 1e6f || std::abs(pos[1]) > 1e6f || std::abs(pos[2]) > 1e6f) {
      ++stats_.badRecords;
      i += kHeader + size;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      r.positionCm[k] = profile_.positionSign[k] * pos[profile_.positionAxis[k]] * profile_.positionScale;
      r.eulerDeg[k] = profile_.eulerSign[k] * eul[profile_.eulerAxis[k]];
    }
    i += kHeader + size;
    if (profile_.station != 0 && r.station != profile_.station) continue;
    ++stats_.records;
    out.push_back(r);
  }
  buf_.erase(buf_.begin(), buf_.begin() + std::ptrdiff_t(i));
  if (buf_.size() > 65536) {  // never grow without bound on a stream of garbage
    stats_.bytesSkipped += (long long)buf_.size();
    buf_.clear();
  }
}

void TrackerStreamParser::finish(std::vector<TrackerRecord>& out) {
  parse(out, true, true);
  if (!buf_.empty()) {
    ++stats_.badRecords;
    stats_.bytesSkipped += (long long)buf_.size();
    buf_.clear();
  }
}

std::vector<TrackerRecord> parseTrackerRecords(const TrackerProfile& p, std::span<const std::uint8_t> bytes,
                                               TrackerParseStats* stats) {
  TrackerStreamParser parser(p);
  std::vector<TrackerRecord> out;
  parser.feed(bytes, out);
  parser.finish(out);
  if (stats) *stats = parser.stats();
  return out;
}

void toDeviceAxes(const TrackerProfile& p, Vec3 posCm, Vec3 eulerDeg, std::array<float, 3>& pos,
                  std::array<float, 3>& euler) {
  pos = {0, 0, 0}, euler = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    double s = p.positionScale != 0 ? p.positionScale : 1;
    pos[p.positionAxis[k]] = float(posCm[k] / (p.positionSign[k] * s));
    euler[p.eulerAxis[k]] = float(eulerDeg[k] / p.eulerSign[k]);
  }
}

std::vector<std::uint8_t> encodeTrackerRecord(const TrackerProfile& p, int station, const std::array<float, 3>& pos,
                                              const std::array<float, 3>& euler) {
  int size = std::max(neededPayload(p), 24);
  std::vector<std::uint8_t> fields(size, 0);
  auto put = [&](int off, const std::array<float, 3>& v) {
    if (off < 0) return;
    std::vector<std::uint8_t> tmp;
    for (float f : v) writeF32(tmp, f);
    std::copy(tmp.begin(), tmp.end(), fields.begin() + off);
  };
  put(p.positionOffset, pos);
  put(p.eulerOffset, euler);
  std::string tag = p.tags.empty() ? "LY" : p.tags[0];
  std::vector<std::uint8_t> out = {std::uint8_t(tag[0]),      std::uint8_t(tag[1]),   std::uint8_t(station), 0x43, 0, 0,
                                   std::uint8_t(size & 0xff), std::uint8_t(size >> 8)};
  out.reserve(out.size() + fields.size());
  for (std::uint8_t b : fields) out.push_back(b);
  return out;
}

Expected<TrackerProfile> parseTrackerProfile(std::string_view text, const std::string& file) {
  using nlohmann::json;
  Expected<json> opened = openProfileJson(text, file, "motionsketch.tracker_profile");
  if (!opened) return opened.error();
  json j = std::move(*opened);
  auto bad = [&](const std::string& field, const std::string& msg) { return Error{file, 0, field, msg}; };
  TrackerProfile p;
  if (j.contains("name") && j["name"].is_string()) p.name = j["name"].get<std::string>();
  if (j.contains("tags")) {
    if (!j["tags"].is_array() || j["tags"].empty()) return bad("tags", "expected two-letter tags");
    p.tags.clear();
    for (const auto& t : j["tags"]) {
      if (!t.is_string() || t.get<std::string>().size() != 2) return bad("tags", "expected two-letter tags");
      p.tags.push_back(t.get<std::string>());
    }
  }
  auto integer = [&](const char* k, int lo, int hi, int& out) { return readProfileInteger(j, k, lo, hi, out, file); };
  for (auto e : {integer("vendor_id", 0, 0xffff, p.vendorId), integer("product_id", 0, 0xffff, p.productId),
                 integer("station", 0, 255, p.station), integer("position_offset", -1, 4096, p.positionOffset),
                 integer("euler_offset", -1, 4096, p.eulerOffset), integer("max_payload", 1, 65535, p.maxPayload)})
    if (e) return *e;
  if (j.contains("position_scale")) {
    if (!j["position_scale"].is_number() || !std::isfinite(j["position_scale"].get<double>()) ||
        j["position_scale"].get<double>() == 0)
      return bad("position_scale", "expected a non-zero number (cm per device unit)");
    p.positionScale = j["position_scale"].get<double>();
  }
  for (auto [key, axis, sign] : {std::tuple{"position_axes", &p.positionAxis, &p.positionSign},
                                 std::tuple{"euler_axes", &p.eulerAxis, &p.eulerSign}}) {
    if (!j.contains(key)) continue;
    const json& a = j[key];
    if (!a.is_array() || a.size() != 3)
      return bad(key, "expected three signed device axes like [\"+y\", \"-z\", \"+x\"]");
    for (int k = 0; k < 3; ++k) {
      std::string s = a[k].is_string() ? a[k].get<std::string>() : "";
      if (s.size() != 2 || (s[0] != '+' && s[0] != '-') || s[1] < 'x' || s[1] > 'z')
        return bad(std::string(key) + "[" + std::to_string(k) + "]", "expected \"+x\", \"-y\", ...");
      (*axis)[k] = s[1] - 'x';
      (*sign)[k] = s[0] == '-' ? -1 : 1;
    }
  }
  if (p.maxPayload < neededPayload(p)) return bad("max_payload", "smaller than the fields it must hold");
  return p;
}

}  // namespace ms::puppet
