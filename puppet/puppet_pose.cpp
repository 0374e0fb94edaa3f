#include "puppet/puppet_pose.h"

#include <cmath>

#include "puppet/puppet_engine.h"

namespace ms::puppet {

std::vector<int> puppetRowsOfJoints(const BodyModel& m, const std::vector<std::string>& names) {
  std::vector<int> row(size_t(m.skeleton->jointCount()), -1);
  for (int i = 0; i < kPuppetJoints && i < int(names.size()); ++i) {
    int j = m.skeleton->find(names[i]);
    if (j >= 0) row[size_t(j)] = i;
  }
  return row;
}

void applyPuppetAngles(const BodyModel& m, const std::vector<int>& row, const PuppetAngles& a, Quat r, Vec3 hips,
                       Pose& out) {
  const Skeleton& s = *m.skeleton;
  out.hips = hips;
  out.world.assign(size_t(s.jointCount()), Quat{});
  for (int j = 0; j < s.jointCount(); ++j) {
    if (j == m.j.root) continue;
    int p = s.joints[j].parent;
    Quat base = (j == m.j.hips || p < 0 || p == m.j.root) ? r : out.world[size_t(p)];
    if (row[size_t(j)] >= 0) {
      int i = row[size_t(j)] * 3;
      base = base * eulerZXYApplied({a[i], a[i + 1], a[i + 2]});  // eq. 3.2's angles of joint i
    }
    out.world[size_t(j)] = normalized(base);
  }
}

Expected<PuppetAngles> puppetAnglesFromFrame(const BodyModel& m, const std::vector<std::string>& names,
                                             const Clip& clip, int frame) {
  if (!clip.skeleton || frame < 0 || frame >= clip.frameCount)
    return Error{clip.name, 0, "frame", "frame " + std::to_string(frame) + " is not in the clip"};
  const Skeleton& cs = *clip.skeleton;
  // The clip's world rotations (W = W_parent * local).
  std::vector<Quat> w(size_t(cs.jointCount()));
  for (int c = 0; c < cs.jointCount(); ++c) {
    int p = cs.joints[c].parent;
    w[size_t(c)] = normalized(p < 0 ? clip.rotation(frame, c) : w[size_t(p)] * clip.rotation(frame, c));
  }
  // G of every model joint relative to standing: G = W * S^-1.
  const Skeleton& ms = *m.skeleton;
  std::vector<Quat> g(size_t(ms.jointCount()));
  for (int j = 0; j < ms.jointCount(); ++j) {
    int c = cs.find(ms.joints[j].name);
    g[size_t(j)] = c < 0 ? Quat{} : normalized(w[size_t(c)] * conjugate(m.standingRot[size_t(j)]));
  }
  Vec3 f = rotate(g[size_t(m.j.hips)], {0, 0, 1});
  Quat heading = axisAngle({0, 1, 0}, std::hypot(f.x, f.z) > 1e-9 ? std::atan2(f.x, f.z) : 0.0);
  PuppetAngles a{};
  const Channel yxz[3] = {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation};  // R = Ry Rx Rz
  for (int i = 0; i < kPuppetJoints; ++i) {
    int j = i < int(names.size()) ? ms.find(names[i]) : -1;
    if (j < 0 || cs.find(names[i]) < 0)
      return Error{clip.name, 0, "joints", "the clip has no joint \"" + (i < int(names.size()) ? names[i] : "") + "\""};
    int p = ms.joints[j].parent;
    Quat base = (j == m.j.hips || p < 0 || p == m.j.root) ? heading : g[size_t(p)];
    double deg[3];
    quatToEuler(normalized(conjugate(base) * g[size_t(j)]), yxz, deg);
    a[i * 3 + 0] = deg[1], a[i * 3 + 1] = deg[0], a[i * 3 + 2] = deg[2];
  }
  return a;
}

}  // namespace ms::puppet
