#include "motion/foot_plant.h"

#include <algorithm>
#include <limits>

#include "motion/forward_kinematics.h"

namespace ms {

std::optional<FootRig> footRig(const JointRoles& r) {
  FootRig rig;
  const SketchJoint hips[2] = {SketchJoint::l_hip, SketchJoint::r_hip};
  const SketchJoint knees[2] = {SketchJoint::l_knee, SketchJoint::r_knee};
  const SketchJoint ankles[2] = {SketchJoint::l_ankle, SketchJoint::r_ankle};
  for (int side = 0; side < 2; ++side) {
    if (!r.has(hips[side]) || !r.has(knees[side]) || !r.has(ankles[side])) return std::nullopt;
    rig.legs[side] = {r[hips[side]], r[knees[side]], r[ankles[side]]};
  }
  const SketchJoint shoulders[2] = {SketchJoint::l_shoulder, SketchJoint::r_shoulder};
  const SketchJoint elbows[2] = {SketchJoint::l_elbow, SketchJoint::r_elbow};
  const SketchJoint wrists[2] = {SketchJoint::l_wrist, SketchJoint::r_wrist};
  for (int side = 0; side < 2; ++side)
    if (r.has(shoulders[side]) && r.has(elbows[side]) && r.has(wrists[side]))
      rig.arms[side] = {r[shoulders[side]], r[elbows[side]], r[wrists[side]]};
  return rig;
}

std::vector<std::uint8_t> detectPlantedFeet(const Clip& clip, const FootRig& rig, const PlantOptions& o) {
  const int n = clip.frameCount, J = clip.jointCount();
  std::vector<std::uint8_t> planted(size_t(n) * 2, 0);
  if (n == 0) return planted;
  std::vector<float> P = clipPositions(clip);
  auto at = [&](int f, int j) {
    const float* p = &P[(size_t(f) * J + j) * 3];
    return Vec3{p[0], p[1], p[2]};
  };
  const double maxStep = o.maxSpeed * clip.frameTime;
  for (int side = 0; side < 2; ++side) {
    const int a = rig.legs[side].end;
    double lowest = std::numeric_limits<double>::max();
    for (int f = 0; f < n; ++f) lowest = std::min(lowest, at(f, a).y);
    for (int f = 0; f < n; ++f) {
      // Speed by central difference (one-sided at the ends).
      const int f0 = std::max(0, f - 1), f1 = std::min(n - 1, f + 1);
      const double step = f1 > f0 ? length(at(f1, a) - at(f0, a)) / (f1 - f0) : 0;
      planted[size_t(f) * 2 + side] = at(f, a).y <= lowest + o.heightAboveLowest && step <= maxStep;
    }
  }
  return planted;
}

}  // namespace ms
