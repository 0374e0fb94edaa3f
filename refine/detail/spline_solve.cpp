// The default continuity solve (refine/refine.h, RefineMethod::Continuity):
// Delta_motion = w1 Diff(TD) + w2 Delta_posture + w3 Diff(Z) + w4 Diff(V)
// over a cubic B-spline displacement (detail/displacement_spline.h) instead
// of every frame's every joint. Unknowns: per free control i (1 .. C-2) one
// block of 3 for the body translation delta and one per active joint, plus
// one plant position per movable contact run. Per frame f in 1 .. n-2:
//   Diff(TD)  ProjectedJointResidual on the spline delta at f (per line);
//   Diff(Z)   DepthChangeResidual per tracked joint;
//   plants    MovablePlantResidual (or pinned: the plant block constant).
// Per control: Delta_posture (DeltaPriorResidual, w2 sqrt(h)), the soft
// joint limit, and Diff(V) as the second difference of consecutive controls
// (DeltaVelocityChangeResidual, w4 sqrt(h) / h^2, h = frames per span: the
// spline's acceleration is that difference over h^2, summed over h frames).
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "motion/forward_kinematics.h"
#include "refine/detail/cost_functors.h"
#include "refine/detail/displacement_spline.h"
#include "refine/detail/frame_deltas.h"
#include "refine/detail/spline_cost.h"
#include "refine/detail/trajectory_solve.h"

namespace ms::refine_detail {

namespace {

// The spline blocks of a chain cost at frame f: for each chain block
// (translation, then the chain's active joints) its four controls.
std::vector<double*> splineBlocks(std::vector<FrameDeltas>& controls, const DisplacementSpline& spline, int f,
                                  const Chain& c) {
  std::vector<double*> b;
  const int first = spline.firstControl[f];
  for (int i = 0; i < SplineFrameCost::kControls; ++i) b.push_back(controls[first + i].translation());
  for (int j : c.blockJoints)
    for (int i = 0; i < SplineFrameCost::kControls; ++i) b.push_back(controls[first + i].rotation(j));
  return b;
}

}  // namespace

int solveContinuitySpline(Clip& clip, const Clip& timing, const JointRoles& roles,
                          const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                          const SketchCamera& camera, const RefineOptions& o) {
  const Skeleton& s = *clip.skeleton;
  const int n = clip.frameCount, root = roles[SketchJoint::root];
  if (n < 3) return 0;
  const FootContacts noContacts;
  const FootContacts& feet = o.plantFeet ? contacts : noContacts;
  const std::vector<char> active = midFrameActiveJoints(s, roles, targets, feet);
  const std::vector<int> tracked = trackedJoints(s, roles, active);
  const TrajectoryWeights& w = o.weights;
  const CameraParams cam = CameraParams::from(camera);
  const Clip reference = clip;  // the blended motion
  const DisplacementSpline spline = makeDisplacementSpline(n, o.splineSpacingFrames);
  const int C = spline.controls;
  const double h = double(n - 1) / (C - 3);  // frames per span

  std::vector<std::vector<Vec3>> P(n);
  for (int f = 0; f < n; ++f) P[f] = framePositions(reference, f);
  const std::vector<ContactRun> runs = contactRuns(feet, P);
  std::vector<std::array<double, 3>> plant(runs.size());
  for (size_t r = 0; r < runs.size(); ++r) plant[r] = {runs[r].plant.x, runs[r].plant.y, runs[r].plant.z};

  std::vector<FrameDeltas> controls(C, FrameDeltas(s.jointCount()));
  const double limit = o.jointLimitDegrees * M_PI / 180.0;
  const auto matched = matchTargets(timing, targets, camera);
  ceres::Problem problem;
  auto add = [&](ceres::CostFunction* inner, int f, const Chain& c, double* extra) {
    auto blocks = splineBlocks(controls, spline, f, c);
    if (extra) blocks.push_back(extra);
    problem.AddResidualBlock(new SplineFrameCost(inner, chainBlockCount(c), spline.weights[f]), nullptr, blocks);
  };
  for (int f = 1; f + 1 < n; ++f) {
    for (size_t t = 0; t < targets.size(); ++t) {
      Chain c = buildChain(reference, f, root, targets[t].joint, active);
      add(ProjectedJointResidual::Create(c, cam, matched[t][f], w.trajectory), f, c, nullptr);
    }
    for (int j : tracked) {
      Chain c = buildChain(reference, f, root, j, active);
      add(DepthChangeResidual::Create(c, cam, camera.depth(P[f][j]), w.depth), f, c, nullptr);
    }
  }
  for (size_t r = 0; r < runs.size(); ++r) {
    const ContactRun& run = runs[r];
    for (int f = std::max(run.first, 1); f <= std::min(run.last, n - 2); ++f) {
      Chain c = buildChain(reference, f, root, feet.joints[run.foot], active);
      add(MovablePlantResidual::Create(c, w.footPlant), f, c, plant[r].data());
    }
    if (!problem.HasParameterBlock(plant[r].data())) continue;
    if (run.touchesEnd || !o.movablePlants) {
      problem.SetParameterBlockConstant(plant[r].data());
    } else {
      problem.AddResidualBlock(PlantPriorResidual::Create(run.plant, w.plantPriorHorizontal, w.plantPriorVertical),
                               nullptr, plant[r].data());
    }
  }
  // Per-control terms (controls 0 and C-1 are the end frames: fixed at zero).
  const double sh = std::sqrt(h);
  for (int i = 1; i + 1 < C; ++i) {
    problem.AddResidualBlock(DeltaPriorResidual::Create(w.rootShift * sh), nullptr, controls[i].translation());
    problem.AddResidualBlock(
        DeltaVelocityChangeResidual::Create(w.velocity * w.translationVelocityScale * sh / (h * h)), nullptr,
        controls[i - 1].translation(), controls[i].translation(), controls[i + 1].translation());
    for (int j = 0; j < s.jointCount(); ++j) {
      if (!active[j]) continue;
      problem.AddResidualBlock(DeltaPriorResidual::Create(w.posture * sh), nullptr, controls[i].rotation(j));
      problem.AddResidualBlock(SoftLimitResidual::Create(limit, 100.0), nullptr, controls[i].rotation(j));
      problem.AddResidualBlock(DeltaVelocityChangeResidual::Create(w.velocity * sh / (h * h)), nullptr,
                               controls[i - 1].rotation(j), controls[i].rotation(j), controls[i + 1].rotation(j));
    }
  }
  for (int i : {0, C - 1})
    for (int j = -1; j < s.jointCount(); ++j) {
      double* p = j < 0 ? controls[i].translation() : controls[i].rotation(j);
      if (problem.HasParameterBlock(p)) problem.SetParameterBlockConstant(p);
    }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  so.max_num_iterations = o.splineMaxIterations;
  so.function_tolerance = 1e-6;
  so.num_threads = std::max(1, o.threads);
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  for (int i = 1; i + 1 < C; ++i) clampRotations(controls[i], active, limit);

  // Every frame's delta from the spline (convex combination of controls).
  for (int f = 1; f + 1 < n; ++f) {
    FrameDeltas d(s.jointCount());
    for (int i = 0; i < SplineFrameCost::kControls; ++i) {
      const double wi = spline.weights[f][i];
      const FrameDeltas& c = controls[spline.firstControl[f] + i];
      for (size_t k = 0; k < d.v.size(); ++k) d.v[k] += wi * c.v[k];
    }
    applyFrameDeltas(clip, f, root, active, d);
  }
  return int(summary.iterations.size());
}

}  // namespace ms::refine_detail
