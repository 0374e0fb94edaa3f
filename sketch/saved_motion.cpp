#include "sketch/saved_motion.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sketch/json_fields.h"

namespace ms {

namespace {

using namespace sketch_json;


std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

Json cameraJson(const SavedCamera& c) {
  return {{"rotation", {c.rotation.w, c.rotation.x, c.rotation.y, c.rotation.z}},
          {"scale", c.scale},
          {"offset", {c.offset.x, c.offset.y}}};
}

std::uint64_t hexNumber(const Json& v, const std::string& field) {
  if (!v.is_string()) throw ParseError{field, "expected a hexadecimal string"};
  const std::string& s = v.get_ref<const std::string&>();
  if (s.empty() || s.size() > 16) throw ParseError{field, "expected 1 to 16 hexadecimal digits"};
  std::uint64_t x = 0;
  for (char c : s) {
    int d = c >= '0' && c <= '9'   ? c - '0'
            : c >= 'a' && c <= 'f' ? c - 'a' + 10
            : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                   : -1;
    if (d < 0) throw ParseError{field, "expected hexadecimal digits"};
    x = x * 16 + std::uint64_t(d);
  }
  return x;
}

// A unit quaternion as written (within rounding), else an error.
Quat unitQuat(const Json& arr, size_t at, const std::string& field) {
  Quat q{number(arr[at], field), number(arr[at + 1], field), number(arr[at + 2], field), number(arr[at + 3], field)};
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (std::abs(n - 1) > 1e-3) throw ParseError{field, "expected unit quaternions (w, x, y, z)"};
  return q;
}

SavedCamera readCamera(const Json& c, const std::string& field) {
  if (!c.is_object()) throw ParseError{field, "expected an object"};
  SavedCamera cam;
  cam.rotation = unitQuat(array(member(c, "rotation", field), field + ".rotation", 4), 0, field + ".rotation");
  cam.scale = number(member(c, "scale", field), field + ".scale");
  if (cam.scale <= 0) throw ParseError{field + ".scale", "expected a positive number"};
  const Json& o = array(member(c, "offset", field), field + ".offset", 2);
  cam.offset = {number(o[0], field + ".offset"), number(o[1], field + ".offset")};
  return cam;
}

SavedMotion readSavedMotion(const Json& j) {
  const std::string f = "motion";
  if (!j.is_object()) throw ParseError{f, "expected an object"};
  SavedMotion m;
  const Json& clip = member(j, "clip", f);
  if (!clip.is_string() || clip.get_ref<const std::string&>().empty())
    throw ParseError{f + ".clip", "expected a clip name"};
  m.clip = clip.get<std::string>();
  m.startFrame = integer(member(j, "start_frame", f), f + ".start_frame", 0, 1 << 30);
  m.endFrame = integer(member(j, "end_frame", f), f + ".end_frame", 0, 1 << 30);
  if (m.endFrame - m.startFrame < 2) throw ParseError{f + ".end_frame", "expected at least 2 frames after start_frame"};
  if (auto it = j.find("mirrored"); it != j.end()) {
    if (!it->is_boolean()) throw ParseError{f + ".mirrored", "expected true or false"};
    m.mirrored = it->get<bool>();
  }
  if (auto it = j.find("closing_laid_out"); it != j.end()) {
    if (!it->is_boolean()) throw ParseError{f + ".closing_laid_out", "expected true or false"};
    m.closingLaidOut = it->get<bool>();
  }
  if (auto it = j.find("retimed_frames"); it != j.end())
    m.retimedFrames = integer(*it, f + ".retimed_frames", 2, 1 << 30);
  m.skeletonHash = hexNumber(member(j, "skeleton_hash", f), f + ".skeleton_hash");
  m.joints = integer(member(j, "joints", f), f + ".joints", 1, 100000);
  m.lowPassHz = number(member(j, "low_pass_hz", f), f + ".low_pass_hz");
  if (m.lowPassHz < 0) throw ParseError{f + ".low_pass_hz", "expected 0 or more"};
  m.sketchKey = hexNumber(member(j, "sketch_key", f), f + ".sketch_key");
  m.camera = readCamera(member(j, "camera", f), f + ".camera");
  m.refinedCamera = readCamera(member(j, "refined_camera", f), f + ".refined_camera");
  const Json& pj = array(member(j, "position_joints", f), f + ".position_joints", size_t(-1));
  if (pj.size() > size_t(m.joints)) throw ParseError{f + ".position_joints", "more than the joints"};
  for (size_t k = 0; k < pj.size(); ++k) {
    if (!pj[k].is_string())
      throw ParseError{f + ".position_joints[" + std::to_string(k) + "]", "expected a joint name"};
    m.positionJoints.push_back(pj[k].get<std::string>());
  }
  const int n = m.frameCount();
  const Json& frames = array(member(j, "frames", f), f + ".frames", size_t(n));
  // (No reserve from the counts claimed: the arrays read bound the memory.)
  for (int i = 0; i < n; ++i) {
    const std::string ff = f + ".frames[" + std::to_string(i) + "]";
    if (!frames[i].is_object()) throw ParseError{ff, "expected an object"};
    const Json& r = array(member(frames[i], "rotations", ff), ff + ".rotations", 4 * size_t(m.joints));
    for (int k = 0; k < m.joints; ++k) m.rotations.push_back(unitQuat(r, 4 * size_t(k), ff + ".rotations"));
    const Json& p = array(member(frames[i], "positions", ff), ff + ".positions", 3 * m.positionJoints.size());
    for (size_t k = 0; k < m.positionJoints.size(); ++k)
      m.positions.push_back({number(p[3 * k], ff + ".positions"), number(p[3 * k + 1], ff + ".positions"),
                             number(p[3 * k + 2], ff + ".positions")});
  }
  if (auto it = j.find("line_times"); it != j.end()) {
    const Json& lt = array(*it, f + ".line_times", size_t(-1));
    for (size_t k = 0; k < lt.size(); ++k) {
      const std::string lf = f + ".line_times[" + std::to_string(k) + "]";
      if (!lt[k].is_object()) throw ParseError{lf, "expected an object"};
      SavedLineTime t;
      const Json& fromLast = member(lt[k], "from_last", lf);
      if (!fromLast.is_boolean()) throw ParseError{lf + ".from_last", "expected true or false"};
      t.fromLast = fromLast.get<bool>();
      const Json& arc = array(member(lt[k], "arc", lf), lf + ".arc", size_t(-1));
      if (!arc.empty() && arc.size() != size_t(n))
        throw ParseError{lf + ".arc", "expected " + std::to_string(n) + " values (one per frame) or none"};
      for (const Json& a : arc) t.arc.push_back(number(a, lf + ".arc"));
      m.lineTimes.push_back(std::move(t));
    }
  }
  if (auto it = j.find("refined_for"); it != j.end()) {
    auto d = parseSketch(it->dump(), "");
    if (!d)
      throw ParseError{f + ".refined_for" + (d.error().field.empty() ? "" : "." + d.error().field), d.error().message};
    m.refinedFor = std::move(*d);
  }
  return m;
}

}  // namespace

std::string extrasWithSavedMotion(const std::string& extras, const SavedMotion* m) {
  Json e = extras.empty() ? Json::object() : Json::parse(extras, nullptr, false);
  if (!e.is_object()) e = Json::object();
  e.erase("motion");
  if (m) {
    Json frames = Json::array();
    const size_t J = size_t(m->joints), P = m->positionJoints.size();
    for (int f = 0; f < m->frameCount(); ++f) {
      Json rot = Json::array(), pos = Json::array();
      for (size_t j = 0; j < J; ++j) {
        const Quat& q = m->rotations[f * J + j];
        rot.push_back(q.w), rot.push_back(q.x), rot.push_back(q.y), rot.push_back(q.z);
      }
      for (size_t k = 0; k < P; ++k) {
        const Vec3& p = m->positions[f * P + k];
        pos.push_back(p.x), pos.push_back(p.y), pos.push_back(p.z);
      }
      frames.push_back({{"rotations", std::move(rot)}, {"positions", std::move(pos)}});
    }
    Json lines = Json::array();
    for (const SavedLineTime& t : m->lineTimes) {
      Json arc = Json::array();
      for (double a : t.arc) arc.push_back(std::isfinite(a) ? a : 0.0);  // a shown motion's timing has no NaN
      lines.push_back({{"from_last", t.fromLast}, {"arc", std::move(arc)}});
    }
    e["motion"] = {{"clip", m->clip},
                   {"start_frame", m->startFrame},
                   {"end_frame", m->endFrame},
                   {"skeleton_hash", hex(m->skeletonHash)},
                   {"joints", m->joints},
                   {"low_pass_hz", m->lowPassHz},
                   {"sketch_key", hex(m->sketchKey)},
                   {"camera", cameraJson(m->camera)},
                   {"refined_camera", cameraJson(m->refinedCamera)},
                   {"position_joints", m->positionJoints},
                   {"frames", std::move(frames)},
                   {"line_times", std::move(lines)}};
    if (m->mirrored) e["motion"]["mirrored"] = true;  // absent: false (files before it)
    if (m->closingLaidOut) e["motion"]["closing_laid_out"] = true;  // absent: false
    if (m->retimedFrames > 0) e["motion"]["retimed_frames"] = m->retimedFrames;  // absent: not retimed
    if (m->refinedFor) e["motion"]["refined_for"] = Json::parse(serializeSketch(*m->refinedFor));
  }
  return e.empty() ? std::string() : e.dump();
}

std::optional<Expected<SavedMotion>> takeSavedMotion(std::string& extras, const std::string& fileName) {
  return sketch_json::takeBlock<SavedMotion>(extras, "motion", fileName, readSavedMotion);
}

}  // namespace ms
