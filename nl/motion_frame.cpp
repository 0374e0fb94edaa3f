#include "nl/motion_frame.h"

#include <algorithm>

namespace ms::nl {

namespace {
using nlohmann::json;

json rangeJson(const Range& r) { return r.set ? json::array({r.lo, r.hi}) : json(nullptr); }
json roleJson(const RoleSpec& r) {
  if (!r.present) return nullptr;
  return {{"kind", r.kind},
          {"ref", r.ref.empty() ? json(nullptr) : json(r.ref)},
          {"size", rangeJson(r.size)},
          {"weight", rangeJson(r.weight)}};
}

bool readRange(const json& j, Range& r) {
  if (j.is_null()) return true;
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) return false;
  r.set = true;
  r.lo = j[0].get<double>();
  r.hi = j[1].get<double>();
  return r.lo <= r.hi;
}
bool readRole(const json& j, RoleSpec& r) {
  if (j.is_null()) return true;
  if (!j.is_object()) return false;
  r.present = true;
  r.kind = j.value("kind", std::string("any"));
  if (j.contains("ref") && j["ref"].is_string()) r.ref = j["ref"].get<std::string>();
  return readRange(j.value("size", json(nullptr)), r.size) && readRange(j.value("weight", json(nullptr)), r.weight);
}
}  // namespace

const CharacterType* MotionDatabase::character(const std::string& name) const {
  for (const auto& c : characters)
    if (c.name == name) return &c;
  return nullptr;
}

std::vector<std::string> MotionDatabase::lineage(const std::string& type) const {
  std::vector<std::string> out;
  std::string t = type;
  while (!t.empty() && std::find(out.begin(), out.end(), t) == out.end()) {
    const CharacterType* c = character(t);
    if (!c) break;
    out.push_back(t);
    t = c->base;
  }
  return out;
}

std::vector<std::string> MotionDatabase::typeNames() const {
  std::vector<std::string> out;
  for (const auto& c : characters) out.push_back(c.name);
  return out;
}

bool MotionDatabase::hasVerb(const std::string& verb) const {
  for (const auto& f : frames)
    if (std::find(f.verbs.begin(), f.verbs.end(), verb) != f.verbs.end()) return true;
  return false;
}

int MotionDatabase::indexOf(const std::string& id) const {
  for (size_t i = 0; i < frames.size(); ++i)
    if (frames[i].id == id) return int(i);
  return -1;
}

json motionFrameToJson(const MotionFrame& f) {
  json j = {{"id", f.id},
            {"clip", f.clip},
            {"agent", f.agent},
            {"verbs", f.verbs},
            {"instrument", roleJson(f.instrument)},
            {"target", roleJson(f.target)},
            {"initial_posture", postureName(f.initialPosture)},
            {"final_posture", postureName(f.finalPosture)},
            {"adverbs", f.adverbs},
            {"cooperative", f.cooperative},
            {"cooperative_default", f.cooperativeDefault.empty() ? json(nullptr) : json(f.cooperativeDefault)},
            {"weights", json::array()},
            {"duration", f.duration},
            {"clip_start", f.clipStart},
            {"travel", {f.travelForward, f.travelLeft}},
            {"turn_deg", f.turnDeg},
            {"locomotion", f.locomotion},
            {"user", f.userDefined}};
  for (double w : f.weights) j["weights"].push_back(w);
  if (f.contact)
    j["contact"] = {{"type", f.contact->type},
                    {"time", f.contact->time},
                    {"end_effector", f.contact->endEffector},
                    {"vertical", f.contact->vertical},
                    {"horizontal", f.contact->horizontal},
                    {"vertical_range", rangeJson(f.contact->verticalRange)}};
  else
    j["contact"] = nullptr;
  return j;
}

Expected<MotionFrame> motionFrameFromJson(const json& j, const std::string& where) {
  auto bad = [&](const std::string& field, const std::string& msg) -> Expected<MotionFrame> {
    return Error{"", 0, where + "." + field, msg};
  };
  if (!j.is_object()) return Error{"", 0, where, "expected an object"};
  MotionFrame f;
  try {
    f.id = j.at("id").get<std::string>();
    f.clip = j.value("clip", std::string());
    f.agent = j.value("agent", std::string("human"));
    f.verbs = j.at("verbs").get<std::vector<std::string>>();
    if (f.verbs.empty()) return bad("verbs", "empty");
    if (!readRole(j.value("instrument", json(nullptr)), f.instrument)) return bad("instrument", "malformed");
    if (!readRole(j.value("target", json(nullptr)), f.target)) return bad("target", "malformed");
    auto ip = postureFromName(j.value("initial_posture", std::string("standing")));
    auto fp = postureFromName(j.value("final_posture", std::string("standing")));
    if (!ip) return bad("initial_posture", "expected standing, sitting or lying");
    if (!fp) return bad("final_posture", "expected standing, sitting or lying");
    f.initialPosture = *ip;
    f.finalPosture = *fp;
    f.adverbs = j.value("adverbs", std::vector<std::string>{});
    f.cooperative = j.value("cooperative", std::vector<std::string>{});
    if (j.contains("cooperative_default") && j["cooperative_default"].is_string())
      f.cooperativeDefault = j["cooperative_default"].get<std::string>();
    if (j.contains("weights")) {
      auto w = j["weights"].get<std::vector<double>>();
      if (w.size() != 7) return bad("weights", "expected 7 numbers (w0..w6 of eq. 1)");
      std::copy(w.begin(), w.end(), f.weights);
    }
    f.duration = j.value("duration", 0.0);
    f.clipStart = j.value("clip_start", 0.0);
    if (j.contains("travel")) {
      auto t = j["travel"].get<std::vector<double>>();
      if (t.size() != 2) return bad("travel", "expected [forward, left]");
      f.travelForward = t[0];
      f.travelLeft = t[1];
    }
    f.turnDeg = j.value("turn_deg", 0.0);
    f.locomotion = j.value("locomotion", false);
    f.userDefined = j.value("user", false);
    if (j.contains("contact") && !j["contact"].is_null()) {
      const json& c = j["contact"];
      Contact k;
      k.type = c.at("type").get<std::string>();
      if (k.type != "hold" && k.type != "release" && k.type != "hit")
        return bad("contact.type", "expected hold, release or hit");
      k.time = c.value("time", 0.0);
      k.endEffector = c.value("end_effector", std::string("r_wrist"));
      k.vertical = c.value("vertical", 0.0);
      k.horizontal = c.value("horizontal", 0.0);
      if (!readRange(c.value("vertical_range", json(nullptr)), k.verticalRange))
        return bad("contact.vertical_range", "malformed");
      f.contact = k;
    }
  } catch (const json::exception& e) {
    return Error{"", 0, where, e.what()};
  }
  return f;
}

std::vector<CharacterType> defaultCharacters() {
  return {{"human", "", {}},      {"man", "human", {}},   {"woman", "human", {}}, {"child", "human", {}},
          {"elder", "human", {}}, {"giant", "human", {}}, {"thug", "human", {}}};
}

}  // namespace ms::nl
