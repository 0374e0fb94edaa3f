#include "retrieval/histogram_features.h"

#include <cmath>

#include "motion/forward_kinematics.h"

namespace ms {

namespace {
using J = SketchJoint;

constexpr std::array<J, kTrackedJointCount> kTracked = {J::l_wrist,    J::r_wrist,    J::l_ankle, J::r_ankle,
                                                        J::l_elbow,    J::r_elbow,    J::l_knee,  J::r_knee,
                                                        J::l_shoulder, J::r_shoulder, J::head};
constexpr int kTrackedPairs = 10;  // tracked joints below this come in (left, right) pairs

// Segment masses (fraction of body mass) and the position of each segment's
// centre of mass along it (fraction from the proximal joint): de Leva, P.
// (1996) "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters",
// J. Biomechanics 29(9), Table 4, male column. Head+neck 6.94 %, trunk 43.46 %
// (CM 44.86 % from the neck towards the mid-hip point), upper arm 2.71 %
// (57.72 %), forearm 1.62 % (45.74 %), hand 0.61 %, thigh 14.16 % (40.95 %),
// shank 4.33 % (44.59 %), foot 1.37 % (44.15 % heel to toe). The skull top and
// finger tips are not in every skeleton, so the head's mass sits at the head
// joint, the hand's at the wrist, and without toes the foot's at the ankle.
struct Segment {
  J proximal, distal;
  double mass, cmFraction;
};
constexpr Segment kLimbSegments[] = {
    {J::l_shoulder, J::l_elbow, 0.0271, 0.5772}, {J::r_shoulder, J::r_elbow, 0.0271, 0.5772},
    {J::l_elbow, J::l_wrist, 0.0162, 0.4574},    {J::r_elbow, J::r_wrist, 0.0162, 0.4574},
    {J::l_wrist, J::l_wrist, 0.0061, 0.0},       {J::r_wrist, J::r_wrist, 0.0061, 0.0},
    {J::l_hip, J::l_knee, 0.1416, 0.4095},       {J::r_hip, J::r_knee, 0.1416, 0.4095},
    {J::l_knee, J::l_ankle, 0.0433, 0.4459},     {J::r_knee, J::r_ankle, 0.0433, 0.4459},
};
constexpr double kHeadMass = 0.0694, kTrunkMass = 0.4346, kTrunkCmFromNeck = 0.4486;
constexpr double kFootMass = 0.0137, kFootCm = 0.4415;

Vec3 at(const std::array<Vec3, kSketchJointCount>& p, J j) { return p[int(j)]; }

// Horizontal left axis of a pose: hips' and shoulders' right->left, averaged.
Vec3 leftAxis(const std::array<Vec3, kSketchJointCount>& p) {
  Vec3 a = (at(p, J::l_hip) - at(p, J::r_hip)) + (at(p, J::l_shoulder) - at(p, J::r_shoulder));
  a.y = 0;
  double l = length(a);
  return l > 1e-9 ? a * (1.0 / l) : Vec3{1, 0, 0};
}
}  // namespace

const char* featureJointName(int i) {
  static const char* n[] = {"l_wrist", "r_wrist", "l_ankle", "r_ankle"};
  return i >= 0 && i < kFeatureJointCount ? n[i] : "?";
}

Vec3 centreOfMass(const std::array<Vec3, kSketchJointCount>& p, bool hasToes) {
  Vec3 c = at(p, J::head) * kHeadMass;
  Vec3 midHip = (at(p, J::l_hip) + at(p, J::r_hip)) * 0.5;
  c = c + lerp(at(p, J::neck), midHip, kTrunkCmFromNeck) * kTrunkMass;
  for (const auto& s : kLimbSegments) c = c + lerp(at(p, s.proximal), at(p, s.distal), s.cmFraction) * s.mass;
  if (hasToes) {
    c = c + lerp(at(p, J::l_ankle), at(p, J::l_toe), kFootCm) * kFootMass;
    c = c + lerp(at(p, J::r_ankle), at(p, J::r_toe), kFootCm) * kFootMass;
  } else {
    c = c + (at(p, J::l_ankle) + at(p, J::r_ankle)) * kFootMass;
  }
  return c;  // masses sum to 1
}

std::array<Vec3, kSketchJointCount> standingPose(const std::array<Vec3, kSketchJointCount>& posed, bool hasToes) {
  auto r = [&](J j) { return posed[int(j)]; };
  Vec3 midHip = (r(J::l_hip) + r(J::r_hip)) * 0.5;
  Vec3 up = normalized(r(J::neck) - midHip);
  Vec3 left = r(J::l_hip) - r(J::r_hip);
  left = normalized(left - up * dot(left, up));
  Vec3 fwd = cross(left, up);
  std::array<Vec3, kSketchJointCount> p{};
  auto place = [&](J j) {
    Vec3 d = r(j) - r(J::root);
    p[int(j)] = {dot(d, left), dot(d, up), dot(d, fwd)};
  };
  for (J j : {J::root, J::spine, J::neck, J::head, J::l_shoulder, J::r_shoulder, J::l_hip, J::r_hip}) place(j);
  auto hang = [&](J parent, J child) {
    p[int(child)] = p[int(parent)] - Vec3{0, length(r(child) - r(parent)), 0};
  };
  hang(J::l_shoulder, J::l_elbow);
  hang(J::l_elbow, J::l_wrist);
  hang(J::r_shoulder, J::r_elbow);
  hang(J::r_elbow, J::r_wrist);
  hang(J::l_hip, J::l_knee);
  hang(J::l_knee, J::l_ankle);
  hang(J::r_hip, J::r_knee);
  hang(J::r_knee, J::r_ankle);
  for (auto [ankle, toe] : {std::pair{J::l_ankle, J::l_toe}, std::pair{J::r_ankle, J::r_toe}}) {
    double len = hasToes ? length(r(toe) - r(ankle)) : 0.0;
    p[int(toe)] = p[int(ankle)] + Vec3{0, 0, len};
  }
  return p;
}

DivisionPoints divisionPointsOf(const std::array<Vec3, kSketchJointCount>& p, bool hasToes) {
  Vec3 c = centreOfMass(p, hasToes);
  auto q = [&](J j) { return at(p, j) - c; };
  DivisionPoints d;
  d.xLeft = 0.5 * (q(J::l_wrist).x + q(J::l_ankle).x);
  d.xRight = 0.5 * (q(J::r_wrist).x + q(J::r_ankle).x);
  d.yUpper = 0.25 * (q(J::l_shoulder).y + q(J::l_elbow).y + q(J::r_shoulder).y + q(J::r_elbow).y);
  d.yLower = 0.25 * (q(J::l_knee).y + q(J::l_ankle).y + q(J::r_knee).y + q(J::r_ankle).y);
  return d;
}

BodyLocalMotion bodyLocalMotion(const Clip& clip, const JointRoles& roles) {
  std::vector<float> world(size_t(clip.frameCount) * clip.jointCount() * 3);
  clipPositions(clip, world);
  return bodyLocalMotion(clip, roles, world);
}

BodyLocalMotion bodyLocalMotion(const Clip& clip, const JointRoles& roles, std::span<const float> world) {
  if (world.size() != size_t(clip.frameCount) * clip.jointCount() * 3) return bodyLocalMotion(clip, roles);
  BodyLocalMotion m;
  m.frameCount = clip.frameCount;
  m.fps = clip.fps();
  const int n = clip.frameCount, nj = clip.jointCount();
  const bool hasToes = roles.has(J::l_toe) && roles.has(J::r_toe);
  auto canonical = [&](int f, std::array<Vec3, kSketchJointCount>& p) {
    const float* w = &world[size_t(f) * nj * 3];
    for (int k = 0; k < kSketchJointCount; ++k) {
      int j = roles.joint[k];
      p[k] = j >= 0 ? Vec3{w[j * 3], w[j * 3 + 1], w[j * 3 + 2]} : Vec3{};
    }
  };
  if (n > 0) {
    std::array<Vec3, kSketchJointCount> first{};
    canonical(0, first);
    auto sp = standingPose(first, hasToes);
    m.division = divisionPointsOf(sp, hasToes);
    m.legLength = std::max(1e-6, sp[int(J::l_hip)].y - sp[int(J::l_ankle)].y);
    m.armLength = std::max(1e-6, sp[int(J::l_shoulder)].y - sp[int(J::l_wrist)].y);
  }
  m.joints.resize(size_t(n) * kTrackedJointCount * 3);
  m.comVelocity.assign(size_t(n) * 3, 0.f);
  m.turnRate.assign(size_t(n), 0.f);
  m.trunkPitch.assign(size_t(n), 0.f);
  m.trunkRoll.assign(size_t(n), 0.f);
  std::vector<Vec3> com(n), left(n);
  std::array<Vec3, kSketchJointCount> p{};
  for (int f = 0; f < n; ++f) {
    canonical(f, p);
    com[f] = centreOfMass(p, hasToes);
    left[f] = leftAxis(p);
    Vec3 fwd = cross(left[f], Vec3{0, 1, 0});
    Vec3 trunk = at(p, J::neck) - (at(p, J::l_hip) + at(p, J::r_hip)) * 0.5;
    m.trunkPitch[f] = float(std::atan2(dot(trunk, fwd), trunk.y));
    m.trunkRoll[f] = float(std::atan2(dot(trunk, left[f]), trunk.y));
    float* out = &m.joints[size_t(f) * kTrackedJointCount * 3];
    for (int t = 0; t < kTrackedJointCount; ++t) {
      Vec3 d = at(p, kTracked[t]) - com[f];
      out[t * 3] = float(dot(d, left[f]));
      out[t * 3 + 1] = float(d.y);
      out[t * 3 + 2] = float(dot(d, fwd));
    }
  }
  // Central differences (one-sided at the ends), expressed in each frame's axes.
  for (int f = 0; f < n && n > 1; ++f) {
    int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
    double dt = (b - a) * clip.frameTime;
    Vec3 v = (com[b] - com[a]) * (1.0 / dt);
    Vec3 fwd = cross(left[f], Vec3{0, 1, 0});
    m.comVelocity[f * 3] = float(dot(v, left[f]));
    m.comVelocity[f * 3 + 1] = float(v.y);
    m.comVelocity[f * 3 + 2] = float(dot(v, fwd));
    // Turning about +Y: the left axis at b relative to a.
    double s = cross(left[a], left[b]).y, c = dot(left[a], left[b]);
    m.turnRate[f] = float(std::atan2(s, c) / dt);
  }
  return m;
}

Expected<BodyLocalMotion> bodyLocalMotion(const Clip& clip) {
  if (!clip.skeleton) return Error{clip.name, 0, "skeleton", "clip has no skeleton"};
  auto roles = mapJointRoles(*clip.skeleton);
  if (!roles) return roles.error();
  return bodyLocalMotion(clip, *roles);
}

BodyLocalMotion mirrored(const BodyLocalMotion& m) {
  BodyLocalMotion r = m;
  r.division.xLeft = -m.division.xRight;
  r.division.xRight = -m.division.xLeft;
  for (int f = 0; f < m.frameCount; ++f) {
    for (int t = 0; t < kTrackedJointCount; ++t) {
      int src = t < kTrackedPairs ? t ^ 1 : t;
      const float* a = m.joint(f, src);
      float* b = &r.joints[(size_t(f) * kTrackedJointCount + t) * 3];
      b[0] = -a[0];
      b[1] = a[1];
      b[2] = a[2];
    }
    r.comVelocity[f * 3] = -m.comVelocity[f * 3];
    r.turnRate[f] = -m.turnRate[f];
    r.trunkRoll[f] = -m.trunkRoll[f];
  }
  return r;
}

}  // namespace ms
