#include "refine/blend.h"

#include <cassert>

namespace ms {

const char* blendSpaceName(BlendSpace b) { return b == BlendSpace::Character ? "character" : "local"; }

Expected<BlendSpace> blendSpaceFromName(const std::string& name) {
  if (name == "character") return BlendSpace::Character;
  if (name == "local") return BlendSpace::Local;
  return Error{"", 0, "blend", "unknown blend space '" + name + "' (expected character or local)"};
}

namespace {

// Orientation of every joint in the character frame: the product of the
// local rotations from below its root down to the joint (identity for a root).
template <class Rotation>
void characterOrientations(const Skeleton& s, Rotation rotation, std::vector<Quat>& g) {
  g.resize(s.joints.size());
  for (int j = 0; j < s.jointCount(); ++j) {
    const int p = s.joints[j].parent;
    g[j] = p < 0 ? Quat{} : normalized(g[p] * rotation(j));
  }
}

}  // namespace

Clip blendToEndPoses(const Clip& source, const KeyPose& first, const KeyPose& last, BlendSpace space) {
  Clip out = source;
  const Skeleton& s = *source.skeleton;
  const int n = source.frameCount, J = source.jointCount();
  assert(int(first.rotations.size()) == J && int(last.rotations.size()) == J);
  if (n == 0) return out;
  const bool character = space == BlendSpace::Character;
  // The end changes: in the character frame (on the left of a root's
  // rotation, in the world), or on the right of each local rotation.
  std::vector<Quat> d0(J), d1(J), g0, g1, n0, n1;
  if (character) {
    characterOrientations(s, [&](int j) { return source.rotation(0, j); }, g0);
    characterOrientations(s, [&](int j) { return source.rotation(n - 1, j); }, g1);
    characterOrientations(s, [&](int j) { return first.rotations[j]; }, n0);
    characterOrientations(s, [&](int j) { return last.rotations[j]; }, n1);
  }
  std::vector<Vec3> t0(J), t1(J);
  for (int j = 0; j < J; ++j) {
    if (character && s.joints[j].parent < 0) {
      d0[j] = normalized(first.rotations[j] * conjugate(source.rotation(0, j)));
      d1[j] = normalized(last.rotations[j] * conjugate(source.rotation(n - 1, j)));
    } else if (character) {
      d0[j] = normalized(n0[j] * conjugate(g0[j]));
      d1[j] = normalized(n1[j] * conjugate(g1[j]));
    } else {
      d0[j] = normalized(conjugate(source.rotation(0, j)) * first.rotations[j]);
      d1[j] = normalized(conjugate(source.rotation(n - 1, j)) * last.rotations[j]);
    }
    t0[j] = first.translations[j] - source.translation(0, j);
    t1[j] = last.translations[j] - source.translation(n - 1, j);
  }
  std::vector<Quat> g, blended(J);
  for (int f = 0; f < n; ++f) {
    const double x = n > 1 ? double(f) / (n - 1) : 0.0;
    const double w = x * x * (3 - 2 * x);  // smoothstep: zero slope at both ends
    if (character) characterOrientations(s, [&](int j) { return source.rotation(f, j); }, g);
    for (int j = 0; j < J; ++j) {
      const Quat change = slerp(Quat{}, d0[j], 1 - w) * slerp(Quat{}, d1[j], w);
      const int p = s.joints[j].parent;
      if (character && p < 0) {
        out.rotation(f, j) = normalized(change * source.rotation(f, j));
        blended[j] = Quat{};
      } else if (character) {
        blended[j] = normalized(change * g[j]);
        out.rotation(f, j) = normalized(conjugate(blended[p]) * blended[j]);
      } else {
        out.rotation(f, j) = normalized(source.rotation(f, j) * change);
      }
      out.translation(f, j) = source.translation(f, j) + t0[j] * (1 - w) + t1[j] * w;
    }
  }
  // The ends exactly as given (the character frame's products round).
  for (int j = 0; j < J; ++j) {
    out.rotation(0, j) = first.rotations[j];
    out.rotation(n - 1, j) = last.rotations[j];
  }
  return out;
}

}  // namespace ms
