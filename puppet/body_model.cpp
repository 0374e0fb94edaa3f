#include "puppet/body_model.h"

#include <algorithm>
#include <cmath>

namespace ms::puppet {

namespace {

Quat triad(Vec3 a0, Vec3 b0, Vec3 a, Vec3 b) {
  // Rotation taking the frame (a0, b0) to (a, b): primary exact, secondary in its plane.
  auto frame = [](Vec3 p, Vec3 s, Mat3& m) {
    Vec3 x = normalized(p);
    Vec3 z = normalized(cross(x, s));
    Vec3 y = cross(z, x);
    for (int r = 0; r < 3; ++r) m.m[r][0] = x[r], m.m[r][1] = y[r], m.m[r][2] = z[r];
  };
  Mat3 f0, f1, r;
  frame(a0, b0, f0);
  frame(a, b, f1);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      double s = 0;
      for (int t = 0; t < 3; ++t) s += f1.m[i][t] * f0.m[k][t];
      r.m[i][k] = s;
    }
  return normalized(fromMatrix(r));
}

int need(const Skeleton& s, const char* name, std::string& missing) {
  int i = s.find(name);
  if (i < 0 && missing.empty()) missing = name;
  return i;
}

}  // namespace

Quat swingBetween(Vec3 a, Vec3 b) {
  a = normalized(a), b = normalized(b);
  double d = std::clamp(dot(a, b), -1.0, 1.0);
  Vec3 axis = cross(a, b);
  double s = length(axis);
  if (s < 1e-12) {
    if (d > 0) return {};
    Vec3 o = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return axisAngle(normalized(cross(a, o)), M_PI);
  }
  return axisAngle(axis * (1.0 / s), std::atan2(s, d));
}

Expected<BodyModel> makeBodyModel(std::shared_ptr<const Skeleton> skeleton) {
  BodyModel m;
  if (!skeleton) return Error{"", 0, "skeleton", "no skeleton"};
  const Skeleton& s = *skeleton;
  std::string miss;
  BodyJoints& j = m.j;
  j.root = need(s, "joint_Root", miss);
  j.hips = need(s, "Hips", miss);
  j.spine = need(s, "Spine", miss);
  j.chest = need(s, "Chest", miss);
  j.neck = need(s, "Neck", miss);
  j.head = need(s, "Head", miss);
  const char* sfx[2] = {"_L", "_R"};
  for (int k = 0; k < 2; ++k) {
    auto n = [&](const char* b) { return need(s, (std::string(b) + sfx[k]).c_str(), miss); };
    j.collar[k] = n("Shoulder");
    j.shoulder[k] = n("UpperArm");
    j.elbow[k] = n("LowerArm");
    j.wrist[k] = n("Hand");
    j.hip[k] = n("UpperLeg");
    j.knee[k] = n("LowerLeg");
    j.ankle[k] = n("Foot");
    j.toe[k] = n("Toes");
  }
  if (!miss.empty()) return Error{"", 0, "skeleton", "not the Bandai Namco hierarchy: no joint named " + miss};
  if (s.joints[j.hips].parent != j.root || s.joints[j.root].parent != -1)
    return Error{"", 0, "skeleton", "Hips must be the only child of the root joint_Root"};

  const int n = s.jointCount();
  // Desired standing direction of each joint's (first) child bone; zero = keep the parent's frame.
  std::vector<Vec3> dir(n);
  dir[j.spine] = dir[j.neck] = {0, 1, 0};
  for (int k = 0; k < 2; ++k) {
    double x = k == 0 ? 1 : -1;
    dir[j.collar[k]] = {x, 0, 0};
    dir[j.shoulder[k]] = normalized(Vec3{0.12 * x, -1, 0});
    dir[j.elbow[k]] = normalized(Vec3{0.04 * x, -1, 0.06});
    dir[j.hip[k]] = {0, -1, 0};
    dir[j.knee[k]] = {0, -1, 0};
    dir[j.ankle[k]] = normalized(Vec3{0, -0.35, 0.94});
  }
  std::vector<int> firstChild(n, -1);
  for (int c = 0; c < n; ++c)
    if (s.joints[c].parent >= 0 && firstChild[s.joints[c].parent] < 0) firstChild[s.joints[c].parent] = c;

  m.standingRot.assign(n, Quat{});
  m.standing.assign(n, Vec3{});
  for (int c = 0; c < n; ++c) {
    int p = s.joints[c].parent;
    Quat parentRot = p >= 0 ? m.standingRot[p] : Quat{};
    Quat w = parentRot;
    if (c == j.hips) {
      w = triad(s.joints[j.spine].offset, s.joints[j.hip[0]].offset - s.joints[j.hip[1]].offset, {0, 1, 0}, {1, 0, 0});
    } else if (c == j.chest) {
      w = triad(s.joints[j.neck].offset, s.joints[j.collar[0]].offset - s.joints[j.collar[1]].offset, {0, 1, 0},
                {1, 0, 0});
    } else if (firstChild[c] >= 0 && length(dir[c]) > 0) {
      Vec3 cur = rotate(parentRot, s.joints[firstChild[c]].offset);
      if (length(cur) > 1e-9) w = swingBetween(cur, dir[c]) * parentRot;
    }
    m.standingRot[c] = normalized(w);
    if (p >= 0 && c != j.hips) m.standing[c] = m.standing[p] + rotate(m.standingRot[p], s.joints[c].offset);
  }
  m.boneVector.assign(n, Vec3{});
  for (int c = 0; c < n; ++c)
    if (s.joints[c].parent >= 0 && c != j.hips) m.boneVector[c] = m.standing[c] - m.standing[s.joints[c].parent];
  m.upperArm = length(m.boneVector[j.elbow[0]]);
  m.foreArm = length(m.boneVector[j.wrist[0]]);
  m.thigh = length(m.boneVector[j.knee[0]]);
  m.shin = length(m.boneVector[j.ankle[0]]);
  m.standingHipsHeight = -std::min(m.standing[j.ankle[0]].y, m.standing[j.ankle[1]].y);
  m.skeleton = std::move(skeleton);
  return m;
}

Pose standingPose(const BodyModel& m, Vec3 hips) {
  Pose p;
  p.hips = hips;
  p.world.assign(m.skeleton->jointCount(), Quat{});
  return p;
}

void posePositions(const BodyModel& m, const Pose& p, std::vector<Vec3>& out) {
  const auto& js = m.skeleton->joints;
  out.resize(js.size());
  for (size_t c = 0; c < js.size(); ++c) {
    int par = js[c].parent;
    if (par < 0 || int(c) == m.j.hips)
      out[c] = p.hips;
    else
      out[c] = out[par] + rotate(p.world[par], m.boneVector[c]);
  }
}

void poseToFrame(const BodyModel& m, const Pose& p, Vec3* translations, Quat* rotations) {
  const auto& js = m.skeleton->joints;
  const int n = int(js.size());
  std::vector<Quat> w(n);
  for (int c = 0; c < n; ++c) {
    w[c] = c == m.j.root ? Quat{} : normalized(p.world[c] * m.standingRot[c]);
    int par = js[c].parent;
    rotations[c] = par < 0 ? w[c] : normalized(conjugate(w[par]) * w[c]);
    translations[c] = js[c].offset;
  }
  translations[m.j.root] = p.hips;
  translations[m.j.hips] = {0, 0, 0};
}

void aimBone(Pose& p, int joint, Vec3 childBone, Vec3 dir) {
  Vec3 cur = rotate(p.world[joint], childBone);
  if (length(cur) < 1e-9 || length(dir) < 1e-9) return;
  p.world[joint] = normalized(swingBetween(cur, dir) * p.world[joint]);
}

TwoLink solveTwoLink(Vec3 a, double l1, double l2, Vec3 target, Vec3 pole) {
  Vec3 d = target - a;
  double dist = length(d);
  Vec3 u = dist > 1e-9 ? d * (1.0 / dist) : Vec3{0, -1, 0};
  double lo = std::abs(l1 - l2) + 1e-3, hi = (l1 + l2) * (1 - 1e-6);
  double r = std::clamp(dist, lo, hi);
  Vec3 n = pole - u * dot(pole, u);
  if (length(n) < 1e-9) {
    Vec3 o = std::abs(u.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
    n = o - u * dot(o, u);
  }
  n = normalized(n);
  double ca = std::clamp((l1 * l1 + r * r - l2 * l2) / (2 * l1 * r), -1.0, 1.0);
  double sa = std::sqrt(std::max(0.0, 1 - ca * ca));
  TwoLink t;
  t.middle = a + u * (l1 * ca) + n * (l1 * sa);
  t.end = a + u * r;
  return t;
}

void placeLimb(const BodyModel& m, Pose& p, const std::vector<Vec3>& pos, int upper, int middle, int end, Vec3 target,
               Vec3 pole) {
  double l1 = length(m.boneVector[middle]), l2 = length(m.boneVector[end]);
  TwoLink t = solveTwoLink(pos[upper], l1, l2, target, pole);
  aimBone(p, upper, m.boneVector[middle], t.middle - pos[upper]);
  // The middle joint's frame follows the upper bone's swing, then aims.
  p.world[middle] = p.world[upper];
  aimBone(p, middle, m.boneVector[end], t.end - t.middle);
}

}  // namespace ms::puppet
