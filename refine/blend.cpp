#include "refine/blend.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"

namespace ms {

const char* blendSpaceName(BlendSpace b) { return b == BlendSpace::Character ? "character" : "local"; }

Expected<BlendSpace> blendSpaceFromName(const std::string& name) {
  if (name == "character") return BlendSpace::Character;
  if (name == "local") return BlendSpace::Local;
  return Error{"", 0, "blend", "unknown blend space '" + name + "' (expected character or local)"};
}

namespace {

// World orientation of every joint of a key pose (motion/forward_kinematics.h).
std::vector<Quat> worldOrientations(const Skeleton& s, const KeyPose& k) {
  std::vector<Vec3> p(s.joints.size());
  std::vector<Quat> w(s.joints.size());
  poseWorldPositions(s, k.translations.data(), k.rotations.data(), p.data(), w.data());
  return w;
}

// The body's heading about +Y per frame (headingYaw), unwrapped and smoothed
// by a Gaussian of `sigmaFrames` (ends held), so the frame it defines turns
// with the body but not with the pelvis's sway.
std::vector<double> smoothHeading(const Clip& clip, const JointRoles& roles, double sigmaFrames) {
  const int n = clip.frameCount;
  std::vector<double> yaw(n);
  for (int f = 0; f < n; ++f) {
    yaw[f] = headingYaw(clip, f, roles);
    if (f > 0) yaw[f] = yaw[f - 1] + std::remainder(yaw[f] - yaw[f - 1], 2 * M_PI);
  }
  const int r = int(std::ceil(3 * sigmaFrames));
  std::vector<double> out(n);
  for (int f = 0; f < n; ++f) {
    double sum = 0, weight = 0;
    for (int k = -r; k <= r; ++k) {
      const double w = std::exp(-0.5 * k * k / (sigmaFrames * sigmaFrames));
      sum += w * yaw[std::clamp(f + k, 0, n - 1)];
      weight += w;
    }
    out[f] = sum / weight;
  }
  return out;
}

}  // namespace

Clip blendToEndPoses(const Clip& source, const KeyPose& first, const KeyPose& last, BlendSpace space,
                     const JointRoles* roles) {
  Clip out = source;
  const Skeleton& s = *source.skeleton;
  const int n = source.frameCount, J = source.jointCount();
  assert(int(first.rotations.size()) == J && int(last.rotations.size()) == J);
  if (n == 0) return out;
  // Joints that change in the heading frame (Character): the body root and
  // every joint below it. The rest change on the right of their own rotation.
  const bool character = space == BlendSpace::Character;
  const int bodyRoot = roles ? (*roles)[SketchJoint::root] : 0;
  std::vector<char> inFrame(J, 0);
  if (character && bodyRoot >= 0 && bodyRoot < J)
    for (int j = 0; j < J; ++j) {
      const int p = s.joints[j].parent;
      inFrame[j] = j == bodyRoot || (p >= 0 && inFrame[p]);
    }
  std::vector<Quat> heading(n);
  if (character && roles) {
    const std::vector<double> yaw = smoothHeading(source, *roles, 3.0);
    for (int f = 0; f < n; ++f) heading[f] = axisAngle({0, 1, 0}, yaw[f]);
  }
  // The end changes: D = H^-1 W' W^-1 H in the heading frame (W world
  // orientations of the source and the new pose, H the source's heading at
  // that end), or d = R^-1 R' on the right of the local rotation.
  std::vector<Quat> d0(J), d1(J), w0, w1, v0, v1;
  if (character) {
    w0 = frameRotations(source, 0), w1 = frameRotations(source, n - 1);
    v0 = worldOrientations(s, first), v1 = worldOrientations(s, last);
  }
  const Quat h0 = heading[0], h1 = heading[n - 1];
  std::vector<Vec3> t0(J), t1(J);
  for (int j = 0; j < J; ++j) {
    if (inFrame[j]) {
      d0[j] = normalized(conjugate(h0) * v0[j] * conjugate(w0[j]) * h0);
      d1[j] = normalized(conjugate(h1) * v1[j] * conjugate(w1[j]) * h1);
    } else {
      d0[j] = normalized(conjugate(source.rotation(0, j)) * first.rotations[j]);
      d1[j] = normalized(conjugate(source.rotation(n - 1, j)) * last.rotations[j]);
    }
    t0[j] = first.translations[j] - source.translation(0, j);
    t1[j] = last.translations[j] - source.translation(n - 1, j);
  }
  std::vector<Quat> w, blended(J);
  for (int f = 0; f < n; ++f) {
    const double x = n > 1 ? double(f) / (n - 1) : 0.0;
    const double a = x * x * (3 - 2 * x);  // smoothstep: zero slope at both ends
    if (character) w = frameRotations(source, f);
    for (int j = 0; j < J; ++j) {
      const Quat change = slerp(Quat{}, d0[j], 1 - a) * slerp(Quat{}, d1[j], a);
      const int p = s.joints[j].parent;
      if (inFrame[j]) {
        // W' = H change H^-1 W; the local rotation is read back under the new parent.
        blended[j] = normalized(heading[f] * change * conjugate(heading[f]) * w[j]);
        out.rotation(f, j) = p < 0 ? blended[j] : normalized(conjugate(blended[p]) * blended[j]);
      } else {
        out.rotation(f, j) = normalized(source.rotation(f, j) * change);
        // The new world orientation, for joints in the heading frame below it.
        if (character) blended[j] = p < 0 ? out.rotation(f, j) : normalized(blended[p] * out.rotation(f, j));
      }
      out.translation(f, j) = source.translation(f, j) + t0[j] * (1 - a) + t1[j] * a;
    }
  }
  // The ends exactly as given (the products above round).
  for (int j = 0; j < J; ++j) {
    out.rotation(0, j) = first.rotations[j];
    out.rotation(n - 1, j) = last.rotations[j];
  }
  return out;
}

}  // namespace ms
