#include "sketch/saved_keys.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sketch/json_fields.h"

namespace ms {

namespace {
using namespace sketch_json;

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
    if (!poses[i].is_object()) throw ParseError{pf, "expected an object"};
    const Json& r = array(member(poses[i], "rotations", pf), pf + ".rotations", 4 * size_t(k.joints));
    const Json& t = array(member(poses[i], "translations", pf), pf + ".translations", 3 * size_t(k.joints));
    for (size_t q = 0; q < size_t(k.joints); ++q) {
      const std::string rf = pf + ".rotations";
      Quat v{number(r[4 * q], rf), number(r[4 * q + 1], rf), number(r[4 * q + 2], rf), number(r[4 * q + 3], rf)};
      if (std::abs(std::sqrt(v.w * v.w + v.x * v.x + v.y * v.y + v.z * v.z) - 1) > 1e-3)
        throw ParseError{rf, "expected unit quaternions (w, x, y, z)"};
      k.rotations.push_back(v);
      const std::string tf = pf + ".translations";
      k.translations.push_back({number(t[3 * q], tf), number(t[3 * q + 1], tf), number(t[3 * q + 2], tf)});
    }
  }
  return k;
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
      Json rot = Json::array(), tra = Json::array();
      for (size_t j = 0; j < J; ++j) {
        const Quat& q = k->rotations[i * J + j];
        rot.push_back(q.w), rot.push_back(q.x), rot.push_back(q.y), rot.push_back(q.z);
        const Vec3& t = k->translations[i * J + j];
        tra.push_back(t.x), tra.push_back(t.y), tra.push_back(t.z);
      }
      poses.push_back({{"rotations", std::move(rot)}, {"translations", std::move(tra)}});
    }
    e["keys"] = {{"clip", k->clip},         {"joints", k->joints}, {"max_error", k->maxError},
                 {"selected", k->selected}, {"frames", k->frames}, {"poses", std::move(poses)}};
  }
  return e.empty() ? std::string() : e.dump();
}

std::optional<Expected<SavedKeys>> takeSavedKeys(std::string& extras, const std::string& fileName) {
  return sketch_json::takeBlock<SavedKeys>(extras, "keys", fileName, readSavedKeys);
}

}  // namespace ms
