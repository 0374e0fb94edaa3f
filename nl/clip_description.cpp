#include "nl/clip_description.h"

#include <cmath>
#include <map>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/joint_roles.h"

namespace ms::nl {

namespace {
struct ActionRule {
  std::vector<std::string> verbs;
  std::vector<std::string> adverbs;  // added to the style's
  bool locomotion = false;
  const char* targetKind = nullptr;   // optional target of this kind
  const char* contactType = nullptr;  // "hit" for blows
  const char* effector = nullptr;     // "wrist" or "ankle": which side is measured
  bool instrument = false;            // swung with a hand-held object
  std::vector<std::string> cooperative;
  const char* cooperativeDefault = nullptr;
};

const std::vector<std::string> kBlowReactions = {"fall",   "fall down", "stagger",    "react",
                                                 "flinch", "collapse",  "recoil",     "stumble",
                                                 "reel",   "fall back", "double over"};

const std::map<std::string, ActionRule>& actionRules() {
  static const std::map<std::string, ActionRule> rules = {
      {"walk",
       {{"walk", "step", "go", "move", "stroll", "approach", "come", "head", "walk over", "walk up", "walk in", "enter",
         "march", "wander", "amble", "advance", "follow"},
        {},
        true,
        "any"}},
      {"walk-back",
       {{"walk back", "back away", "step back", "retreat", "back up", "back", "walk backward", "walk"},
        {"back", "backward", "backwards"},
        true,
        "any"}},
      {"walk-left", {{"walk", "step", "sidestep", "step left", "walk left"}, {"left", "sideways"}, true, "any"}},
      {"walk-right", {{"walk", "step", "sidestep", "step right", "walk right"}, {"right", "sideways"}, true, "any"}},
      {"run", {{"run", "jog", "run over", "run up", "hurry", "run back"}, {}, true, "any"}},
      {"dash", {{"dash", "sprint", "rush", "race", "charge", "dart", "run"}, {"fast", "quickly"}, true, "any"}},
      {"bow", {{"bow", "bow down", "greet"}, {}, false, "character"}},
      {"bye", {{"wave", "wave goodbye", "say goodbye", "bid farewell", "wave off"}, {}, false, "character"}},
      {"byebye", {{"wave", "wave goodbye", "say goodbye", "bid farewell", "wave off"}, {}, false, "character"}},
      {"call",
       {{"call", "beckon", "summon", "call over", "hail", "wave over"},
        {},
        false,
        "character",
        nullptr,
        nullptr,
        false,
        {"respond", "answer", "reply", "come", "walk", "approach"},
        "respond"}},
      {"guide", {{"point", "guide", "show", "direct", "show the way", "point out"}, {}, false, "any"}},
      {"respond", {{"respond", "answer", "reply", "acknowledge"}, {}, false, "character"}},
      {"punch",
       {{"punch", "hit", "strike", "jab", "box", "sock", "smack", "attack", "thump", "slug"},
        {},
        false,
        "any",
        "hit",
        "wrist",
        false,
        kBlowReactions}},
      {"kick", {{"kick", "boot"}, {}, false, "any", "hit", "ankle", false, kBlowReactions}},
      {"slash",
       {{"slash", "slice", "cut", "swing", "hack", "chop", "strike", "hit", "attack", "lash", "whack", "bash"},
        {},
        false,
        "any",
        "hit",
        "wrist",
        true,
        kBlowReactions}},
      {"dance-short", {{"dance", "boogie", "groove"}, {}, false, nullptr}},
  };
  return rules;
}

struct StyleRule {
  std::vector<std::string> adverbs;
  const char* character = nullptr;  // a character type the style is typical of
};

const std::map<std::string, StyleRule>& styleRules() {
  static const std::map<std::string, StyleRule> rules = {
      {"normal", {{}}},
      {"active", {{"actively", "energetically", "vigorously", "briskly", "lively"}}},
      {"angry", {{"angrily", "furiously", "crossly", "madly", "fiercely"}}},
      {"childish", {{"childishly", "playfully"}, "child"}},
      {"chimpira", {{"menacingly", "roughly", "insolently", "thuggishly", "rudely"}, "thug"}},
      {"feminine", {{"femininely", "gracefully", "elegantly", "daintily"}, "woman"}},
      {"giant", {{"heavily", "ponderously", "clumsily"}, "giant"}},
      {"happy", {{"happily", "cheerfully", "joyfully", "gladly", "merrily"}}},
      {"masculinity", {{"manfully", "boldly", "masculinely"}, "man"}},
      {"musical", {{"rhythmically", "musically", "theatrically"}}},
      {"not-confident", {{"timidly", "shyly", "nervously", "hesitantly", "unconfidently", "diffidently"}}},
      {"old", {{"feebly", "stiffly", "slowly"}, "elder"}},
      {"proud", {{"proudly", "arrogantly", "haughtily", "pompously"}}},
      {"sad", {{"sadly", "sorrowfully", "gloomily", "unhappily", "dejectedly", "mournfully"}}},
      {"tired", {{"tiredly", "wearily", "sluggishly", "slowly", "exhaustedly"}}},
  };
  return rules;
}

std::vector<std::string> splitName(const std::string& s) {
  std::vector<std::string> parts;
  size_t b = 0;
  for (size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == '_') {
      parts.push_back(s.substr(b, i - b));
      b = i + 1;
    }
  return parts;
}
}  // namespace

std::vector<MotionFrame> describeClipByName(const std::string& clipName) {
  auto parts = splitName(clipName);
  if (parts.size() < 3) return {};
  auto a = actionRules().find(parts[1]);
  auto s = styleRules().find(parts[2]);
  if (a == actionRules().end() || s == styleRules().end()) return {};
  const ActionRule& r = a->second;
  MotionFrame f;
  f.id = clipName;
  f.clip = clipName;
  f.agent = "human";
  f.verbs = r.verbs;
  f.adverbs = r.adverbs;
  f.adverbs.insert(f.adverbs.end(), s->second.adverbs.begin(), s->second.adverbs.end());
  f.locomotion = r.locomotion;
  if (r.targetKind) {
    f.target.present = true;
    f.target.kind = r.targetKind;
    if (r.contactType) {  // a blow: something between a hand-sized thing and a person
      f.target.size = {true, 0.05, 2.5};
    }
  }
  if (r.instrument) {
    f.instrument.present = true;
    f.instrument.kind = "object";
    f.instrument.size = {true, 0.1, 1.5};
    f.instrument.weight = {true, 0.0, 5.0};
  }
  if (r.contactType) {
    Contact c;
    c.type = r.contactType;
    c.endEffector = std::string("r_") + r.effector;
    f.contact = c;
  }
  f.cooperative = r.cooperative;
  if (r.cooperativeDefault) f.cooperativeDefault = r.cooperativeDefault;
  std::vector<MotionFrame> out{f};
  if (s->second.character) {
    MotionFrame g = f;
    g.id = clipName + "@" + s->second.character;
    g.agent = s->second.character;
    g.adverbs = r.adverbs;
    out.push_back(std::move(g));
  }
  return out;
}

double unitsPerMetre(const Clip& clip) {
  if (clip.frameCount == 0 || !clip.skeleton) return 100;
  int root = motionRootJoint(clip);
  return std::fabs(clip.translation(0, root).y) > 10 ? 100.0 : 1.0;
}

namespace {
// Root travel and turn over frames [a, b].
void measureTravel(const Clip& clip, const JointRoles* roles, int a, int b, MotionFrame& f) {
  double upm = unitsPerMetre(clip);
  int root = roles ? (*roles)[SketchJoint::root] : motionRootJoint(clip);
  double h0 = roles ? headingYaw(clip, a, *roles) : 0;
  double h1 = roles ? headingYaw(clip, b, *roles) : 0;
  Vec3 fwd{std::sin(h0), 0, std::cos(h0)}, left{std::cos(h0), 0, -std::sin(h0)};
  // The character's left is +X when it faces +Z (clip_ops.h headingYaw).
  Vec3 d = clip.translation(b, root) - clip.translation(a, root);
  f.travelForward = dot(d, fwd) / upm;
  f.travelLeft = dot(d, left) / upm;
  double turn = h1 - h0;
  while (turn > M_PI) turn -= 2 * M_PI;
  while (turn < -M_PI) turn += 2 * M_PI;
  f.turnDeg = turn * 180 / M_PI;
}
}  // namespace

void measureClip(const Clip& clip, MotionFrame& f) {
  f.duration = clip.duration();
  f.clipStart = 0;
  if (clip.frameCount < 2 || !clip.skeleton) return;
  auto roles = mapJointRoles(*clip.skeleton);
  const JointRoles* rp = roles ? &*roles : nullptr;
  double upm = unitsPerMetre(clip);
  int root = roles ? (*roles)[SketchJoint::root] : motionRootJoint(clip);
  double h0 = roles ? headingYaw(clip, 0, *roles) : 0;
  Vec3 fwd{std::sin(h0), 0, std::cos(h0)};
  // A long in-place take (a dance) is used for its first seconds.
  const double kLongTake = 8.0;
  if (!f.contact && !f.locomotion && f.duration > kLongTake) f.duration = kLongTake;
  int lastFrame = std::min(clip.frameCount - 1, int(std::lround(f.duration / clip.frameTime)));
  measureTravel(clip, rp, 0, lastFrame, f);
  if (!f.contact || !roles) return;
  // Contact: the frame where an end-effector of the named kind reaches
  // farthest ahead of where the body stood; the side that reaches farther.
  std::string kind = f.contact->endEffector.substr(2);
  SketchJoint candidates[2] = {kind == "ankle" ? SketchJoint::r_ankle : SketchJoint::r_wrist,
                               kind == "ankle" ? SketchJoint::l_ankle : SketchJoint::l_wrist};
  Vec3 start = framePositions(clip, 0)[root];
  double best = -1e300;
  for (int fr = 0; fr < clip.frameCount; ++fr) {
    auto p = framePositions(clip, fr);
    for (SketchJoint j : candidates) {
      Vec3 rel = p[(*roles)[j]] - start;
      double ahead = dot(rel, fwd);
      if (ahead > best) {
        best = ahead;
        f.contact->time = fr * clip.frameTime;
        f.contact->endEffector = sketchJointName(j);
        f.contact->vertical = p[(*roles)[j]].y / upm;
        f.contact->horizontal = ahead / upm;
      }
    }
  }
  f.contact->verticalRange = {true, std::max(0.0, f.contact->vertical - 0.6), f.contact->vertical + 0.6};
  // A take of several blows: the one around the farthest reach, from 1 s before it to 0.9 s after.
  double tc = f.contact->time;
  f.clipStart = std::max(0.0, tc - 1.0);
  double end = std::min(clip.duration(), tc + 0.9);
  f.duration = end - f.clipStart;
  f.contact->time = tc - f.clipStart;
  measureTravel(clip, rp, int(std::lround(f.clipStart / clip.frameTime)),
                std::min(clip.frameCount - 1, int(std::lround(end / clip.frameTime))), f);
}

}  // namespace ms::nl
