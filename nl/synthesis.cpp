#include "nl/synthesis.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/joint_roles.h"
#include "nl/clip_description.h"

namespace ms::nl {

namespace {
constexpr double kDeg = M_PI / 180.0;

struct Pose {
  std::vector<Vec3> t;
  std::vector<Quat> r;
};

Pose poseOf(const Clip& c, int f) {
  f = std::clamp(f, 0, c.frameCount - 1);
  Pose p;
  p.t.assign(c.translations.begin() + size_t(f) * c.jointCount(),
             c.translations.begin() + size_t(f + 1) * c.jointCount());
  p.r.assign(c.rotations.begin() + size_t(f) * c.jointCount(), c.rotations.begin() + size_t(f + 1) * c.jointCount());
  return p;
}

void writePose(Clip& out, int f, const Pose& p) {
  std::copy(p.t.begin(), p.t.end(), out.translations.begin() + size_t(f) * out.jointCount());
  std::copy(p.r.begin(), p.r.end(), out.rotations.begin() + size_t(f) * out.jointCount());
}

// A clip pose placed so its root, relative to the clip's first frame, starts
// at `at` (library units, y kept from the clip) facing `facingRad`.
Pose placed(const Clip& c, int f, int root, double h0, Vec3 root0, Vec3 at, double facingRad) {
  Pose p = poseOf(c, f);
  Quat turn = axisAngle({0, 1, 0}, facingRad - h0);
  Vec3 rel = p.t[root] - root0;
  rel.y = 0;
  Vec3 moved = rotate(turn, rel);
  p.t[root] = {at.x + moved.x, p.t[root].y, at.z + moved.z};
  p.r[root] = turn * p.r[root];
  return p;
}

Pose turnedPose(Pose p, int root, double byRad, Vec3 rootAt) {
  Quat turn = axisAngle({0, 1, 0}, byRad);
  p.r[root] = turn * p.r[root];
  p.t[root] = {rootAt.x, p.t[root].y, rootAt.z};
  return p;
}

// Two-bone IK of shoulder (a), elbow (b) towards `target` (world, library
// units), blended by weight w in [0, 1]; modifies local rotations.
void reachArm(const Skeleton& s, Pose& p, int a, int b, int c, Vec3 target, double w) {
  if (a < 0 || b < 0 || c < 0 || w <= 0) return;
  std::vector<Vec3> wp(s.jointCount());
  std::vector<Quat> wr(s.jointCount());
  auto applyWorld = [&](int j, Quat delta) {
    delta = slerp(Quat{}, delta, w);
    int parent = s.joints[j].parent;
    Quat pw = parent >= 0 ? wr[parent] : Quat{};
    p.r[j] = normalized(conjugate(pw) * delta * pw * p.r[j]);
  };
  auto rotationBetween = [](Vec3 u, Vec3 v) {
    u = normalized(u);
    v = normalized(v);
    Vec3 axis = cross(u, v);
    double sn = length(axis), cs = dot(u, v);
    if (sn < 1e-9) return Quat{};
    return axisAngle(axis * (1.0 / sn), std::atan2(sn, cs));
  };
  poseWorldPositions(s, p.t.data(), p.r.data(), wp.data(), wr.data());
  double la = length(wp[b] - wp[a]), lb = length(wp[c] - wp[b]);
  double want = std::clamp(length(target - wp[a]), std::fabs(la - lb) + 1e-3, la + lb - 1e-3);
  // Elbow: the angle that gives the wanted shoulder-wrist distance (law of cosines).
  double cur = std::acos(std::clamp(dot(normalized(wp[a] - wp[b]), normalized(wp[c] - wp[b])), -1.0, 1.0));
  double need = std::acos(std::clamp((la * la + lb * lb - want * want) / (2 * la * lb), -1.0, 1.0));
  Vec3 axis = cross(wp[a] - wp[b], wp[c] - wp[b]);
  if (length(axis) > 1e-9) applyWorld(b, axisAngle(normalized(axis), cur - need));
  poseWorldPositions(s, p.t.data(), p.r.data(), wp.data(), wr.data());
  applyWorld(a, rotationBetween(wp[c] - wp[a], target - wp[a]));
}

struct Loaded {
  Clip clip;
  int root = 0;
  double h0 = 0;
  Vec3 root0{};
  std::optional<JointRoles> roles;
};

// Library clips resampled to the animation's rate, loaded once.
class ClipCache {
 public:
  ClipCache(const Library& library, double fps) : library_(library), fps_(fps) {}
  const Loaded* load(const std::string& name) {
    auto it = clips_.find(name);
    if (it != clips_.end()) return &it->second;
    auto c = library_.loadClip(name);
    if (!c) return nullptr;
    Loaded l;
    l.clip = resample(*c, fps_);
    auto roles = mapJointRoles(*l.clip.skeleton);
    if (roles) l.roles = *roles;
    l.root = roles ? (*roles)[SketchJoint::root] : motionRootJoint(l.clip);
    l.h0 = roles ? headingYaw(l.clip, 0, *roles) : 0;
    l.root0 = l.clip.translation(0, l.root);
    return &clips_.emplace(name, std::move(l)).first->second;
  }

 private:
  const Library& library_;
  double fps_;
  std::map<std::string, Loaded> clips_;
};

// The standing pose's clip: the first frame of a described in-place clip of
// normal style, else the library's first clip.
Expected<const Loaded*> standingClip(ClipCache& cache, const Library& library, const MotionDatabase& db) {
  for (const char* pref : {"_respond_normal", "_bow_normal", "_call_normal", "_walk_normal"})
    for (const auto& f : db.frames)
      if (f.clip.find(pref) != std::string::npos)
        if (const Loaded* l = cache.load(f.clip)) return l;
  auto all = library.clips();
  if (all.empty()) return Error{library.path(), 0, "", "the library has no clips to animate with"};
  const Loaded* l = cache.load(all.front().name);
  if (!l) return Error{library.path(), 0, "", "cannot load clip " + all.front().name};
  return l;
}

// The right arm that reaches for objects (procedural entries).
struct ReachArm {
  int shoulder = -1, elbow = -1, wrist = -1;
};

// Frame g of entry e (frames f0 .. f1), the root moving from `from` to `to`
// (file units): a locomotion cycle looped along the path, the library clip
// placed, or (no clip) the held pose turned, carried, and for a reach the arm
// bent onto the object.
Pose entryPose(const TimetableEntry& e, const Loaded* l, int g, int f0, int f1, const Vec3& from, const Vec3& to,
               const Pose& held, const Loaded& stand, const ReachArm& arm, double upm, double fps,
               std::vector<int>& seams) {
  const double u = double(g - f0) / double(std::max(1, f1 - f0));  // 0..1 through the entry
  const double tau = (g - f0) / fps;                               // seconds into the entry
  Pose p;
  if (l && e.loop) {
    int cf = int(std::fmod(tau * fps, double(std::max(1, l->clip.frameCount - 1))));
    double yaw = std::atan2(to.x - from.x, to.z - from.z);
    p = poseOf(l->clip, cf);
    Quat turn = axisAngle({0, 1, 0}, yaw - l->h0);
    p.r[l->root] = turn * p.r[l->root];
    Vec3 pos = lerp(from, to, u);
    p.t[l->root] = {pos.x, p.t[l->root].y, pos.z};
    if (cf == 0 && g > f0) seams.push_back(g);
  } else if (l) {
    int first = std::clamp(int(std::lround(e.clipStart * fps)), 0, l->clip.frameCount - 1);
    double h0 = l->roles ? headingYaw(l->clip, first, *l->roles) : l->h0;
    p = placed(l->clip, first + int(std::lround(tau * fps)), l->root, h0, l->clip.translation(first, l->root), from,
               e.facingFromDeg * kDeg);
  } else {
    double dyaw = (e.facingToDeg - e.facingFromDeg) * kDeg;
    p = turnedPose(held, stand.root, dyaw * std::min(1.0, u * 1.2), lerp(from, to, u));
    if (e.verb != "turn" && e.verb != "walk" && !e.contactType.empty())
      reachArm(*stand.clip.skeleton, p, arm.shoulder, arm.elbow, arm.wrist, e.reachPoint * upm, std::sin(M_PI * u));
  }
  return p;
}

// Cross-fades: each seam eases from the pose before it into the new motion.
void crossFadeSeams(Clip& c, const std::vector<int>& seams, int blendFrames, int root) {
  for (int s : seams) {
    if (s <= 0 || s >= c.frameCount) continue;
    Pose prev = poseOf(c, s - 1);
    for (int k = 0; k < blendFrames && s + k < c.frameCount; ++k) {
      double w = double(k + 1) / double(blendFrames + 1);
      w = w * w * (3 - 2 * w);
      Pose cur = poseOf(c, s + k);
      for (int j = 0; j < c.jointCount(); ++j) {
        cur.r[j] = slerp(prev.r[j], cur.r[j], w);
        if (j != root) cur.t[j] = lerp(prev.t[j], cur.t[j], w);
      }
      cur.t[root].y = prev.t[root].y + (cur.t[root].y - prev.t[root].y) * w;
      writePose(c, s + k, cur);
    }
  }
}

// One character's animation over `frames` frames: its timetable entries in
// order, the held pose between them.
CharacterAnimation animateCharacter(const SceneCharacter& ch, const ScriptResult& r, ClipCache& cache,
                                    const Loaded& stand, const ReachArm& arm, int frames, const SynthesisOptions& o) {
  const double upm = unitsPerMetre(stand.clip);
  CharacterAnimation anim;
  anim.character = ch.name;
  Clip& c = anim.clip;
  c.name = ch.name;
  c.skeleton = stand.clip.skeleton;
  c.frameTime = 1.0 / o.fps;
  c.frameCount = frames;
  c.translations.resize(size_t(frames) * c.jointCount());
  c.rotations.resize(size_t(frames) * c.jointCount());
  Pose held = placed(stand.clip, 0, stand.root, stand.h0, stand.root0, ch.position * upm, ch.facingDeg * kDeg);
  std::vector<int> seams;
  int f = 0;
  auto holdUntil = [&](int until) {
    for (; f < std::min(until, frames); ++f) writePose(c, f, held);
  };
  for (const auto& e : r.schedule.entries) {
    if (e.character != ch.name) continue;
    int f0 = std::clamp(int(std::lround(e.start * o.fps)), 0, frames - 1);
    int f1 = std::clamp(int(std::lround(e.end * o.fps)), f0 + 1, frames);
    holdUntil(f0);
    if (f > f0) f0 = f;
    if (f0 > 0) seams.push_back(f0);
    const Loaded* l = e.clip.empty() ? nullptr : cache.load(e.clip);
    const Vec3 from = e.from * upm, to = e.to * upm;
    for (int g = f0; g < f1; ++g)
      writePose(c, g, entryPose(e, l, g, f0, f1, from, to, held, stand, arm, upm, o.fps, seams));
    f = f1;
    held = poseOf(c, f1 - 1);
    if (!l) {
      // A procedural entry leaves the pose as it was, turned: undo the arm.
      double dyaw = (e.facingToDeg - e.facingFromDeg) * kDeg;
      held = turnedPose(poseOf(c, f0 > 0 ? f0 - 1 : 0), stand.root, dyaw, to);
    }
  }
  holdUntil(frames);
  crossFadeSeams(c, seams, o.blendFrames, stand.root);
  return anim;
}
}  // namespace

Expected<std::vector<CharacterAnimation>> synthesizeScript(const ScriptResult& r, const Library& library,
                                                           const MotionDatabase& db, const SynthesisOptions& o) {
  ClipCache cache(library, o.fps);
  auto stand = standingClip(cache, library, db);
  if (!stand) return stand.error();
  ReachArm arm;
  if (auto roles = mapJointRoles(*(*stand)->clip.skeleton)) {
    arm.shoulder = (*roles)[SketchJoint::r_shoulder];
    arm.elbow = (*roles)[SketchJoint::r_elbow];
    arm.wrist = (*roles)[SketchJoint::r_wrist];
  }
  double duration = 0;
  for (const auto& e : r.schedule.entries) duration = std::max(duration, e.end);
  const int frames = int(std::ceil(duration * o.fps)) + 1;
  std::vector<CharacterAnimation> out;
  for (const auto& ch : r.scene.characters) out.push_back(animateCharacter(ch, r, cache, **stand, arm, frames, o));
  return out;
}

}  // namespace ms::nl
