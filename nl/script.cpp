#include "nl/script.h"

#include <chrono>

#include "nl/understand.h"

namespace ms::nl {

namespace {
using nlohmann::json;
json nameOrNull(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }
json vec(Vec3 v) { return json::array({v.x, v.y, v.z}); }
double ms(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
}  // namespace

Expected<std::unique_ptr<ScriptEngine>> ScriptEngine::create() {
  auto p = LinkParser::open();
  if (!p) return p.error();
  auto l = Lexicon::open();
  if (!l) return l.error();
  std::unique_ptr<ScriptEngine> e(new ScriptEngine());
  e->parser_ = *p;
  e->lexicon_ = *l;
  return e;
}

Expected<ScriptResult> ScriptEngine::run(const std::string& text, const Scene& sceneIn, const MotionDatabase& db,
                                         const std::string& sceneFile, const ScheduleOptions& options) const {
  ScriptResult r;
  r.scene = sceneIn;
  if (!r.scene.implicit)
    if (auto err = checkCharacterTypes(r.scene, db.typeNames(), sceneFile)) {
      // A type the hierarchy lacks: the character is still animated, as the base character.
      for (auto& c : r.scene.characters)
        if (!db.character(c.type)) {
          r.warnings.push_back(err->file + ": character \"" + c.name + "\" has type \"" + c.type +
                               "\", not in the hierarchy; taken as \"human\"");
          c.type = "human";
        }
    }
  auto t0 = std::chrono::steady_clock::now();
  UnderstandOptions uo;
  uo.knownMotion = [&db](const std::string& v) { return db.hasVerb(v); };
  uo.sceneFile = sceneFile;
  auto u = understandScript(text, r.scene, *parser_, *lexicon_, uo);
  if (!u) return u.error();
  r.understanding = std::move(*u);
  auto t1 = std::chrono::steady_clock::now();
  r.schedule = scheduleScript(r.understanding, r.scene, db, lexicon_.get(), options);
  auto t2 = std::chrono::steady_clock::now();
  r.parseMs = ms(t0, t1);
  r.scheduleMs = ms(t1, t2);
  return r;
}

json queryFrameToJson(const QueryFrame& q) {
  return {{"id", q.id},
          {"agent", q.agent},
          {"verb", q.verb},
          {"target", nameOrNull(q.target)},
          {"target_kind", nameOrNull(q.targetKind)},
          {"instrument", nameOrNull(q.instrument)},
          {"instrument_from", q.instrument.empty() ? json(nullptr) : json(q.instrumentHeld ? "held" : "text")},
          {"adverbs", q.adverbs},
          {"body_part", nameOrNull(q.bodyPart)},
          {"sentence", q.sentence},
          {"words", q.words},
          {"chars", {q.charBegin, q.charEnd}}};
}

json scriptResultToJson(const ScriptResult& r, const MotionDatabase& db) {
  json out;
  out["query_frames"] = json::array();
  for (const auto& q : r.understanding.frames) out["query_frames"].push_back(queryFrameToJson(q));
  out["constraints"] = json::array();
  for (const auto& c : r.schedule.constraints) {
    if (c.type == ConstraintType::serial)
      out["constraints"].push_back({{"type", "serial"}, {"before", c.a}, {"after", c.b}, {"rule", c.rule}});
    else
      out["constraints"].push_back({{"type", "sync"}, {"a", c.a}, {"b", c.b}, {"offset", c.offset}, {"rule", c.rule}});
  }
  out["process_order"] = r.schedule.processOrder;
  out["timetable"] = json::array();
  for (const auto& e : r.schedule.entries) {
    json j = {{"character", e.character},
              {"verb", e.verb},
              {"clip", nameOrNull(e.clip)},
              {"clip_start", e.clipStart},
              {"start", e.start},
              {"end", e.end},
              {"automatic", e.automatic},
              {"procedural", e.procedural},
              {"for_query", e.forQuery},
              {"from", vec(e.from)},
              {"to", vec(e.to)},
              {"facing_deg", {e.facingFromDeg, e.facingToDeg}}};
    if (e.motionFrame >= 0) {
      j["motion_frame"] = db.frames[size_t(e.motionFrame)].id;
      j["score"] = e.score;
      j["via"] = e.via;
    }
    if (e.loop) j["loop"] = true;
    if (!e.object.empty()) j["object"] = e.object;
    if (e.procedural && !e.object.empty()) j["reach_point"] = vec(e.reachPoint);
    if (!e.contactType.empty())
      j["contact"] = {{"type", e.contactType}, {"time", e.contactTime}, {"end_effector", nameOrNull(e.endEffector)}};
    out["timetable"].push_back(std::move(j));
  }
  out["unhandled"] = json::array();
  auto addUnhandled = [&](const Unhandled& u) {
    json j = {{"sentence", u.sentenceText},
              {"reason", u.reason},
              {"verb", nameOrNull(u.verb)},
              {"sentence_index", u.sentence}};
    if (u.queryFrame >= 0) j["query_frame"] = u.queryFrame;
    out["unhandled"].push_back(std::move(j));
  };
  for (const auto& u : r.understanding.unhandled) addUnhandled(u);
  for (const auto& u : r.schedule.unhandled) addUnhandled(u);
  double end = 0;
  for (const auto& e : r.schedule.entries) end = std::max(end, e.end);
  out["duration"] = end;
  out["timing_ms"] = {{"parse", r.parseMs}, {"schedule", r.scheduleMs}};
  out["warnings"] = r.warnings;
  return out;
}

}  // namespace ms::nl
