// INTERNAL to refine/: the Ceres cost functors of posture adjustment and
// trajectory refinement (paper 001, section 5). Each functor computes one
// kind of residual, has a templated operator() and a static Create(); the
// derivation is above each. Parameter blocks follow refine_detail::Chain:
// block 0 = body translation delta (3, cm), blocks 1.. = rotation vector
// deltas (3, rad) of the chain's active joints. Functors over two frames
// (velocity) take frame f's blocks first, then frame f+1's.
//
// Ceres minimises the sum of squared residuals, so the paper's |x| terms
// become x^2 (same minimiser where the sketch is consistent; smooth).
#pragma once

#include <ceres/ceres.h>

#include <cmath>
#include <tuple>
#include <utility>

#include "refine/detail/chain_fk.h"

namespace ms::refine_detail {

constexpr int kMaxBlocks = 12;  // per cost: translation + rotations, of up to two frames

// Ceres wants a functor with one pointer argument per parameter block; the
// residual functors below take an array. FixedBlocks<F, N> adapts F to N
// blocks of 3 so that AutoDiffCostFunction (one Jet pass, no heap) is used.
template <class F, int N>
struct FixedBlocks {
  F f;
  template <typename T, typename... Rest>
  bool operator()(const T* p0, Rest... rest) const {
    auto all = std::forward_as_tuple(p0, rest...);
    return [&]<size_t... I>(std::index_sequence<I...>) {
      const T* blocks[N] = {std::get<I>(all)...};
      return f(blocks, std::get<N>(all));
    }(std::make_index_sequence<N>{});
  }
};

template <size_t>
constexpr int kThree = 3;

template <class F, size_t... I>
ceres::CostFunction* makeFixed(F f, std::index_sequence<I...>) {
  constexpr int N = sizeof...(I);
  return new ceres::AutoDiffCostFunction<FixedBlocks<F, N>, F::kResiduals, kThree<I>...>(
      new FixedBlocks<F, N>{std::move(f)});
}

// An autodiff cost over `blocks` parameter blocks of 3 (1 <= blocks <= kMaxBlocks).
template <class F>
ceres::CostFunction* makeChainCost(F f, int blocks) {
  switch (blocks) {
    case 1: return makeFixed(std::move(f), std::make_index_sequence<1>{});
    case 2: return makeFixed(std::move(f), std::make_index_sequence<2>{});
    case 3: return makeFixed(std::move(f), std::make_index_sequence<3>{});
    case 4: return makeFixed(std::move(f), std::make_index_sequence<4>{});
    case 5: return makeFixed(std::move(f), std::make_index_sequence<5>{});
    case 6: return makeFixed(std::move(f), std::make_index_sequence<6>{});
    case 7: return makeFixed(std::move(f), std::make_index_sequence<7>{});
    case 8: return makeFixed(std::move(f), std::make_index_sequence<8>{});
    case 9: return makeFixed(std::move(f), std::make_index_sequence<9>{});
    case 10: return makeFixed(std::move(f), std::make_index_sequence<10>{});
    case 11: return makeFixed(std::move(f), std::make_index_sequence<11>{});
    case 12: return makeFixed(std::move(f), std::make_index_sequence<12>{});
  }
  return nullptr;  // more blocks than any chain of the solve has
}

inline int chainBlockCount(const Chain& c) { return 1 + int(c.blockJoints.size()); }

// Diff(TD) and the end-posture joint term: the projected joint should land
// on the sketch point.  r = w * (Pi(P_target) - s)   [2 residuals, px]
// where Pi is the scaled orthographic projection of recon/camera.h.
struct ProjectedJointResidual {
  static constexpr int kResiduals = 2;
  Chain chain;
  CameraParams camera;
  double target[2];
  double weight;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    T c[2];
    camera.project(&P[3 * (chain.links.size() - 1)], c);
    r[0] = T(weight) * (c[0] - T(target[0]));
    r[1] = T(weight) * (c[1] - T(target[1]));
    return true;
  }
  static ceres::CostFunction* Create(Chain chain, CameraParams cam, Vec2 target, double weight) {
    int blocks = chainBlockCount(chain);
    return makeChainCost(ProjectedJointResidual{std::move(chain), cam, {target.x, target.y}, weight}, blocks);
  }
};

// The projected bone u = Pi(child) - Pi(parent), canvas px, of a chain that
// ends at the child joint and passes its parent at parentLink.
template <typename T>
void projectedBone(const Chain& chain, int parentLink, const CameraParams& camera, T const* const* p, T u[2]) {
  std::array<T, 3 * kMaxChainLinks> P;
  chainPositions(chain, p, P.data());
  T a[2], b[2];
  camera.project(&P[3 * parentLink], a);
  camera.project(&P[3 * (chain.links.size() - 1)], b);
  u[0] = b[0] - a[0], u[1] = b[1] - a[1];
}

// Delta_posture, bone angle terms w1|theta - theta'| and w2|alpha - alpha'|:
// theta is the canvas angle of the projected bone u = Pi(child) - Pi(parent)
// and theta' that of the sketched bone v; their difference is
// atan2(u x v, u . v).  r = w * atan2(u x v, u . v)   [1 residual, rad]
struct BoneAngleResidual {
  static constexpr int kResiduals = 1;
  Chain chain;  // to the child joint; the bone's parent joint is chain.links[parentLink]
  int parentLink;
  CameraParams camera;
  double sketchDir[2];  // v, canvas px (any length > 0)
  double weight;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    T u[2];
    projectedBone(chain, parentLink, camera, p, u);
    const T ux = u[0], uy = u[1];
    T cr = ux * T(sketchDir[1]) - uy * T(sketchDir[0]);
    T dt = ux * T(sketchDir[0]) + uy * T(sketchDir[1]);
    r[0] = T(weight) * atan2(cr, dt);
    return true;
  }
  static ceres::CostFunction* Create(Chain chain, int parentLink, CameraParams cam, Vec2 dir, double weight) {
    int blocks = chainBlockCount(chain);
    return makeChainCost(BoneAngleResidual{std::move(chain), parentLink, cam, {dir.x, dir.y}, weight}, blocks);
  }
};

// Delta_posture, limb term w3 |S1/S2 - 1| with S1 = |W_p - E_p| / |S_p - E_p|
// (projected distal / proximal segment: wrist-elbow over shoulder-elbow, or
// ankle-knee over hip-knee) and S2 the same ratio in the sketch.
//   r = w * (S1 / S2 - 1)   [1 residual]; lengths get +1e-9 px^2 inside sqrt.
struct LimbRatioResidual {
  static constexpr int kResiduals = 1;
  Chain chain;  // to the distal joint (wrist / ankle)
  int proximalLink, middleLink;  // shoulder/hip and elbow/knee in the chain
  CameraParams camera;
  double sketchRatio;  // S2 > 0
  double weight;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    T s[2], e[2], w[2];
    camera.project(&P[3 * proximalLink], s);
    camera.project(&P[3 * middleLink], e);
    camera.project(&P[3 * (chain.links.size() - 1)], w);
    T distal = sqrt((w[0] - e[0]) * (w[0] - e[0]) + (w[1] - e[1]) * (w[1] - e[1]) + T(1e-9));
    T proximal = sqrt((s[0] - e[0]) * (s[0] - e[0]) + (s[1] - e[1]) * (s[1] - e[1]) + T(1e-9));
    r[0] = T(weight) * (distal / proximal / T(sketchRatio) - T(1));
    return true;
  }
  static ceres::CostFunction* Create(Chain chain, int proximal, int middle, CameraParams cam, double ratio,
                                     double weight) {
    int blocks = chainBlockCount(chain);
    return makeChainCost(LimbRatioResidual{std::move(chain), proximal, middle, cam, ratio, weight}, blocks);
  }
};

// Diff(Z): the view depth of a joint should stay what the reference
// (blended) motion had, since the sketch carries no depth.
//   r = w * (view(P_target).z - z_ref)   [1 residual, cm]
struct DepthChangeResidual {
  static constexpr int kResiduals = 1;
  Chain chain;
  CameraParams camera;
  double referenceDepth;
  double weight;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    T v[3];
    camera.view(&P[3 * (chain.links.size() - 1)], v);
    r[0] = T(weight) * (v[2] - T(referenceDepth));
    return true;
  }
  static ceres::CostFunction* Create(Chain chain, CameraParams cam, double depth, double weight) {
    int blocks = chainBlockCount(chain);
    return makeChainCost(DepthChangeResidual{std::move(chain), cam, depth, weight}, blocks);
  }
};

// Diff(V): a joint's world velocity between frames f and f+1 should stay
// the reference motion's, i.e. the edit is a slowly varying displacement.
//   r = w * ((P_{f+1} - P_f) - v_ref)   [3 residuals, cm/frame]
struct VelocityChangeResidual {
  static constexpr int kResiduals = 3;
  Chain first, second;  // frame f and f+1; second's blocks follow first's
  double referenceVelocity[3];
  double weight;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> A, B;
    chainPositions(first, p, A.data());
    chainPositions(second, p + 1 + first.blockJoints.size(), B.data());
    const T* a = &A[3 * (first.links.size() - 1)];
    const T* b = &B[3 * (second.links.size() - 1)];
    for (int k = 0; k < 3; ++k) r[k] = T(weight) * ((b[k] - a[k]) - T(referenceVelocity[k]));
    return true;
  }
  static ceres::CostFunction* Create(Chain first, Chain second, Vec3 velocity, double weight) {
    int blocks = chainBlockCount(first) + chainBlockCount(second);
    return makeChainCost(
        VelocityChangeResidual{std::move(first), std::move(second), {velocity.x, velocity.y, velocity.z}, weight},
        blocks);
  }
};

// Foot contact: during a contact run of the source, a foot joint stays at
// its planted world position.  r = w * (P_target - plant)   [3 residuals, cm]
struct FootPlantResidual {
  static constexpr int kResiduals = 3;
  Chain chain;
  double plant[3];
  double weight;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    const T* x = &P[3 * (chain.links.size() - 1)];
    for (int k = 0; k < 3; ++k) r[k] = T(weight) * (x[k] - T(plant[k]));
    return true;
  }
  static ceres::CostFunction* Create(Chain chain, Vec3 plant, double weight) {
    int blocks = chainBlockCount(chain);
    return makeChainCost(FootPlantResidual{std::move(chain), {plant.x, plant.y, plant.z}, weight}, blocks);
  }
};

// Foot contact with a movable plant (the default foot policy, refine/refine.h):
// during a contact run the foot joint stays at one plant position y, itself
// an unknown shared by the run's frames, so the foot cannot slide inside the
// run but where it stands can follow a drawn line. (A fixed run over the
// whole segment has a per-frame offset from its plant: runPlantAt.)
//   r = w * (P_target - y - offset)   [3 residuals, cm]; y is the block after the chain's.
struct MovablePlantResidual {
  static constexpr int kResiduals = 3;
  Chain chain;
  double weight;
  double offset[3];  // where the foot should be relative to the plant at this frame (detail/trajectory_solve.h,
                     // runPlantAt)
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    const T* x = &P[3 * (chain.links.size() - 1)];
    const T* y = p[chainBlockCount(chain)];
    for (int k = 0; k < 3; ++k) r[k] = T(weight) * (x[k] - y[k] - T(offset[k]));
    return true;
  }
  static ceres::CostFunction* Create(Chain chain, double weight, const double* offset = nullptr) {
    int blocks = chainBlockCount(chain) + 1;
    MovablePlantResidual m{std::move(chain), weight, {0, 0, 0}};
    if (offset) m.offset[0] = offset[0], m.offset[1] = offset[1], m.offset[2] = offset[2];
    return makeChainCost(std::move(m), blocks);
  }
};

// Where a movable plant may go: near the source's plant position, loosely
// across the floor and firmly in height (the foot stays on the ground).
//   r = (wh (y_x - s_x), wv (y_y - s_y), wh (y_z - s_z))   [3 residuals, cm]
struct PlantPriorResidual {
  double source[3];
  double horizontal, vertical;
  template <typename T>
  bool operator()(const T* y, T* r) const {
    r[0] = T(horizontal) * (y[0] - T(source[0]));
    r[1] = T(vertical) * (y[1] - T(source[1]));
    r[2] = T(horizontal) * (y[2] - T(source[2]));
    return true;
  }
  static ceres::CostFunction* Create(Vec3 source, double horizontal, double vertical) {
    return new ceres::AutoDiffCostFunction<PlantPriorResidual, 3, 3>(
        new PlantPriorResidual{{source.x, source.y, source.z}, horizontal, vertical});
  }
};

// Diff(V) in joint space: the velocity change between consecutive frames
// should be the reference motion's, (v_{f+1} - v_f) - (vref_{f+1} - vref_f).
// With a joint's value = reference (+) delta, that is the second difference
// of the delta:  r = w * (delta_{f+1} - 2 delta_f + delta_{f-1})
// [3 residuals, rad/frame^2 or cm/frame^2]. It lets the edit be a large but
// smooth displacement and forbids frame-to-frame flicker.
struct DeltaVelocityChangeResidual {
  double weight;
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = T(weight) * (c[k] - T(2) * b[k] + a[k]);
    return true;
  }
  static ceres::CostFunction* Create(double weight) {
    return new ceres::AutoDiffCostFunction<DeltaVelocityChangeResidual, 3, 3, 3, 3>(
        new DeltaVelocityChangeResidual{weight});
  }
};

// Delta_posture between the refined and the reference pose of one joint
// (or the body translation): the delta itself should stay small.
//   r = w * delta   [3 residuals, rad or cm]
struct DeltaPriorResidual {
  double weight;
  template <typename T>
  bool operator()(const T* d, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = T(weight) * d[k];
    return true;
  }
  static ceres::CostFunction* Create(double weight) {
    return new ceres::AutoDiffCostFunction<DeltaPriorResidual, 3, 3>(new DeltaPriorResidual{weight});
  }
};

// Joint limits: box bounds would make Ceres'
// trust region add a projected line search (several Jacobians per step),
// so the limit is a penalty on the part of a delta beyond it, and the
// solution is clamped to the box afterwards (by the caller).
//   r_k = w * max(0, |delta_k| - limit)   [3 residuals, rad]
struct SoftLimitResidual {
  double limit, weight;
  template <typename T>
  bool operator()(const T* d, T* r) const {
    for (int k = 0; k < 3; ++k) {
      T excess = abs(d[k]) - T(limit);
      r[k] = excess > T(0) ? T(weight) * excess : T(0);
    }
    return true;
  }
  static ceres::CostFunction* Create(double limit, double weight) {
    return new ceres::AutoDiffCostFunction<SoftLimitResidual, 3, 3>(new SoftLimitResidual{limit, weight});
  }
};

}  // namespace ms::refine_detail
