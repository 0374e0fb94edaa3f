// Sections: placing the next part; the cross-fade with the integrated root
// path; feet held across the fade; the fold over parts.
#include "motion/concat.h"

#include <algorithm>
#include <cmath>

#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"

namespace ms {

namespace {

Vec3 flat(Vec3 v) { return {v.x, 0, v.z}; }

Vec3 worldOf(const Clip& c, int f, int j, std::vector<Vec3>& scratch) {
  scratch.resize(c.jointCount());
  poseWorldPositions(*c.skeleton, &c.translation(f, 0), &c.rotation(f, 0), scratch.data());
  return scratch[j];
}

// Moves every top-level root of frame f by d (world units).
void moveFrame(Clip& c, int f, Vec3 d) {
  for (int j = 0; j < c.jointCount(); ++j)
    if (c.skeleton->joints[j].parent < 0) c.translation(f, j) = c.translation(f, j) + d;
}

// --- feet held across a fade --------------------------------------------------

struct FadeFeet {
  std::vector<std::uint8_t> a, b;  // planted flags (frames x 2) of the motion so far and of the placed part
};

void holdFeetAcrossFade(Clip& out, int start, int blend, const std::vector<double>& weights, const FadeFeet& feet,
                        const FootRig& rig, int easeFrames) {
  const int n = out.frameCount, J = out.jointCount();
  auto planted = [&](int f, int side) {
    if (f < start) return feet.a[size_t(f) * 2 + side] != 0;
    const int k = f - start;
    if (k < blend && weights[k] < 0.5) return feet.a[size_t(f) * 2 + side] != 0;
    return feet.b[size_t(k) * 2 + side] != 0;
  };
  std::vector<Vec3> P(J);
  std::vector<Quat> W(J);
  for (int side = 0; side < 2; ++side) {
    const TwoBoneChain& leg = rig.legs[side];
    // Contact runs meeting the fade.
    for (int f = start; f < start + blend; ++f) {
      if (!planted(f, side)) continue;
      int r1 = f;
      while (r1 + 1 < n && planted(r1 + 1, side)) ++r1;
      poseWorldPositions(*out.skeleton, &out.translation(f, 0), &out.rotation(f, 0), P.data(), W.data());
      const Vec3 target = P[leg.end];
      const Quat footW = W[leg.end];
      Vec3 offset{};
      for (int g = f; g <= r1; ++g) {
        poseWorldPositions(*out.skeleton, &out.translation(g, 0), &out.rotation(g, 0), P.data(), W.data());
        offset = target - P[leg.end];
        solveTwoBoneIk(*out.skeleton, leg, &out.translation(g, 0), &out.rotation(g, 0), target, &footW);
      }
      // Ease the swinging foot back onto its own path.
      for (int i = 1; i <= easeFrames && r1 + i < n && !planted(r1 + i, side); ++i) {
        const int g = r1 + i;
        poseWorldPositions(*out.skeleton, &out.translation(g, 0), &out.rotation(g, 0), P.data(), W.data());
        const double w = 1.0 - double(i) / (easeFrames + 1);
        solveTwoBoneIk(*out.skeleton, leg, &out.translation(g, 0), &out.rotation(g, 0),
                       P[leg.end] + offset * (w * w * (3 - 2 * w)));
      }
      f = r1;
    }
  }
}

// --- one join ------------------------------------------------------------------

Expected<int> join(Clip& out, Clip b, const ConcatOptions& o, const JointRoles* roles, const FootRig* rig) {
  const int blend = o.blendFrames;
  if (blend > out.frameCount || blend > b.frameCount)
    return Error{"", 0, "--blend",
                 "a cross-fade of " + std::to_string(blend) + " frames is longer than a part ('" + b.name + "', " +
                     std::to_string(b.frameCount) + " frames; the motion before it " + std::to_string(out.frameCount) +
                     ")"};
  const int J = out.jointCount();
  const int start = out.frameCount - blend;
  const int joinA = blend > 0 ? start : out.frameCount - 1;
  const int root = motionRootJoint(out, roles);
  std::vector<Vec3> scratch;

  if (roles) transformClip(b, headingYaw(out, joinA, *roles) - headingYaw(b, 0, *roles), {});
  Vec3 d = flat(worldOf(out, joinA, root, scratch) - worldOf(b, 0, root, scratch));
  if (blend == 0 && out.frameCount >= 2)
    d = d + flat(worldOf(out, joinA, root, scratch) - worldOf(out, joinA - 1, root, scratch));
  transformClip(b, 0, d);

  FadeFeet feet;
  const bool holdFeet = rig && o.holdFeet && blend > 0;
  if (holdFeet) {
    feet.a = detectPlantedFeet(out, *rig, o.plant);
    feet.b = detectPlantedFeet(b, *rig, o.plant);
  }
  std::vector<Vec3> rootA(blend), rootB(b.frameCount);
  for (int k = 0; k < blend; ++k) rootA[k] = worldOf(out, start + k, root, scratch);
  for (int k = 0; k < b.frameCount; ++k) rootB[k] = worldOf(b, k, root, scratch);

  const int aFrames = out.frameCount;
  out.name = out.name + "+" + b.name;
  out.frameCount = aFrames + b.frameCount - blend;
  out.translations.resize(size_t(out.frameCount) * J);
  out.rotations.resize(size_t(out.frameCount) * J);
  std::vector<double> weights(blend);
  Vec3 path = blend > 0 ? rootA[0] : Vec3{};  // the integrated horizontal root position
  for (int k = 0; k < blend; ++k) {
    const int f = start + k;
    double w = double(k + 1) / double(blend + 1);
    w = w * w * (3 - 2 * w);  // smoothstep: no velocity jump at either end
    weights[k] = w;
    for (int j = 0; j < J; ++j) {
      out.translation(f, j) = lerp(out.translation(f, j), b.translation(k, j), w);
      out.rotation(f, j) = slerp(out.rotation(f, j), b.rotation(k, j), w);
    }
    if (k > 0) path = path + flat((rootA[k] - rootA[k - 1]) * (1 - w) + (rootB[k] - rootB[k - 1]) * w);
    moveFrame(out, f, flat(path - worldOf(out, f, root, scratch)));
  }
  // The rest of b, moved to carry on from the path's end.
  const Vec3 rest = blend > 0 ? flat(path - rootB[blend - 1]) : Vec3{};
  for (int k = blend; k < b.frameCount; ++k) {
    const int f = start + k;
    for (int j = 0; j < J; ++j) {
      out.translation(f, j) = b.translation(k, j);
      out.rotation(f, j) = b.rotation(k, j);
    }
    moveFrame(out, f, rest);
  }
  if (holdFeet) holdFeetAcrossFade(out, start, blend, weights, feet, *rig, o.footEaseFrames);
  return start;
}

}  // namespace

Expected<ConcatResult> concatenateParts(std::span<const Clip> parts, const ConcatOptions& o, const JointRoles* roles) {
  if (parts.empty()) return Error{"", 0, "", "nothing to join"};
  if (o.blendFrames < 0) return Error{"", 0, "--blend", "must be 0 or more frames"};
  for (const Clip& p : parts) {
    if (!p.skeleton || p.frameCount == 0) return Error{"", 0, "", "part '" + p.name + "' has no frames"};
    if (p.skeleton->hash() != parts[0].skeleton->hash())
      return Error{"", 0, "",
                   "part '" + p.name + "' has another skeleton than '" + parts[0].name +
                       "' (joint names, hierarchy or channels differ)"};
  }
  std::optional<FootRig> rig;
  if (roles) rig = footRig(*roles);
  ConcatResult r;
  r.clip = parts[0];
  for (size_t i = 1; i < parts.size(); ++i) {
    const Clip& p = parts[i];
    Clip b = std::abs(p.frameTime - r.clip.frameTime) > 1e-6 ? resample(p, r.clip.fps()) : p;
    auto seam = join(r.clip, std::move(b), o, roles, rig ? &*rig : nullptr);
    if (!seam) return seam.error();
    r.seams.push_back(*seam);
  }
  return r;
}

}  // namespace ms
