#include "refine/foot_contact.h"

#include <algorithm>
#include <limits>

#include "motion/forward_kinematics.h"

namespace ms {

FootContacts detectFootContacts(const Clip& clip, const JointRoles& roles, const FootContactOptions& o) {
  FootContacts c;
  for (SketchJoint s : {SketchJoint::l_ankle, SketchJoint::r_ankle, SketchJoint::l_toe, SketchJoint::r_toe})
    if (roles.has(s)) c.joints.push_back(roles[s]);
  const int n = clip.frameCount, J = clip.jointCount();
  std::vector<float> P = clipPositions(clip);
  auto at = [&](int f, int j) {
    return Vec3{P[(size_t(f) * J + j) * 3], P[(size_t(f) * J + j) * 3 + 1], P[(size_t(f) * J + j) * 3 + 2]};
  };
  double maxStep = o.maxSpeed * clip.frameTime;
  for (int j : c.joints) {
    double lowest = std::numeric_limits<double>::infinity();
    for (int f = 0; f < n; ++f) lowest = std::min(lowest, at(f, j).y);
    std::vector<char> planted(n, 0);
    for (int f = 0; f < n; ++f) {
      // Speed from the central difference (one-sided at the ends).
      int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
      double step = b > a ? length(at(b, j) - at(a, j)) / (b - a) : 0.0;
      planted[f] = at(f, j).y <= lowest + o.heightAboveLowest && step <= maxStep;
    }
    c.planted.push_back(std::move(planted));
  }
  return c;
}

double footSkate(const Clip& clip, const FootContacts& c) {
  const int n = clip.frameCount, J = clip.jointCount();
  std::vector<float> P = clipPositions(clip);
  double sum = 0;
  int count = 0;
  for (size_t k = 0; k < c.joints.size(); ++k) {
    int j = c.joints[k];
    for (int f = 0; f + 1 < n; ++f) {
      if (!c.planted[k][f] || !c.planted[k][f + 1]) continue;
      const float* a = &P[(size_t(f) * J + j) * 3];
      const float* b = &P[(size_t(f + 1) * J + j) * 3];
      sum += std::hypot(double(b[0] - a[0]), double(b[2] - a[2]));
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

}  // namespace ms
