#include "refine/posture.h"

#include <ceres/ceres.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "refine/detail/cost_functors.h"
#include "refine/detail/frame_deltas.h"
#include "refine/metrics.h"

namespace ms {

using namespace refine_detail;

namespace {

std::vector<double*> chainBlocks(FrameDeltas& d, const Chain& c) {
  std::vector<double*> b{d.translation()};
  for (int j : c.blockJoints) b.push_back(d.rotation(j));
  return b;
}

bool isDistalBone(SketchJoint child) {
  return child == SketchJoint::l_wrist || child == SketchJoint::r_wrist || child == SketchJoint::l_ankle ||
         child == SketchJoint::r_ankle;
}

// A held foot stays at its height:  r = w * (P_target.y - height)   [1 residual, cm]
struct FootHeightResidual {
  static constexpr int kResiduals = 1;
  Chain chain;
  double height;
  double weight;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    r[0] = T(weight) * (P[3 * (chain.links.size() - 1) + 1] - T(height));
    return true;
  }
  static ceres::CostFunction* Create(Chain chain, double height, double weight) {
    int blocks = chainBlockCount(chain);
    return makeChainCost(FootHeightResidual{std::move(chain), height, weight}, blocks);
  }
};

// Every term of Delta_posture (and the joint term) that ends at one sketched
// joint, on that joint's chain: the same residuals as ProjectedJointResidual,
// BoneAngleResidual and LimbRatioResidual (refine/detail/cost_functors.h),
// from one evaluation of the chain. Unused parts give 0.
//   r[0..1] = wj (Pi(P_target) - s)                     [px]
//   r[2]    = wa atan2(u x v, u . v), u = Pi(P_target) - Pi(P_parentLink)   [rad]
//   r[3]    = wr (S1 / S2 - 1)                          [1]
struct SketchedJointResidual {
  static constexpr int kResiduals = 4;
  Chain chain;
  CameraParams camera;
  double target[2] = {0, 0};
  double jointWeight = 0;
  int parentLink = -1;  // angle term: the bone's parent joint in the chain, -1 = none
  double sketchDir[2] = {1, 0};
  double angleWeight = 0;
  int proximalLink = -1, middleLink = -1;  // ratio term (chain to a wrist / ankle), -1 = none
  double sketchRatio = 1;
  double ratioWeight = 0;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    T b[2];
    camera.project(&P[3 * (chain.links.size() - 1)], b);
    r[0] = T(jointWeight) * (b[0] - T(target[0]));
    r[1] = T(jointWeight) * (b[1] - T(target[1]));
    r[2] = T(0), r[3] = T(0);
    if (parentLink >= 0) {
      T a[2];
      camera.project(&P[3 * parentLink], a);
      T ux = b[0] - a[0], uy = b[1] - a[1];
      T cr = ux * T(sketchDir[1]) - uy * T(sketchDir[0]);
      T dt = ux * T(sketchDir[0]) + uy * T(sketchDir[1]);
      r[2] = T(angleWeight) * atan2(cr, dt);
    }
    if (proximalLink >= 0) {
      T sp[2], e[2];
      camera.project(&P[3 * proximalLink], sp);
      camera.project(&P[3 * middleLink], e);
      T distal = sqrt((b[0] - e[0]) * (b[0] - e[0]) + (b[1] - e[1]) * (b[1] - e[1]) + T(1e-9));
      T proximal = sqrt((sp[0] - e[0]) * (sp[0] - e[0]) + (sp[1] - e[1]) * (sp[1] - e[1]) + T(1e-9));
      r[3] = T(ratioWeight) * (distal / proximal / T(sketchRatio) - T(1));
    }
    return true;
  }
};

}  // namespace

PostureReport adjustPosture(Clip& clip, int frame, const JointRoles& roles, const Figure& fig,
                            const SketchCamera& camera, const PostureOptions& o) {
  return adjustPosture(clip, frame, roles, fig, camera, o, {});
}

PostureReport adjustPosture(Clip& clip, int frame, const JointRoles& roles, const Figure& fig,
                            const SketchCamera& camera, const PostureOptions& o, const std::vector<FootHold>& holds) {
  PostureReport report;
  report.errorBeforePx = figureErrorPx(clip, frame, roles, fig, camera);
  const Skeleton& s = *clip.skeleton;
  const int root = roles[SketchJoint::root];
  auto present = [&](SketchJoint j) {
    return roles.has(j) && fig.has(j) && isDescendantOrSelf(s, roles[j], root);
  };

  // Unknowns: the rotations of every joint above a sketched one.
  std::vector<char> active(s.jointCount(), 0), canonical(s.jointCount(), 0);
  for (int k = 0; k < kSketchJointCount; ++k) {
    if (roles.has(SketchJoint(k))) canonical[roles[SketchJoint(k)]] = 1;
    if (present(SketchJoint(k))) markAncestors(s, root, roles[SketchJoint(k)], active);
  }
  (void)canonical;

  FrameDeltas d(s.jointCount());
  CameraParams cam = CameraParams::from(camera);
  ceres::Problem problem;
  // The terms per sketched joint (fused, PostureOptions::fusedChains), or
  // one block per term below.
  std::vector<SketchedJointResidual> fused(kSketchJointCount);
  std::vector<char> used(kSketchJointCount, 0);
  auto fusedAt = [&](SketchJoint sj) -> SketchedJointResidual& {
    SketchedJointResidual& f = fused[int(sj)];
    if (!used[int(sj)]) {
      used[int(sj)] = 1;
      f.chain = buildChain(clip, frame, root, roles[sj], active);
      f.camera = cam;
      f.target[0] = fig.at(sj).x, f.target[1] = fig.at(sj).y;
    }
    return f;
  };
  // Position term: every sketched joint.
  for (int k = 0; k < kSketchJointCount; ++k) {
    SketchJoint sj = SketchJoint(k);
    if (!present(sj) || o.joint <= 0) continue;
    if (o.fusedChains) {
      fusedAt(sj).jointWeight = o.joint;
      continue;
    }
    Chain c = buildChain(clip, frame, root, roles[sj], active);
    auto blocks = chainBlocks(d, c);
    problem.AddResidualBlock(ProjectedJointResidual::Create(std::move(c), cam, fig.at(sj), o.joint), nullptr,
                             blocks);
  }
  // Angle terms (w1, w2): every sketch bone whose parent joint is on the child's chain.
  for (auto [a, b] : sketchBones()) {
    if (!present(a) || !present(b)) continue;
    Vec2 dir = fig.at(b) - fig.at(a);
    if (length(dir) < 1.0) continue;  // a bone drawn end-on has no angle
    Chain c = buildChain(clip, frame, root, roles[b], active);
    int parentLink = c.find(roles[a]);
    if (parentLink < 0 || parentLink + 1 == int(c.links.size())) continue;
    double w = isDistalBone(b) ? o.angleDistal : o.angleProximal;
    if (o.fusedChains && fusedAt(b).parentLink < 0) {
      SketchedJointResidual& f = fusedAt(b);
      f.parentLink = parentLink, f.sketchDir[0] = dir.x, f.sketchDir[1] = dir.y, f.angleWeight = w;
      continue;
    }
    auto blocks = chainBlocks(d, c);
    problem.AddResidualBlock(BoneAngleResidual::Create(std::move(c), parentLink, cam, dir, w), nullptr, blocks);
  }
  // Limb ratio term (w3).
  const SketchJoint limbs[4][3] = {{SketchJoint::l_shoulder, SketchJoint::l_elbow, SketchJoint::l_wrist},
                                   {SketchJoint::r_shoulder, SketchJoint::r_elbow, SketchJoint::r_wrist},
                                   {SketchJoint::l_hip, SketchJoint::l_knee, SketchJoint::l_ankle},
                                   {SketchJoint::r_hip, SketchJoint::r_knee, SketchJoint::r_ankle}};
  for (const auto& limb : limbs) {
    if (!present(limb[0]) || !present(limb[1]) || !present(limb[2]) || o.ratio <= 0) continue;
    double proximal = length(fig.at(limb[0]) - fig.at(limb[1]));
    double distal = length(fig.at(limb[2]) - fig.at(limb[1]));
    if (proximal < 1.0 || distal < 1.0) continue;
    Chain c = buildChain(clip, frame, root, roles[limb[2]], active);
    int sl = c.find(roles[limb[0]]), el = c.find(roles[limb[1]]);
    if (sl < 0 || el < 0) continue;
    if (o.fusedChains && fusedAt(limb[2]).proximalLink < 0) {
      SketchedJointResidual& f = fusedAt(limb[2]);
      f.proximalLink = sl, f.middleLink = el, f.sketchRatio = distal / proximal, f.ratioWeight = o.ratio;
      continue;
    }
    auto blocks = chainBlocks(d, c);
    problem.AddResidualBlock(LimbRatioResidual::Create(std::move(c), sl, el, cam, distal / proximal, o.ratio),
                             nullptr, blocks);
  }
  for (int k = 0; k < kSketchJointCount; ++k) {
    if (!used[k]) continue;
    const int blocks = chainBlockCount(fused[k].chain);
    auto params = chainBlocks(d, fused[k].chain);
    problem.AddResidualBlock(makeChainCost(std::move(fused[k]), blocks), nullptr, params);
  }
  // Held feet (only when the figure moves their chain).
  if (problem.NumResidualBlocks() > 0 && o.footHeight > 0)
    for (const FootHold& hold : holds) {
      if (hold.joint < 0 || !isDescendantOrSelf(s, hold.joint, root)) continue;
      Chain c = buildChain(clip, frame, root, hold.joint, active);
      auto blocks = chainBlocks(d, c);
      problem.AddResidualBlock(FootHeightResidual::Create(std::move(c), hold.height, o.footHeight), nullptr, blocks);
    }
  if (problem.NumResidualBlocks() == 0) {
    report.errorAfterPx = report.errorBeforePx;
    return report;
  }
  // Priors and joint limits.
  const double limit = o.jointLimitDegrees * M_PI / 180.0;
  problem.AddResidualBlock(DeltaPriorResidual::Create(o.rootShift), nullptr, d.translation());
  for (int j = 0; j < s.jointCount(); ++j) {
    if (!active[j]) continue;
    problem.AddResidualBlock(DeltaPriorResidual::Create(o.prior), nullptr, d.rotation(j));
    for (int k = 0; k < 3; ++k) {
      problem.SetParameterLowerBound(d.rotation(j), k, -limit);
      problem.SetParameterUpperBound(d.rotation(j), k, limit);
    }
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  so.max_num_iterations = o.maxIterations;
  so.function_tolerance = o.functionTolerance;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  report.iterations = int(summary.iterations.size());
  if (std::getenv("MS_REFINE_PROFILE"))  // diagnostics for bench_refine runs
    std::fprintf(stderr, "posture: %d residual blocks, %d iterations, total %.1f ms (preprocess %.1f, jacobians %.1f, linear %.1f)\n",
                 problem.NumResidualBlocks(), report.iterations, 1e3 * summary.total_time_in_seconds,
                 1e3 * summary.preprocessor_time_in_seconds, 1e3 * summary.jacobian_evaluation_time_in_seconds,
                 1e3 * summary.linear_solver_time_in_seconds);

  applyFrameDeltas(clip, frame, root, active, d);
  report.errorAfterPx = figureErrorPx(clip, frame, roles, fig, camera);
  return report;
}

}  // namespace ms
