#include "refine/detail/frame_deltas.h"

#include <ceres/rotation.h>

#include "motion/forward_kinematics.h"

namespace ms::refine_detail {

void applyFrameDeltas(Clip& clip, int frame, int root, const std::vector<char>& active, const FrameDeltas& d,
                      int counterChild) {
  const Skeleton& s = *clip.skeleton;
  int parent = s.joints[root].parent;
  Quat parentRot;
  if (parent >= 0) parentRot = frameRotations(clip, frame)[parent];
  Vec3 dt{d.v[0], d.v[1], d.v[2]};
  clip.translation(frame, root) = clip.translation(frame, root) + rotate(conjugate(parentRot), dt);
  for (int j = 0; j < s.jointCount(); ++j) {
    if (!active[j]) continue;
    double q[4];
    ceres::AngleAxisToQuaternion(d.v.data() + 3 + 3 * j, q);
    clip.rotation(frame, j) = normalized(clip.rotation(frame, j) * Quat{q[0], q[1], q[2], q[3]});
  }
  if (counterChild >= 0 && active[root]) {
    double q[4];
    ceres::AngleAxisToQuaternion(d.v.data() + 3 + 3 * root, q);
    const Quat back = conjugate(Quat{q[0], q[1], q[2], q[3]});
    clip.rotation(frame, counterChild) = normalized(back * clip.rotation(frame, counterChild));
  }
}

void markAncestors(const Skeleton& s, int root, int target, std::vector<char>& active) {
  if (!isDescendantOrSelf(s, target, root)) return;
  for (int j = target; j != root;) {
    j = s.joints[j].parent;
    active[j] = 1;
  }
}

bool isDescendantOrSelf(const Skeleton& s, int joint, int ancestor) {
  for (int j = joint; j >= 0; j = s.joints[j].parent)
    if (j == ancestor) return true;
  return false;
}

}  // namespace ms::refine_detail
