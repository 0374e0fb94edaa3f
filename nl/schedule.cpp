// Sections: state of the scene over time | automatic motions | process order |
// the schedule.
#include "nl/schedule.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "nl/words.h"

namespace ms::nl {

namespace {

constexpr double kDeg = M_PI / 180.0;

double wrapDeg(double a) {
  while (a > 180) a -= 360;
  while (a <= -180) a += 360;
  return a;
}
double yawTowards(Vec3 from, Vec3 to) { return std::atan2(to.x - from.x, to.z - from.z) / kDeg; }
Vec3 flat(Vec3 v) { return {v.x, 0, v.z}; }
double flatDistance(Vec3 a, Vec3 b) { return length(flat(b - a)); }

bool isReachVerb(const std::string& v) {
  static const std::set<std::string> s{
      "take",     "pick up", "pick",  "grab",    "get",   "seize",   "lift",  "touch",     "reach",
      "give",     "hand",    "pass",  "offer",   "put",   "place",   "set",   "lay",       "put down",
      "set down", "drop",    "hold",  "collect", "fetch", "snatch",  "grasp", "catch",     "press",
      "push",     "open",    "close", "shut",    "knock", "tap",     "pat",   "hand over", "lift up",
      "take up",  "receive", "show",  "pull",    "poke",  "deliver", "bring", "return",    "raise"};
  return s.count(v) > 0;
}

// Verbs whose motion needs the agent next to its target.
bool needsContact(const std::string& v, const MotionFrame* f) {
  if (f && f->contact) return true;
  static const std::set<std::string> contact{
      "hug",  "kiss",   "shake",  "push",  "pull",   "slap",  "grab",      "tackle", "embrace",  "punch", "kick",
      "hit",  "strike", "stab",   "choke", "lift",   "carry", "help",      "slash",  "cut",      "slice", "chop",
      "hack", "smack",  "bash",   "whack", "beat",   "jab",   "poke",      "knock",  "tap",      "pat",   "drink",
      "pour", "eat",    "attack", "smash", "thrust", "club",  "punch out", "trip",   "grab hold"};
  return isReachVerb(v) || contact.count(v) > 0;
}

struct CharacterState {
  Vec3 position{};
  double facingDeg = 0;
  Posture posture = Posture::standing;
  std::string holding;
  double freeAt = 0;
};

struct ObjectState {
  Vec3 position{};
  std::string holder;
};

class Scheduler {
 public:
  Scheduler(const Understanding& u, const Scene& scene, const MotionDatabase& db, const Lexicon* lex,
            const ScheduleOptions& o)
      : u_(u), scene_(scene), db_(db), lex_(lex), o_(o) {
    for (const auto& c : scene.characters) chars_[c.name] = {flat(c.position), c.facingDeg, c.posture, c.holding, 0.0};
    for (const auto& ob : scene.objects) objs_[ob.name] = {ob.position, ""};
    for (const auto& c : scene.characters)
      if (!c.holding.empty()) objs_[c.holding].holder = c.name;
    constraints_ = u.constraints;
    mainStart_.assign(u.frames.size(), 0);
    mainEnd_.assign(u.frames.size(), 0);
    contactAt_.assign(u.frames.size(), -1);
    chosen_.assign(u.frames.size(), -1);
    sched_.mainEntry.assign(u.frames.size(), -1);
  }

  Schedule run() {
    markContactSync();
    sched_.processOrder = processOrder();
    std::vector<bool> done(u_.frames.size(), false);
    // Groups of synchronised frames are processed together (VI.B).
    for (size_t k = 0; k < sched_.processOrder.size();) {
      int g = group_[sched_.processOrder[k]];
      std::vector<int> members;
      while (k < sched_.processOrder.size() && group_[sched_.processOrder[k]] == g)
        members.push_back(sched_.processOrder[k++]);
      processGroup(members);
      for (int m : members) done[m] = true;
    }
    std::stable_sort(sched_.entries.begin(), sched_.entries.end(),
                     [](const TimetableEntry& a, const TimetableEntry& b) { return a.start < b.start; });
    for (auto& m : sched_.mainEntry) m = -1;
    for (size_t i = 0; i < sched_.entries.size(); ++i)
      if (!sched_.entries[i].automatic && sched_.entries[i].forQuery >= 0)
        sched_.mainEntry[sched_.entries[i].forQuery] = int(i);
    sched_.constraints = constraints_;
    return sched_;
  }

 private:
  // ---- rule 4: a blow and the reaction of the one it hits ---------------
  void markContactSync() {
    for (auto& c : constraints_) {
      if (c.type != ConstraintType::serial) continue;
      const QueryFrame& a = u_.frames[c.a];
      const QueryFrame& b = u_.frames[c.b];
      if (a.targetKind != "character" || b.agent != a.target || b.id != a.id + 1) continue;
      bool reaction = words::isReaction(b.verb);
      for (const auto& f : db_.frames)
        if (std::find(f.verbs.begin(), f.verbs.end(), a.verb) != f.verbs.end() &&
            std::find(f.cooperative.begin(), f.cooperative.end(), b.verb) != f.cooperative.end())
          reaction = true;
      if (!reaction) continue;
      c.type = ConstraintType::sync;
      c.rule = "contact";
      c.offset = 0;  // set from the contact time once a's motion is found
    }
  }

  // ---- process order (VI.B) --------------------------------------------
  std::vector<int> processOrder() {
    int n = int(u_.frames.size());
    group_.resize(n);
    std::iota(group_.begin(), group_.end(), 0);
    std::function<int(int)> find = [&](int x) { return group_[x] == x ? x : group_[x] = find(group_[x]); };
    for (const auto& c : constraints_)
      if (c.type == ConstraintType::sync) group_[find(c.b)] = find(c.a);
    for (int i = 0; i < n; ++i) group_[i] = find(i);
    std::map<int, std::set<int>> preds;  // group -> groups before it
    for (const auto& c : constraints_)
      if (c.type == ConstraintType::serial && group_[c.a] != group_[c.b]) preds[group_[c.b]].insert(group_[c.a]);
    std::set<int> groups(group_.begin(), group_.end()), placed;
    std::vector<int> order;
    while (placed.size() < groups.size()) {
      int pick = -1;
      for (int g : groups) {
        if (placed.count(g)) continue;
        bool ready = true;
        for (int p : preds[g]) ready = ready && placed.count(p);
        if (ready) {
          pick = g;
          break;
        }
      }
      if (pick < 0)  // contradictory constraints: take the earliest in the text
        for (int g : groups)
          if (!placed.count(g)) {
            pick = g;
            break;
          }
      placed.insert(pick);
      for (int i = 0; i < n; ++i)
        if (group_[i] == pick) order.push_back(i);
    }
    return order;
  }

  // ---- automatic motions (VI.C) ----------------------------------------
  TimetableEntry& add(TimetableEntry e) {
    sched_.entries.push_back(std::move(e));
    return sched_.entries.back();
  }

  // An entry of `who` doing `verb` from time t for query q, standing where
  // and facing the way the character is now.
  TimetableEntry entryFor(const std::string& who, const std::string& verb, double t, int q, bool automatic) {
    const CharacterState& s = chars_[who];
    TimetableEntry e;
    e.character = who;
    e.verb = verb;
    e.start = t;
    e.automatic = automatic;
    e.forQuery = q;
    e.from = e.to = s.position;
    e.facingFromDeg = e.facingToDeg = s.facingDeg;
    return e;
  }

  // The entry plays candidate c's library motion; returns its database frame.
  const MotionFrame& playMotion(TimetableEntry& e, const Candidate& c) {
    const MotionFrame& f = db_.frames[c.frame];
    e.clip = f.clip;
    e.clipStart = f.clipStart;
    e.motionFrame = c.frame;
    e.score = c.score;
    e.via = c.via;
    return f;
  }

  double turn(const std::string& who, double toDeg, double t, int q) {
    CharacterState& s = chars_[who];
    double d = wrapDeg(toDeg - s.facingDeg);
    if (std::fabs(d) < o_.turnThresholdDeg) return t;
    TimetableEntry e = entryFor(who, "turn", t, q, true);
    e.end = t + 0.25 + 0.6 * std::fabs(d) / 180.0;
    e.procedural = true;
    e.facingToDeg = s.facingDeg + d;
    s.facingDeg = wrapDeg(s.facingDeg + d);
    return add(e).end;
  }

  // A locomotion motion of the agent for `verb` (the query's adverbs give its style).
  const Candidate* locomotion(const std::string& who, const std::string& verb, const std::vector<std::string>& adverbs,
                              SearchResult& keep) {
    SearchQuery sq;
    sq.verb = verb;
    sq.agentType = scene_.character(who)->type;
    sq.adverbs = adverbs;
    keep = searchMotion(db_, sq, lex_);
    // Only forward walks carry a character to a place.
    for (const auto& c : keep.ranked)
      if (db_.frames[c.frame].locomotion && db_.frames[c.frame].travelForward > 0.3) return &c;
    return nullptr;
  }

  double walk(const std::string& who, Vec3 dest, double t, int q, const std::vector<std::string>& adverbs,
              bool automatic, const std::string& verb, const Candidate* given) {
    CharacterState& s = chars_[who];
    double dist = flatDistance(s.position, dest);
    if (dist < 1e-3) return t;
    SearchResult keep;
    const Candidate* c = given ? given : locomotion(who, "walk", adverbs, keep);
    TimetableEntry e = entryFor(who, verb, t, q, automatic);
    e.loop = true;
    e.to = flat(dest);
    e.facingFromDeg = e.facingToDeg = yawTowards(s.position, dest);
    double speed = 1.2;
    if (c) {
      const MotionFrame& f = playMotion(e, *c);
      if (f.duration > 0 && std::fabs(f.travelForward) > 0.1) speed = std::fabs(f.travelForward) / f.duration;
    } else {
      e.procedural = true;  // no walk in the library: the root is moved on a standing pose
    }
    e.end = t + std::max(0.5, dist / speed);
    s.position = e.to;
    s.facingDeg = e.facingToDeg;
    carryHeld(who);
    return add(e).end;
  }

  // Turn, walk, turn (VI.C) until `target` is within `reach` metres.
  double approach(const std::string& who, Vec3 target, double reach, double t, int q,
                  const std::vector<std::string>& adverbs) {
    CharacterState& s = chars_[who];
    double dist = flatDistance(s.position, target);
    if (dist > reach + o_.approachSlack) {
      Vec3 dir = normalized(flat(target - s.position));
      Vec3 dest = flat(target) - dir * reach;
      t = turn(who, yawTowards(s.position, target), t, q);
      t = walk(who, dest, t, q, adverbs, true, "walk", nullptr);
    }
    return turn(who, yawTowards(s.position, target), t, q);
  }

  double reachFor(const std::string& who, const std::string& verb, const std::string& object, Vec3 point, double t,
                  int q, bool automatic, const Candidate* c) {
    TimetableEntry e = entryFor(who, verb, t, q, automatic);
    e.object = object;
    e.reachPoint = point;
    e.contactType = words::isReleasing(verb) ? "release" : "hold";
    e.endEffector = "r_wrist";
    if (c) {
      const MotionFrame& f = playMotion(e, *c);
      e.end = t + f.duration;
      if (f.contact) e.contactTime = f.contact->time, e.contactType = f.contact->type;
    } else {
      e.procedural = true;
      e.end = t + o_.reachDuration;
      e.contactTime = 0.5 * o_.reachDuration;
    }
    return add(e).end;
  }

  double changePosture(const std::string& who, Posture to, double t, int q) {
    CharacterState& s = chars_[who];
    if (s.posture == to) return t;
    std::string verb = to == Posture::standing ? "stand up" : (to == Posture::sitting ? "sit down" : "lie down");
    SearchQuery sq;
    sq.verb = verb;
    sq.agentType = scene_.character(who)->type;
    sq.posture = s.posture;
    auto r = searchMotion(db_, sq, lex_);
    TimetableEntry e = entryFor(who, verb, t, q, true);
    if (!r.ranked.empty()) {
      const MotionFrame& f = playMotion(e, r.ranked[0]);
      e.end = t + f.duration;
    } else {
      e.procedural = true;
      e.end = t + o_.postureDuration;
    }
    s.posture = to;
    return add(e).end;
  }

  void carryHeld(const std::string& who) {
    const CharacterState& s = chars_[who];
    if (!s.holding.empty()) objs_[s.holding].position = s.position + Vec3{0, 1.0, 0};
  }

  std::optional<Vec3> positionOf(const QueryFrame& q, const std::string& name, const std::string& kind) const {
    if (kind == "character") {
      auto it = chars_.find(name);
      if (it != chars_.end()) return it->second.position;
    } else if (kind == "object") {
      auto it = objs_.find(name);
      if (it != objs_.end()) return it->second.position;
    }
    return std::nullopt;
  }

  // ---- one query frame, up to its main motion --------------------------
  struct Plan {
    double ready = 0, start = 0, duration = 0;
    SearchResult found;
    int pick = -1;  // ranked index chosen
    bool procedural = false;
    std::string reason;
  };

  SearchQuery queryFor(const QueryFrame& q) const {
    const SceneCharacter* ch = scene_.character(q.agent);
    SearchQuery sq;
    sq.verb = q.verb;
    sq.agentType = ch ? ch->type : "human";
    sq.posture = chars_.at(q.agent).posture;
    sq.adverbs = q.adverbs;
    sq.targetKind = q.targetKind;
    sq.targetName = q.target;
    if (q.targetKind == "object")
      if (const SceneObject* o = scene_.object(q.target)) {
        sq.targetSize = o->size;
        sq.targetWeight = o->weight;
        sq.contactHeight = objs_.at(q.target).position.y;
      }
    if (q.targetKind == "character" && !q.bodyPart.empty()) sq.contactHeight = bodyPartHeight(q.bodyPart);
    if (!q.instrument.empty())
      if (const SceneObject* o = scene_.object(q.instrument)) {
        sq.instrumentName = o->name;
        sq.instrumentSize = o->size;
        sq.instrumentWeight = o->weight;
      }
    return sq;
  }

  double readyTime(int id) const {
    double t = chars_.at(u_.frames[id].agent).freeAt;
    for (const auto& c : constraints_)
      if (c.type == ConstraintType::serial && c.b == id) t = std::max(t, mainEnd_[c.a]);
    return t;
  }

  Plan prepare(int id) {
    const QueryFrame& q = u_.frames[id];
    Plan p;
    p.ready = readyTime(id);
    double t = p.ready;
    SearchQuery sq = queryFor(q);
    // Reaching verbs go to a procedural reach rather than to a loose synonym ("take" is also "guide").
    sq.expand = !isReachVerb(q.verb);
    p.found = searchMotion(db_, sq, lex_);
    if (p.found.ranked.empty() && !q.instrument.empty() && q.instrumentHeld) {
      // The held object is only the paper's default instrument: try without it.
      SearchQuery bare = sq;
      bare.instrumentName.clear();
      bare.instrumentSize.reset();
      bare.instrumentWeight.reset();
      auto r = searchMotion(db_, bare, lex_);
      if (!r.ranked.empty()) p.found = r, instrumentDropped_.insert(id);
    }
    bool reachable = isReachVerb(q.verb) && (!q.target.empty() || !q.instrument.empty());
    if (p.found.ranked.empty() && !reachable) {
      p.reason = p.found.reason;
      return p;
    }
    if (!p.found.ranked.empty())
      p.pick = 0;
    else
      p.procedural = true;
    // A locomotion to a place: a take that travels (a few are captured in place).
    if (p.pick >= 0 && db_.frames[p.found.ranked[0].frame].locomotion && !q.target.empty())
      for (size_t k = 0; k < p.found.ranked.size(); ++k) {
        const MotionFrame& g = db_.frames[p.found.ranked[k].frame];
        if (std::hypot(g.travelForward, g.travelLeft) > 0.3) {
          p.pick = int(k);
          break;
        }
      }
    const MotionFrame* f = p.pick >= 0 ? &db_.frames[p.found.ranked[size_t(p.pick)].frame] : nullptr;
    // Posture first, then the instrument, then the place (VI.C).
    if (f)
      t = changePosture(q.agent, f->initialPosture, t, id);
    else
      t = changePosture(q.agent, Posture::standing, t, id);
    bool useInstrument = !q.instrument.empty() && !instrumentDropped_.count(id);
    if (useInstrument && chars_[q.agent].holding != q.instrument && !words::isTransfer(q.verb)) {
      Vec3 at = objs_[q.instrument].position;
      t = approach(q.agent, at, o_.reachDistance, t, id, q.adverbs);
      SearchQuery take;
      take.verb = "take";
      take.agentType = sq.agentType;
      take.targetKind = "object";
      take.targetName = q.instrument;
      take.expand = false;
      auto r = searchMotion(db_, take, lex_);
      t = reachFor(q.agent, "take", q.instrument, at, t, id, true, r.ranked.empty() ? nullptr : &r.ranked[0]);
      takeObject(q.agent, q.instrument);
    } else if (useInstrument && words::isTransfer(q.verb) && chars_[q.agent].holding != q.instrument) {
      // "gives Neo the bottle" without holding it: fetch it first.
      Vec3 at = objs_[q.instrument].position;
      t = approach(q.agent, at, o_.reachDistance, t, id, q.adverbs);
      t = reachFor(q.agent, "take", q.instrument, at, t, id, true, nullptr);
      takeObject(q.agent, q.instrument);
    }
    auto where = positionOf(q, q.target, q.targetKind);
    bool loco = f ? f->locomotion : false;
    if (where && !loco) {
      if (needsContact(q.verb, f)) {
        double reach = o_.reachDistance;
        if (f && f->contact) reach = std::max(0.3, f->contact->horizontal);
        if (q.targetKind == "character") reach = std::max(reach, 0.6);
        t = approach(q.agent, *where, reach, t, id, q.adverbs);
      } else {
        t = turn(q.agent, yawTowards(chars_[q.agent].position, *where), t, id);
      }
    } else if (where && loco) {
      t = turn(q.agent, yawTowards(chars_[q.agent].position, *where), t, id);
    }
    p.start = t;
    return p;
  }

  void takeObject(const std::string& who, const std::string& object) {
    auto& o = objs_[object];
    if (!o.holder.empty() && o.holder != who) chars_[o.holder].holding.clear();
    o.holder = who;
    chars_[who].holding = object;
  }

  // The main motion of a frame, from `start`.
  void emitMain(int id, Plan& p, double start) {
    const QueryFrame& q = u_.frames[id];
    mainStart_[id] = start;
    if (p.pick < 0 && !p.procedural) {
      mainEnd_[id] = start;
      chars_[q.agent].freeAt = std::max(chars_[q.agent].freeAt, p.ready);
      sched_.unhandled.push_back(
          {q.sentence, u_.sentences.empty() ? "" : u_.sentences[size_t(q.sentence)].text, q.verb, p.reason, id});
      return;
    }
    CharacterState& s = chars_[q.agent];
    double end = start;
    const Candidate* c = p.pick >= 0 ? &p.found.ranked[size_t(p.pick)] : nullptr;
    const MotionFrame* f = c ? &db_.frames[c->frame] : nullptr;
    auto where = positionOf(q, q.target, q.targetKind);
    if (f && f->locomotion && where) {
      double stop = q.targetKind == "character" ? 0.9 : 0.5;
      Vec3 dir = normalized(flat(*where - s.position));
      Vec3 dest = flatDistance(s.position, *where) > stop ? flat(*where) - dir * stop : s.position;
      end = walk(q.agent, dest, start, id, q.adverbs, false, q.verb, c);
      if (end == start) {  // already there: the clip as it is
        end = start + f->duration;
      }
    } else if (!f || (!f->locomotion && isReachVerb(q.verb) && p.procedural)) {
      std::string object = q.targetKind == "object" ? q.target : q.instrument;
      Vec3 point = where ? *where : s.position + Vec3{0, 1.0, 0};
      if (q.targetKind == "character" && where) point = lerp(s.position, *where, 0.5) + Vec3{0, 1.0, 0};
      end = reachFor(q.agent, q.verb, object, point, start, id, false, nullptr);
      contactAt_[id] = start + 0.5 * o_.reachDuration;
    } else {
      TimetableEntry e = entryFor(q.agent, q.verb, start, id, false);
      playMotion(e, *c);
      e.end = start + f->duration;
      double h = s.facingDeg * kDeg;
      Vec3 fwd{std::sin(h), 0, std::cos(h)}, left{std::cos(h), 0, -std::sin(h)};
      e.to = s.position + fwd * f->travelForward + left * f->travelLeft;
      e.facingToDeg = s.facingDeg + f->turnDeg;
      if (f->contact) {
        e.contactType = f->contact->type;
        e.contactTime = f->contact->time;
        e.endEffector = f->contact->endEffector;
        contactAt_[id] = start + f->contact->time;
      }
      s.position = e.to;
      s.facingDeg = wrapDeg(e.facingToDeg);
      s.posture = f->finalPosture;
      end = add(e).end;
      carryHeld(q.agent);
    }
    mainEnd_[id] = end;
    s.freeAt = end;
    // What is held after the motion.
    if (words::isTaking(q.verb) && q.targetKind == "object") takeObject(q.agent, q.target);
    if (words::isReleasing(q.verb) && !s.holding.empty()) {
      std::string held = s.holding;
      s.holding.clear();
      objs_[held].holder.clear();
      if (q.targetKind == "character" &&
          (q.verb == "give" || q.verb == "hand" || q.verb == "pass" || q.verb == "offer" || q.verb == "hand over"))
        takeObject(q.target, held);
      else if (where)
        objs_[held].position = *where;
    }
    if (f) cooperativeReaction(id, *f, end);
  }

  // VI.C: the default cooperative motion when the text gives none.
  void cooperativeReaction(int id, const MotionFrame& f, double end) {
    const QueryFrame& q = u_.frames[id];
    if (f.cooperativeDefault.empty() || q.targetKind != "character") return;
    for (const auto& o : u_.frames)
      if (o.id > id && o.id <= id + 2 && o.agent == q.target &&
          (std::find(f.cooperative.begin(), f.cooperative.end(), o.verb) != f.cooperative.end() ||
           o.verb == f.cooperativeDefault))
        return;
    const SceneCharacter* other = scene_.character(q.target);
    if (!other) return;
    SearchQuery sq;
    sq.verb = f.cooperativeDefault;
    sq.agentType = other->type;
    sq.posture = chars_[q.target].posture;
    sq.targetKind = "character";
    sq.targetName = q.agent;
    auto r = searchMotion(db_, sq, lex_);
    if (r.ranked.empty()) return;
    double t = std::max(end, chars_[q.target].freeAt);
    t = turn(q.target, yawTowards(chars_[q.target].position, chars_[q.agent].position), t, id);
    TimetableEntry e = entryFor(q.target, f.cooperativeDefault, t, id, true);
    const MotionFrame& g = playMotion(e, r.ranked[0]);
    e.via = "cooperative";
    e.end = t + g.duration;
    chars_[q.target].freeAt = add(e).end;
  }

  void processGroup(const std::vector<int>& members) {
    // Offsets relative to the first member through the sync constraints.
    std::map<int, double> offset{{members[0], 0.0}};
    std::vector<Plan> plans;
    for (size_t k = 0; k < members.size(); ++k) {
      int id = members[k];
      if (!offset.count(id)) {
        for (auto& c : constraints_) {
          if (c.type != ConstraintType::sync) continue;
          if (c.b == id && offset.count(c.a)) {
            if (c.rule == "contact") {
              // Rule 4: the reaction starts at the blow's contact.
              c.offset = contactAt_[c.a] >= 0 ? contactAt_[c.a] - mainStart_[c.a] : mainEnd_[c.a] - mainStart_[c.a];
            }
            offset[id] = offset[c.a] + c.offset;
            break;
          }
          if (c.a == id && offset.count(c.b)) {
            offset[id] = offset[c.b] - c.offset;
            break;
          }
        }
        if (!offset.count(id)) offset[id] = 0;
      }
      Plan p = prepare(id);
      if (k == 0) {
        emitMain(id, p, p.start);
      } else {
        // Delay until every member can keep its offset (VI.B).
        int first = members[0];
        double want = mainStart_[first] + offset[id];
        if (p.start > want) {
          double shift = p.start - want;
          shiftFrame(first, shift);
          for (size_t j = 1; j < k; ++j) shiftFrame(members[j], shift);
          want = p.start;
        }
        emitMain(id, p, want);
      }
    }
  }

  // Moves a frame's main motion later by `dt` (its automatic motions stay: the agent waits).
  void shiftFrame(int id, double dt) {
    for (auto& e : sched_.entries)
      if (e.forQuery == id && !e.automatic) {
        e.start += dt;
        e.end += dt;
      }
    mainStart_[id] += dt;
    mainEnd_[id] += dt;
    if (contactAt_[id] >= 0) contactAt_[id] += dt;
    auto& s = chars_[u_.frames[id].agent];
    s.freeAt = std::max(s.freeAt, mainEnd_[id]);
  }

  const Understanding& u_;
  const Scene& scene_;
  const MotionDatabase& db_;
  const Lexicon* lex_;
  ScheduleOptions o_;
  std::map<std::string, CharacterState> chars_;
  std::map<std::string, ObjectState> objs_;
  std::vector<TemporalConstraint> constraints_;
  std::vector<int> group_;
  std::vector<double> mainStart_, mainEnd_, contactAt_;
  std::vector<int> chosen_;
  std::set<int> instrumentDropped_;
  Schedule sched_;
};

}  // namespace

Schedule scheduleScript(const Understanding& u, const Scene& scene, const MotionDatabase& db, const Lexicon* lexicon,
                        const ScheduleOptions& options) {
  return Scheduler(u, scene, db, lexicon, options).run();
}

}  // namespace ms::nl
