#include "motion/forward_kinematics.h"

#include <cassert>

namespace ms {

void poseWorldPositions(const Skeleton& s, const Vec3* T, const Quat* R, Vec3* P, Quat* W) {
  const int J = s.jointCount();
  std::vector<Quat> local;
  Quat* w = W;
  if (!w) {
    local.resize(J);
    w = local.data();
  }
  for (int j = 0; j < J; ++j) {
    int p = s.joints[j].parent;
    if (p < 0) {
      P[j] = T[j];
      w[j] = R[j];
    } else {
      P[j] = P[p] + rotate(w[p], T[j]);
      w[j] = w[p] * R[j];
    }
  }
}

std::vector<Vec3> framePositions(const Clip& clip, int f) {
  std::vector<Vec3> p(clip.jointCount());
  poseWorldPositions(*clip.skeleton, &clip.translation(f, 0), &clip.rotation(f, 0), p.data());
  return p;
}

std::vector<Quat> frameRotations(const Clip& clip, int f) {
  std::vector<Vec3> p(clip.jointCount());
  std::vector<Quat> r(clip.jointCount());
  poseWorldPositions(*clip.skeleton, &clip.translation(f, 0), &clip.rotation(f, 0), p.data(), r.data());
  return r;
}

void clipPositions(const Clip& clip, std::span<float> out) {
  const int J = clip.jointCount();
  assert(out.size() == size_t(clip.frameCount) * J * 3);
  const Skeleton& s = *clip.skeleton;
  std::vector<Vec3> P(J);
  std::vector<Quat> W(J);
  for (int f = 0; f < clip.frameCount; ++f) {
    poseWorldPositions(s, &clip.translation(f, 0), &clip.rotation(f, 0), P.data(), W.data());
    float* o = out.data() + size_t(f) * J * 3;
    for (int j = 0; j < J; ++j) {
      o[3 * j] = float(P[j].x);
      o[3 * j + 1] = float(P[j].y);
      o[3 * j + 2] = float(P[j].z);
    }
  }
}

std::vector<float> clipPositions(const Clip& clip) {
  std::vector<float> out(size_t(clip.frameCount) * clip.jointCount() * 3);
  clipPositions(clip, out);
  return out;
}

}  // namespace ms
