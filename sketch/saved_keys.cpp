#include "sketch/saved_keys.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sketch/json_fields.h"

namespace ms {

namespace {
using namespace sketch_json;

constexpr int kMaxSourceFrames = 100000;

Quat unitQuat(const Json& r, size_t q, const std::string& rf) {
  Quat v{number(r[4 * q], rf), number(r[4 * q + 1], rf), number(r[4 * q + 2], rf), number(r[4 * q + 3], rf)};
  if (std::abs(std::sqrt(v.w * v.w + v.x * v.x + v.y * v.y + v.z * v.z) - 1) > 1e-3)
    throw ParseError{rf, "expected unit quaternions (w, x, y, z)"};
  return v;
}

void readVectors(const Json& o, const char* key, const std::string& f, size_t joints, std::vector<Vec3>& to) {
  const std::string vf = f + "." + key;
  const Json& v = array(member(o, key, f), vf, 3 * joints);
  for (size_t q = 0; q < joints; ++q)
    to.push_back({number(v[3 * q], vf), number(v[3 * q + 1], vf), number(v[3 * q + 2], vf)});
}

// One pose: rotations + translations (#joints each).
void readPose(const Json& p, const std::string& pf, size_t joints, std::vector<Quat>& rot, std::vector<Vec3>& tra) {
  if (!p.is_object()) throw ParseError{pf, "expected an object"};
  const Json& r = array(member(p, "rotations", pf), pf + ".rotations", 4 * joints);
  for (size_t q = 0; q < joints; ++q) rot.push_back(unitQuat(r, q, pf + ".rotations"));
  readVectors(p, "translations", pf, joints, tra);
}

// The optional per-key fields of poses[i]: planted flags and the four tangents (all or none, alike for every key).
void readKeyExtras(const Json& p, const std::string& pf, size_t i, SavedKeys& k) {
  const size_t J = size_t(k.joints);
  if (i > 0 && p.contains("planted") == k.planted.empty())
    throw ParseError{pf + ".planted", "expected on every key or on none"};
  if (p.contains("planted")) {
    const Json& pl = array(p["planted"], pf + ".planted", 2);
    for (int s = 0; s < 2; ++s) k.planted.push_back(std::uint8_t(integer(pl[s], pf + ".planted", 0, 1)));
  }
  const bool tangents = p.contains("rotation_out");
  if (i > 0 && tangents != k.hasTangents()) throw ParseError{pf + ".rotation_out", "expected on every key or on none"};
  if (!tangents) return;
  readVectors(p, "rotation_out", pf, J, k.rotationOut);
  readVectors(p, "rotation_in", pf, J, k.rotationIn);
  readVectors(p, "translation_out", pf, J, k.translationOut);
  readVectors(p, "translation_in", pf, J, k.translationIn);
}

void readSource(const Json& j, const std::string& f, SavedKeys& k) {
  if (j.contains("range")) {
    const Json& r = array(j["range"], f + ".range", 2);
    k.rangeFirst = integer(r[0], f + ".range", 0, 1 << 30);
    k.rangeLast = integer(r[1], f + ".range", k.rangeFirst, 1 << 30);
  }
  if (j.contains("mirrored")) {
    if (!j["mirrored"].is_boolean()) throw ParseError{f + ".mirrored", "expected true or false"};
    k.mirrored = j["mirrored"].get<bool>();
  }
  if (!j.contains("source")) return;
  const std::string sf = f + ".source";
  const Json& s = j["source"];
  if (!s.is_object()) throw ParseError{sf, "expected an object"};
  if (k.rangeFirst >= 0 || k.mirrored) throw ParseError{sf, "expected either a source or a range / mirrored, not both"};
  k.sourceFrameTime = number(member(s, "frame_time", sf), sf + ".frame_time");
  if (!(k.sourceFrameTime > 0)) throw ParseError{sf + ".frame_time", "expected a positive time (seconds)"};
  const Json& frames = array(member(s, "frames", sf), sf + ".frames", size_t(-1));
  if (frames.size() < 2 || frames.size() > size_t(kMaxSourceFrames))
    throw ParseError{sf + ".frames", "expected 2.." + std::to_string(kMaxSourceFrames) + " frames"};
  for (size_t i = 0; i < frames.size(); ++i)
    readPose(frames[i], sf + ".frames[" + std::to_string(i) + "]", size_t(k.joints), k.sourceRotations,
             k.sourceTranslations);
  if (k.frames.back() >= int(frames.size()))
    throw ParseError{f + ".frames", "expected key frames within the source's " + std::to_string(frames.size())};
}

SavedKeys readSavedKeys(const Json& j) {
  const std::string f = "keys";
  if (!j.is_object()) throw ParseError{f, "expected an object"};
  SavedKeys k;
  const Json& clip = member(j, "clip", f);
  if (!clip.is_string() || clip.get_ref<const std::string&>().empty())
    throw ParseError{f + ".clip", "expected a clip name"};
  k.clip = clip.get<std::string>();
  k.joints = integer(member(j, "joints", f), f + ".joints", 1, 100000);
  k.maxError = number(member(j, "max_error", f), f + ".max_error");
  if (k.maxError <= 0) throw ParseError{f + ".max_error", "expected a positive distance (cm)"};
  const Json& frames = array(member(j, "frames", f), f + ".frames", size_t(-1));
  if (frames.size() < 1) throw ParseError{f + ".frames", "expected at least one key"};
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::string ff = f + ".frames[" + std::to_string(i) + "]";
    k.frames.push_back(integer(frames[i], ff, 0, 1 << 30));
    if (i > 0 && k.frames[i] <= k.frames[i - 1]) throw ParseError{ff, "expected frames that increase"};
  }
  k.selected = integer(member(j, "selected", f), f + ".selected", 0, long(k.frames.size()) - 1);
  const Json& poses = array(member(j, "poses", f), f + ".poses", k.frames.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    const std::string pf = f + ".poses[" + std::to_string(i) + "]";
    readPose(poses[i], pf, size_t(k.joints), k.rotations, k.translations);
    readKeyExtras(poses[i], pf, i, k);
  }
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw ParseError{f + ".name", "expected a string"};
    k.name = j["name"].get<std::string>();
  }
  if (j.contains("tangents")) {
    if (!j["tangents"].is_string() || (j["tangents"] != "fitted" && j["tangents"] != "captured-sides"))
      throw ParseError{f + ".tangents", "expected \"fitted\" or \"captured-sides\""};
    k.tangents = j["tangents"].get<std::string>();
  }
  readSource(j, f, k);
  if (k.rangeFirst >= 0 && k.frames.back() > k.rangeLast - k.rangeFirst)
    throw ParseError{f + ".range", "expected a range holding every key frame"};
  return k;
}

Json vectors(const std::vector<Vec3>& v, size_t from, size_t count) {
  Json a = Json::array();
  for (size_t j = from; j < from + count; ++j) a.push_back(v[j].x), a.push_back(v[j].y), a.push_back(v[j].z);
  return a;
}

Json pose(const std::vector<Quat>& r, const std::vector<Vec3>& t, size_t from, size_t count) {
  Json rot = Json::array();
  for (size_t j = from; j < from + count; ++j)
    rot.push_back(r[j].w), rot.push_back(r[j].x), rot.push_back(r[j].y), rot.push_back(r[j].z);
  return {{"rotations", std::move(rot)}, {"translations", vectors(t, from, count)}};
}
}  // namespace

std::string extrasWithSavedKeys(const std::string& extras, const SavedKeys* k) {
  Json e = extras.empty() ? Json::object() : Json::parse(extras, nullptr, false);
  if (!e.is_object()) e = Json::object();
  e.erase("keys");
  if (k) {
    Json poses = Json::array();
    const size_t J = size_t(k->joints);
    for (size_t i = 0; i < k->frames.size(); ++i) {
      Json p = pose(k->rotations, k->translations, i * J, J);
      if (k->planted.size() == 2 * k->frames.size()) p["planted"] = {k->planted[2 * i], k->planted[2 * i + 1]};
      if (k->hasTangents()) {
        p["rotation_out"] = vectors(k->rotationOut, i * J, J);
        p["rotation_in"] = vectors(k->rotationIn, i * J, J);
        p["translation_out"] = vectors(k->translationOut, i * J, J);
        p["translation_in"] = vectors(k->translationIn, i * J, J);
      }
      poses.push_back(std::move(p));
    }
    Json o = {{"clip", k->clip},         {"joints", k->joints}, {"max_error", k->maxError},
              {"selected", k->selected}, {"frames", k->frames}, {"poses", std::move(poses)}};
    if (!k->name.empty()) o["name"] = k->name;
    if (!k->tangents.empty()) o["tangents"] = k->tangents;
    if (k->rangeFirst >= 0) o["range"] = {k->rangeFirst, k->rangeLast};
    if (k->mirrored) o["mirrored"] = true;
    if (k->carriesSource()) {
      Json frames = Json::array();
      for (int f = 0; f < k->sourceFrames(); ++f)
        frames.push_back(pose(k->sourceRotations, k->sourceTranslations, size_t(f) * J, J));
      o["source"] = {{"frame_time", k->sourceFrameTime}, {"frames", std::move(frames)}};
    }
    e["keys"] = std::move(o);
  }
  return e.empty() ? std::string() : e.dump();
}

std::optional<Expected<SavedKeys>> takeSavedKeys(std::string& extras, const std::string& fileName) {
  return sketch_json::takeBlock<SavedKeys>(extras, "keys", fileName, readSavedKeys);
}

}  // namespace ms
