// INTERNAL to refine/ (includes Ceres; never include from a public header).
//
// Forward kinematics along one joint chain, templated so Ceres can
// differentiate it. A chain runs from the body root (the `root` role joint,
// Hips) down to a target joint. Every frame of the solve owns one parameter
// block of 3 (a world translation delta added to the whole body, cm) and one
// block of 3 per *active* joint (a rotation vector delta, radians, applied in
// the joint's local frame on the right of the reference rotation):
//
//   W_k = W_parent(k) * R_k * exp(delta_k)      (exp = AngleAxisToQuaternion)
//   P_k = P_parent(k) + W_parent(k) * T_k + delta_t
//
// except below a `leverOnly` link (the pelvis turned for a hip line, with
// the upper body counter-rotated: buildChain's counterChild): its delta
// turns only the offset of the next link, P_next = P_k + W_k T_next, and the
// next link carries on from W_parent(k) R_k (its local rotation becomes
// exp(-delta_k) R_next, applyFrameDeltas), so the upper body keeps its world
// orientation while the hips tilt and turn.
//
// Inactive joints keep their reference rotation R_k (delta = 0). Bone
// offsets T_k are never changed, so bone lengths are kept by construction.
#pragma once

#include <ceres/rotation.h>

#include <array>
#include <vector>

#include "motion/clip.h"
#include "recon/camera.h"

namespace ms::refine_detail {

constexpr int kMaxChainLinks = 12;

struct ChainLink {
  int joint = -1;
  double T[3] = {0, 0, 0};     // local translation (reference frame), cm
  double R[4] = {1, 0, 0, 0};  // local rotation (reference frame), w x y z
  int block = -1;              // functor parameter block of its rotation delta, -1 = fixed
  bool leverOnly = false;      // its delta turns the next link's offset only (see above)
};

// Chain from the body root to one target joint for one frame. Functor
// parameter blocks: translationBlock (3) and one block (3) per active link.
struct Chain {
  double anchorPos[3] = {0, 0, 0};     // world position of the root's parent frame
  double anchorRot[4] = {1, 0, 0, 0};  // world rotation of the root's parent frame
  std::vector<ChainLink> links;        // root first, target last
  int translationBlock = 0;
  std::vector<int> blockJoints;        // joint of each rotation block, in block order (after translation)
  int find(int joint) const {
    for (size_t i = 0; i < links.size(); ++i)
      if (links[i].joint == joint) return int(i);
    return -1;
  }
};

// World positions of every link (3 per link) into out.
template <typename T>
void chainPositions(const Chain& c, T const* const* p, T* out) {
  T W[4] = {T(c.anchorRot[0]), T(c.anchorRot[1]), T(c.anchorRot[2]), T(c.anchorRot[3])};
  const T* dt = p[c.translationBlock];
  T P[3] = {T(c.anchorPos[0]) + dt[0], T(c.anchorPos[1]) + dt[1], T(c.anchorPos[2]) + dt[2]};
  T carry[4];
  bool lever = false;
  for (size_t i = 0; i < c.links.size(); ++i) {
    const ChainLink& l = c.links[i];
    T t[3] = {T(l.T[0]), T(l.T[1]), T(l.T[2])}, rt[3];
    ceres::UnitQuaternionRotatePoint(W, t, rt);
    for (int k = 0; k < 3; ++k) P[k] += rt[k], out[3 * i + k] = P[k];
    if (lever)  // past a leverOnly link's next offset: on without its delta
      for (int k = 0; k < 4; ++k) W[k] = carry[k];
    lever = false;
    if (i + 1 == c.links.size()) break;
    T R[4] = {T(l.R[0]), T(l.R[1]), T(l.R[2]), T(l.R[3])}, WR[4];
    ceres::QuaternionProduct(W, R, WR);
    if (l.block >= 0) {
      T e[4], WRe[4];
      ceres::AngleAxisToQuaternion(p[l.block], e);
      ceres::QuaternionProduct(WR, e, WRe);
      for (int k = 0; k < 4; ++k) W[k] = WRe[k];
      if (l.leverOnly) {
        for (int k = 0; k < 4; ++k) carry[k] = WR[k];
        lever = true;
      }
    } else {
      for (int k = 0; k < 4; ++k) W[k] = WR[k];
    }
  }
}

// Canvas projection of a world point (recon/camera.h convention, y down).
struct CameraParams {
  double q[4] = {1, 0, 0, 0};
  double scale = 1;
  double offset[2] = {0, 0};
  static CameraParams from(const SketchCamera& c) {
    CameraParams p;
    p.q[0] = c.rotation.w, p.q[1] = c.rotation.x, p.q[2] = c.rotation.y, p.q[3] = c.rotation.z;
    p.scale = c.scale, p.offset[0] = c.offset.x, p.offset[1] = c.offset.y;
    return p;
  }
  template <typename T>
  void view(const T* world, T* v) const {
    T q_[4] = {T(q[0]), T(q[1]), T(q[2]), T(q[3])};
    ceres::UnitQuaternionRotatePoint(q_, world, v);
  }
  template <typename T>
  void project(const T* world, T* canvas) const {
    T v[3];
    view(world, v);
    canvas[0] = T(scale) * v[0] + T(offset[0]);
    canvas[1] = -T(scale) * v[1] + T(offset[1]);
  }
};

// Builds the chain of `target` (rootJoint or a descendant) at `frame` of the
// reference clip. Links above the first active joint are folded into the
// anchor (they are constant), so `links` starts there. `active` (#joints) marks joints whose rotation is solved;
// the chain numbers its active links' blocks 1, 2, ... in root-to-target
// order (blockJoints), the translation block is 0. The target's own rotation
// does not move it, so it is never a block. `counterChild` (a child of
// rootJoint, or -1): a chain through it gets the root's link leverOnly (see
// above), when the root rotation is active.
Chain buildChain(const Clip& reference, int frame, int rootJoint, int target, const std::vector<char>& active,
                 int counterChild = -1);

}  // namespace ms::refine_detail
