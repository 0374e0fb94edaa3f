// Benchmark support: sketches drawn the way people draw them. A person's
// stick figure has its own proportions (legs, arms, torso, head, hip and
// shoulder widths), consistent across the T-pose, the two postures and the
// lines of one drawing; the hand adds noise; the performance drawn is one
// the library does not hold, sometimes its mirror image (the other hand).
// Header-only: each bench_*.cpp is one program (bench/CMakeLists.txt).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/joint_roles.h"
#include "motion/mirror.h"
#include "refine/metrics.h"
#include "refine/trajectory.h"
#include "sketch/figure_reading.h"
#include "testsupport/pen_wobble.h"
#include "testsupport/refine_sketch.h"
#include "testsupport/synthetic_sketch.h"

namespace ms::bench {

// Factors on the skeleton's bone lengths, per body part (1 = the skeleton's).
struct ArtistStyle {
  double legs = 1, arms = 1, torso = 1, head = 1, hips = 1, shoulders = 1;
};

// Legs 20-50% shorter or longer, hips and shoulders 0.7-1.3x as wide, the
// torso 1-1.35x as long, arms 0.85-1.2x, the head 0.8-1.5x.
inline ArtistStyle randomArtistStyle(std::mt19937& rng) {
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  ArtistStyle s;
  s.legs = u(0, 1) < 0.5 ? u(0.5, 0.8) : u(1.2, 1.5);
  s.arms = u(0.85, 1.2), s.torso = u(1.0, 1.35), s.head = u(0.8, 1.5);
  s.hips = u(0.7, 1.3), s.shoulders = u(0.7, 1.3);
  return s;
}

namespace detail {
inline bool descendantOrSelf(const Skeleton& s, int j, int ancestor) {
  for (int a = j; a >= 0; a = s.joints[a].parent)
    if (a == ancestor) return true;
  return false;
}
}  // namespace detail

// The factor of the bone from joint j's parent to j.
inline double partFactor(const Skeleton& s, const JointRoles& roles, int j, const ArtistStyle& st) {
  using detail::descendantOrSelf;
  auto is = [&](SketchJoint r) { return roles.has(r) ? roles[r] : -2; };
  const int lh = is(SketchJoint::l_hip), rh = is(SketchJoint::r_hip), ls = is(SketchJoint::l_shoulder),
            rs = is(SketchJoint::r_shoulder), chest = is(SketchJoint::spine), neck = is(SketchJoint::neck);
  if (s.joints[j].parent < 0) return 1;
  if (j == lh || j == rh) return st.hips;
  if ((lh >= 0 && descendantOrSelf(s, j, lh)) || (rh >= 0 && descendantOrSelf(s, j, rh))) return st.legs;
  if (j != ls && j != rs && ((ls >= 0 && descendantOrSelf(s, j, ls)) || (rs >= 0 && descendantOrSelf(s, j, rs))))
    return st.arms;
  for (int sh : {ls, rs})
    if (sh >= 0 && descendantOrSelf(s, sh, j) && chest >= 0 && j != chest && descendantOrSelf(s, j, chest))
      return st.shoulders;
  if (neck >= 0 && j != neck && descendantOrSelf(s, j, neck)) return st.head;
  return st.torso;
}

// The clip on a skeleton of the artist's proportions: every bone offset (rest
// and per frame, End Sites too) times its part's factor; rotations and the
// root translation unchanged.
inline Clip withArtistProportions(const Clip& clip, const JointRoles& roles, const ArtistStyle& st) {
  auto s = std::make_shared<Skeleton>(*clip.skeleton);
  Clip out = clip;
  for (int j = 0; j < s->jointCount(); ++j) {
    const double k = partFactor(*clip.skeleton, roles, j, st);
    if (s->joints[j].parent < 0) continue;
    s->joints[j].offset = s->joints[j].offset * k;
    s->joints[j].endSite = s->joints[j].endSite * partFactor(*clip.skeleton, roles, j, st);
    for (int f = 0; f < clip.frameCount; ++f) out.translation(f, j) = clip.translation(f, j) * k;
  }
  out.skeleton = s;
  return out;
}

// Habits of a hand that draws stick figures (the new user's drawing, bench/RESULTS.md session 21), each
// kept alike across one drawing, applied to the figures as drawn (canvas, y down) before the hand's noise:
// - legSplayDegrees: each leg turned about its hip away from the other on the canvas (an inverted V), in the
//   T-pose and both postures alike, as far as the figure shows its hips side by side (none in a side view);
// - hangingArmLengthening: each arm (both bones) drawn 1 + h * (how far the arm points down: the
//   shoulder-to-wrist direction's canvas y, 0 when level or raised) times its length, so a hanging arm is
//   longer than the T-pose's level one;
// - postureHipSpread: in the two postures the hips drawn this times as far from the root as the figure puts
//   them (their legs moved along); the T-pose's as they are;
// - shoulderSlopeDegrees: each neck-to-shoulder bone turned down on the canvas about the neck (its arm
//   moved along, not turned), in all three figures.
struct DrawingHabits {
  double legSplayDegrees = 0, hangingArmLengthening = 0, postureHipSpread = 1, shoulderSlopeDegrees = 0;
};

// One hand's habits, as the new user's drawing has them: legs 12-30 degrees off vertical, hanging arms
// 1.15-1.45x, the postures' hips 0.55-0.9 of their spread, shoulders 8-25 degrees down from level.
inline DrawingHabits randomDrawingHabits(std::mt19937& rng) {
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  DrawingHabits h;
  h.legSplayDegrees = u(12, 30), h.hangingArmLengthening = u(0.15, 0.45);
  h.postureHipSpread = u(0.55, 0.9), h.shoulderSlopeDegrees = u(8, 25);
  return h;
}

// `h` applied to one figure as drawn; `posture`: the initial or closing figure (the hips' spread),
// `tposeSide[k]` the T-pose's side (-1 left, +1 right on the canvas) of the left (k = 0) and right hip, used
// where this figure's hips are within 2 px of each other; `tposeHipsPx` the T-pose's hips' canvas spread.
inline void applyDrawingHabits(Figure& f, const DrawingHabits& h, bool posture, const std::array<double, 2>& tposeSide,
                               double tposeHipsPx) {
  using J = SketchJoint;
  if (!f.has(J::root) || !f.has(J::l_hip) || !f.has(J::r_hip)) return;
  const Vec2 root = f.at(J::root);
  // The legs spread as far as the body's frontal plane shows them: fully where the hips are seen as wide as
  // the (frontal) T-pose's, none in a side view.
  const double hipsDx = f.at(J::l_hip).x - f.at(J::r_hip).x;
  const double shown = tposeHipsPx > 1e-9 ? std::min(1.0, std::abs(hipsDx) / tposeHipsPx) : 1.0;
  if (posture && h.postureHipSpread != 1)
    for (J hip : {J::l_hip, J::r_hip}) moveSubtree(f, hip, (f.at(hip) - root) * (h.postureHipSpread - 1));
  const double splay = h.legSplayDegrees * M_PI / 180 * shown;
  for (int k = 0; k < 2 && splay != 0; ++k) {
    const J hip = k == 0 ? J::l_hip : J::r_hip, knee = k == 0 ? J::l_knee : J::r_knee;
    const double side = std::abs(hipsDx) > 2 ? ((k == 0) == (hipsDx < 0) ? -1.0 : 1.0) : tposeSide[size_t(k)];
    turnSubtree(f, knee, f.at(hip), side < 0 ? splay : -splay);  // +angle turns a downward bone to the left
  }
  const double slope = h.shoulderSlopeDegrees * M_PI / 180;
  for (J sh : {J::l_shoulder, J::r_shoulder}) {
    if (slope == 0 || !f.has(sh) || !f.has(J::neck)) continue;
    const Vec2 v = f.at(sh) - f.at(J::neck);
    if (length(v) < 1e-9) continue;
    // Down on the canvas (+y): a bone pointing right turns by +angle, left by -angle; the more it points
    // sideways, the more of the slope it gets (a bone seen end-on has none to show). The arm moves with the
    // shoulder, its direction kept (a T-pose's arms still held out level).
    const double a = slope * v.x / length(v), c = std::cos(a), sn = std::sin(a);
    moveSubtree(f, sh, f.at(J::neck) + Vec2{c * v.x - sn * v.y, sn * v.x + c * v.y} - f.at(sh));
  }
  for (int k = 0; k < 2 && h.hangingArmLengthening != 0; ++k) {
    const J sh = k == 0 ? J::l_shoulder : J::r_shoulder, el = k == 0 ? J::l_elbow : J::r_elbow,
            wr = k == 0 ? J::l_wrist : J::r_wrist;
    if (!f.has(sh) || !f.has(el) || !f.has(wr)) continue;
    const Vec2 arm = f.at(wr) - f.at(sh);
    const double down = length(arm) > 1e-9 ? std::max(0.0, arm.y / length(arm)) : 0.0;
    const double grow = h.hangingArmLengthening * down;
    const Vec2 upper = f.at(el) - f.at(sh), fore = f.at(wr) - f.at(el);
    moveSubtree(f, el, upper * grow);
    moveSubtree(f, wr, fore * grow);
  }
}

// `h` applied to a drawing's three figures alike.
inline void applyDrawingHabits(SketchDocument& doc, const DrawingHabits& h) {
  using J = SketchJoint;
  std::array<double, 2> side = {-1, 1};
  double hipsPx = 0;
  const Figure& t = doc.tpose;
  if (t.has(J::l_hip) && t.has(J::r_hip)) {
    const double s = t.at(J::l_hip).x < t.at(J::r_hip).x ? -1.0 : 1.0;
    side = {s, -s}, hipsPx = std::abs(t.at(J::l_hip).x - t.at(J::r_hip).x);
  }
  applyDrawingHabits(doc.tpose, h, false, side, hipsPx);
  applyDrawingHabits(doc.initial, h, true, side, hipsPx);
  applyDrawingHabits(doc.closing, h, true, side, hipsPx);
}

struct DrawingOptions {
  double artistShare = 0.75;  // share of drawings with the artist's own proportions (else the skeleton's)
  double mirrorShare = 0.5;   // share of performances drawn as their mirror image
  double figureJitterPx = 4;  // per drawn joint (1000 px high figure)
  double boneError = 0.08;    // each drawn bone's length off by up to this fraction
  double lineWobblePx = 2;    // a hand's low-frequency wobble on the lines (testsupport/pen_wobble.h)
  int minFrames = 40, maxFrames = 90;
  // A motion in place (the root's canvas travel under this share of the figure's height) drawn with its
  // closing figure beside the first instead of over it, this share of the height to the right, its lines
  // moved along with it from none at their start to all at their end; 0: where the motion puts it.
  double besideInPlace = 0;
  bool besideLinesFollow = true;  // its lines drawn on to the closing figure beside (false: about the first figure)
  double inPlaceTravel = 0.3;
  int lines = 2;  // motion lines drawn, on the joints that travel farthest (0: the two postures alone)
  // Drawing habits (DrawingHabits) on every drawing, drawn from a generator of their own seeded by the
  // drawing (so the drawings, their views and noise are the same as without).
  bool habits = false;
  // With habits: only this one of them ("legs", "arms", "hips", "shoulders"; "" = all), the others at none.
  std::string habitOnly;
};

// A bench's --habits value: 0, 1 (all habits) or one habit's name (DrawingOptions::habitOnly); false when
// it is none of these.
inline bool parseHabitsFlag(const std::string& v, DrawingOptions& o) {
  if (v != "0" && v != "1" && v != "legs" && v != "arms" && v != "hips" && v != "shoulders") return false;
  o.habits = v != "0";
  o.habitOnly = v == "0" || v == "1" ? "" : v;
  return true;
}

struct Drawing {
  SketchDocument doc;
  Clip truth;        // the performance drawn (mirrored when `mirrored`), skeleton proportions
  std::string clip;  // the library clip it came from
  int startFrame = 0, endFrame = 0;
  bool mirrored = false, artist = false;
  ArtistStyle style;
  std::optional<DrawingHabits> habits;  // DrawingOptions::habits
  double yawDegrees = 0, elevationDegrees = 0;
  std::vector<SketchJoint> lines;
  bool beside = false;  // its closing figure drawn beside the first (DrawingOptions::besideInPlace)
};

inline double polylineLength(const std::vector<Vec2>& p) {
  double L = 0;
  for (size_t i = 1; i < p.size(); ++i) L += length(p[i] - p[i - 1]);
  return L;
}

// A drawing of a random segment of `b` from a random view (all around,
// 0-15 degrees from above; a 1000 px high figure): the T-pose, both postures
// and lines on the two joints among root, wrists and ankles that travel
// farthest on the canvas, in the artist's proportions, with a hand's noise.
inline Drawing drawPerformance(const Clip& b, const JointRoles& roles, std::mt19937& rng, const DrawingOptions& o) {
  Drawing d;
  auto u = [&](double a, double c) { return std::uniform_real_distribution<double>(a, c)(rng); };
  const int len = std::min(std::uniform_int_distribution<int>(o.minFrames, o.maxFrames)(rng), b.frameCount - 1);
  d.startFrame = std::uniform_int_distribution<int>(0, b.frameCount - 1 - len)(rng);
  d.endFrame = d.startFrame + len;
  d.clip = b.name;
  Clip seg = subClip(b, d.startFrame, d.endFrame);
  d.mirrored = u(0, 1) < o.mirrorShare;
  if (d.mirrored) seg = mirrorClip(seg);
  // The artist draws the T-pose beside the figures: the segment starts where the rest pose stands.
  const Vec3 r0 = seg.translation(0, 0);
  transformClip(seg, 0.0, Vec3{-r0.x, 0.0, -r0.z});
  d.truth = seg;
  d.artist = u(0, 1) < o.artistShare;
  if (d.artist) d.style = randomArtistStyle(rng);
  d.yawDegrees = u(0, 360), d.elevationDegrees = u(0, 15);
  const SketchCamera cam = cameraForClip(seg, 0, d.yawDegrees, d.elevationDegrees, 1000.0);
  const Clip drawn = d.artist ? withArtistProportions(seg, roles, d.style) : seg;
  // A motion in place drawn beside (o.besideInPlace) has no root line: a line from the first figure's root
  // to the closing one beside it would say the body travels there.
  const std::vector<Vec2> rootPath = projectedPath(drawn, roles[SketchJoint::root], cam);
  const bool besideIt = o.besideInPlace > 0 && rootPath.size() > 1 &&
                        length(rootPath.back() - rootPath.front()) < o.inPlaceTravel * 1000.0;
  std::vector<std::pair<double, SketchJoint>> travel;
  for (SketchJoint j :
       {SketchJoint::root, SketchJoint::l_wrist, SketchJoint::r_wrist, SketchJoint::l_ankle, SketchJoint::r_ankle})
    if (!besideIt || j != SketchJoint::root)
      travel.push_back({-polylineLength(projectedPath(drawn, roles[j], cam)), j});
  std::sort(travel.begin(), travel.end());
  d.lines.clear();
  for (int k = 0; k < std::min<int>(o.lines, int(travel.size())); ++k) d.lines.push_back(travel[size_t(k)].second);
  d.doc = sketchFromClip(drawn, roles, cam, d.lines);
  const SketchDocument clean = d.doc;
  if (o.habits) {
    std::seed_seq seq{unsigned(d.startFrame), unsigned(d.endFrame), unsigned(std::hash<std::string>{}(b.name)),
                      unsigned(d.yawDegrees * 1e6), unsigned(d.elevationDegrees * 1e6), unsigned(d.mirrored)};
    std::mt19937 own(seq);
    d.habits = randomDrawingHabits(own);
    const std::string& only = o.habitOnly;
    if (!only.empty()) {
      if (only != "legs") d.habits->legSplayDegrees = 0;
      if (only != "arms") d.habits->hangingArmLengthening = 0;
      if (only != "hips") d.habits->postureHipSpread = 1;
      if (only != "shoulders") d.habits->shoulderSlopeDegrees = 0;
    }
    applyDrawingHabits(d.doc, *d.habits);  // the lines below are drawn on from the figures as drawn
  }
  for (Figure* f : {&d.doc.tpose, &d.doc.initial, &d.doc.closing})
    addFigureNoise(*f, rng, o.boneError, o.figureJitterPx);
  // Each line is drawn on from the figures' joints as drawn.
  for (Trajectory& tr : d.doc.trajectories) {
    if (tr.points.size() < 2) continue;
    const Vec2 d0 = d.doc.initial.at(tr.joint) - clean.initial.at(tr.joint);
    const Vec2 d1 = d.doc.closing.at(tr.joint) - clean.closing.at(tr.joint);
    for (size_t i = 0; i < tr.points.size(); ++i) {
      const double t = double(i) / double(tr.points.size() - 1);
      tr.points[i].x += d0.x * (1 - t) + d1.x * t, tr.points[i].y += d0.y * (1 - t) + d1.y * t;
    }
  }
  if (besideIt) {
    const double height = 1000.0;  // (cameraForClip's figure height)
    moveClosingFigure(d.doc, {o.besideInPlace * height, 0}, o.besideLinesFollow);
    d.beside = true;
  }
  addPenWobble(d.doc, o.lineWobblePx, unsigned(rng()));
  return d;
}

// Action class of a Bandai Namco clip name ("dataset-1_walk-left_happy_001"
// -> "walk-left"), with the classes a reader takes as the same action
// merged: run = dash, wave = bye = byebye.
inline std::string actionClass(const std::string& clipName) {
  std::string n = clipName;
  if (const size_t m = n.find(kMirroredSuffix); m != std::string::npos) n.resize(m);
  const size_t a = n.find('_'), b = a == std::string::npos ? a : n.find('_', a + 1);
  std::string c = a == std::string::npos ? n : n.substr(a + 1, b == std::string::npos ? b : b - a - 1);
  if (c == "dash") c = "run";
  if (c == "bye" || c == "byebye") c = "wave";
  return c;
}

// Style of a Bandai Namco clip name ("dataset-1_walk-left_happy_001" ->
// "happy"): the performance's manner, shared by one performer's clips.
inline std::string styleOf(const std::string& clipName) {
  const size_t a = clipName.find('_'), b = a == std::string::npos ? a : clipName.find('_', a + 1);
  if (b == std::string::npos) return "";
  const size_t c = clipName.find('_', b + 1);
  return clipName.substr(b + 1, c == std::string::npos ? c : c - b - 1);
}

// Angle (degrees) between each of the 15 posture bones of two poses (sketchBones() order; a bone whose joints
// are unmapped left out), each in its own body's heading frame (turned about Y so the hips face +Z).
inline std::vector<double> poseBoneAnglesDegrees(const Clip& a, int fa, const Clip& b, int fb,
                                                 const JointRoles& roles);

// Mean angle (degrees) between the 15 posture bones of two poses, each in
// its own body's heading frame (turned about Y so the hips face +Z): how far
// apart the poses are, whatever the view and place.
inline double poseAngleDegrees(const Clip& a, int fa, const Clip& b, int fb, const JointRoles& roles) {
  auto bones = [&](const Clip& c, int f) {
    const std::vector<Vec3> P = framePositions(c, f);
    Vec3 lat = P[roles[SketchJoint::l_hip]] - P[roles[SketchJoint::r_hip]];
    const double yaw = std::atan2(lat.z, lat.x);  // lateral onto +X
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    std::vector<Vec3> out;
    const auto all = sketchBones();
    for (int k = 0; k < 15; ++k) {
      auto [p, q] = all[k];
      if (!roles.has(p) || !roles.has(q)) continue;
      Vec3 v = P[roles[q]] - P[roles[p]];
      out.push_back(normalized(Vec3{cy * v.x + sy * v.z, v.y, -sy * v.x + cy * v.z}));
    }
    return out;
  };
  const std::vector<Vec3> x = bones(a, fa), y = bones(b, fb);
  double sum = 0;
  for (size_t k = 0; k < x.size() && k < y.size(); ++k)
    sum += std::acos(std::clamp(dot(x[k], y[k]), -1.0, 1.0)) * 180 / M_PI;
  return x.empty() ? 0 : sum / double(x.size());
}

inline std::vector<double> poseBoneAnglesDegrees(const Clip& a, int fa, const Clip& b, int fb,
                                                 const JointRoles& roles) {
  std::vector<double> out;
  const auto all = sketchBones();
  // One bone at a time through poseAngleDegrees' own frame: the same angles it averages.
  auto dir = [&](const Clip& c, int f, SketchJoint p, SketchJoint q) {
    const std::vector<Vec3> P = framePositions(c, f);
    const Vec3 lat = P[roles[SketchJoint::l_hip]] - P[roles[SketchJoint::r_hip]];
    const double yaw = std::atan2(lat.z, lat.x), cy = std::cos(yaw), sy = std::sin(yaw);
    const Vec3 v = P[roles[q]] - P[roles[p]];
    return normalized(Vec3{cy * v.x + sy * v.z, v.y, -sy * v.x + cy * v.z});
  };
  for (int k = 0; k < 15; ++k) {
    auto [p, q] = all[k];
    if (!roles.has(p) || !roles.has(q)) continue;
    out.push_back(std::acos(std::clamp(dot(dir(a, fa, p, q), dir(b, fb, p, q)), -1.0, 1.0)) * 180 / M_PI);
  }
  return out;
}

// Height of the lowest joint of each frame (file units, Y up).
inline std::vector<double> lowestJointHeights(const Clip& c) {
  std::vector<double> h;
  for (int f = 0; f < c.frameCount; ++f) {
    const std::vector<Vec3> P = framePositions(c, f);
    double m = 1e300;
    for (const Vec3& p : P) m = std::min(m, p.y);
    h.push_back(m);
  }
  return h;
}

}  // namespace ms::bench
