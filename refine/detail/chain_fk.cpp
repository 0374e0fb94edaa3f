#include "refine/detail/chain_fk.h"

#include <algorithm>
#include <cassert>

#include "motion/forward_kinematics.h"

namespace ms::refine_detail {

Chain buildChain(const Clip& ref, int frame, int rootJoint, int target, const std::vector<char>& active,
                 int counterChild) {
  const Skeleton& s = *ref.skeleton;
  std::vector<int> path;
  for (int j = target; j >= 0; j = s.joints[j].parent) {
    path.push_back(j);
    if (j == rootJoint) break;
  }
  assert(!path.empty() && path.back() == rootJoint);
  std::reverse(path.begin(), path.end());

  // Links above the first active one do not change during the solve: they
  // fold into the anchor (the world frame of the first kept link's parent).
  size_t first = path.size() - 1;
  for (size_t i = 0; i + 1 < path.size(); ++i)
    if (active[path[i]]) {
      first = i;
      break;
    }
  Chain c;
  int parent = s.joints[path[first]].parent;
  if (parent >= 0) {
    std::vector<Vec3> P(s.jointCount());
    std::vector<Quat> W(s.jointCount());
    poseWorldPositions(s, &ref.translation(frame, 0), &ref.rotation(frame, 0), P.data(), W.data());
    c.anchorPos[0] = P[parent].x, c.anchorPos[1] = P[parent].y, c.anchorPos[2] = P[parent].z;
    c.anchorRot[0] = W[parent].w, c.anchorRot[1] = W[parent].x, c.anchorRot[2] = W[parent].y,
    c.anchorRot[3] = W[parent].z;
  }
  for (size_t i = first; i < path.size(); ++i) {
    int j = path[i];
    ChainLink l;
    l.joint = j;
    Vec3 t = ref.translation(frame, j);
    Quat r = ref.rotation(frame, j);
    l.T[0] = t.x, l.T[1] = t.y, l.T[2] = t.z;
    l.R[0] = r.w, l.R[1] = r.x, l.R[2] = r.y, l.R[3] = r.z;
    if (i + 1 < path.size() && active[j]) {
      c.blockJoints.push_back(j);
      l.block = int(c.blockJoints.size());
      l.leverOnly = j == rootJoint && counterChild >= 0 && path[i + 1] == counterChild;
    }
    c.links.push_back(l);
  }
  return c;
}

}  // namespace ms::refine_detail
