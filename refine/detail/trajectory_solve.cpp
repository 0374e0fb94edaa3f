// Trajectory refinement (paper 001, section 5):
//   Delta_motion = w1 Diff(TD) + w2 Delta_posture + w3 Diff(Z) + w4 Diff(V)
// Sections: active joints; shared helpers; continuity solve; per-frame baseline.
#include "refine/detail/trajectory_solve.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "motion/forward_kinematics.h"
#include "refine/detail/cost_functors.h"
#include "refine/detail/foot_intent.h"
#include "refine/detail/frame_deltas.h"
#include "refine/metrics.h"
#include "refine/trajectory.h"

namespace ms::refine_detail {

// ---- active joints ----------------------------------------------------------

std::vector<char> midFrameActiveJoints(const Skeleton& s, const JointRoles& roles,
                                       const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                                       bool freeTorso, bool torsoLines) {
  const int root = roles[SketchJoint::root];
  std::vector<char> torso(s.jointCount(), 0);
  if (roles.has(SketchJoint::spine)) {
    markAncestors(s, root, roles[SketchJoint::spine], torso);
    torso[roles[SketchJoint::spine]] = 1;
  }
  torso[root] = 1;
  std::vector<char> active(s.jointCount(), 0);
  auto add = [&](int joint) { markAncestors(s, root, joint, active); };
  for (const auto& t : targets) add(t.joint);
  for (size_t k = 0; k < contacts.joints.size(); ++k) {
    bool any = false;
    for (char p : contacts.planted[k]) any = any || p;
    if (any) add(contacts.joints[k]);
  }
  // Only the canonical limb joints (upper arm, forearm, thigh, shin, foot,
  // neck): a twist bone adds unknowns and no control.
  std::vector<char> canonical(s.jointCount(), 0);
  for (int k = 0; k < kSketchJointCount; ++k)
    if (roles.has(SketchJoint(k))) canonical[roles[SketchJoint(k)]] = 1;
  // With freeTorso, a line on a joint below the spine role (an arm, the
  // head) also frees the joints between the root and that limb: spine, chest
  // and clavicle (kTorsoJoint, a heavier posture prior), so a wrist that the
  // arm alone cannot bring to its line leans the upper body.
  std::vector<char> upper(s.jointCount(), 0);
  bool pelvis = false;
  for (const auto& t : targets) {
    if (freeTorso)
      for (SketchJoint limb : {SketchJoint::l_shoulder, SketchJoint::r_shoulder, SketchJoint::neck})
        if (roles.has(limb) && isDescendantOrSelf(s, t.joint, roles[limb]) && t.joint != roles[limb])
          markAncestors(s, root, roles[limb], upper);  // above the limb's first joint, up to the root
    if (!torsoLines) continue;
    // A line on the torso: a shoulder, the neck or the chest moves with the
    // joints below it down to the root; a hip only with the pelvis.
    for (SketchJoint part : {SketchJoint::l_shoulder, SketchJoint::r_shoulder, SketchJoint::neck, SketchJoint::spine})
      if (roles.has(part) && t.joint == roles[part]) markAncestors(s, root, t.joint, upper);
    for (SketchJoint hip : {SketchJoint::l_hip, SketchJoint::r_hip})
      if (roles.has(hip) && t.joint == roles[hip]) pelvis = true;
  }
  for (int j = 0; j < s.jointCount(); ++j) {
    if (!active[j]) continue;
    if (upper[j] && j != root) active[j] = kTorsoJoint;
    else if (torso[j] || !canonical[j]) active[j] = 0;
  }
  if (pelvis) active[root] = kTorsoJoint;
  return active;
}

int pelvisCounterChild(const Skeleton& s, const JointRoles& roles, const std::vector<char>& active) {
  const int root = roles[SketchJoint::root];
  if (!active[root] || !roles.has(SketchJoint::spine)) return -1;
  for (int j = roles[SketchJoint::spine]; j >= 0; j = s.joints[j].parent)
    if (s.joints[j].parent == root) return j;
  return -1;
}

// ---- shared helpers (detail/trajectory_solve.h) -------------------------------

std::vector<double*> chainBlocks(FrameDeltas& d, const Chain& c) {
  std::vector<double*> b{d.translation()};
  for (int j : c.blockJoints) b.push_back(d.rotation(j));
  return b;
}

void clampRotations(FrameDeltas& d, const std::vector<char>& active, double limit) {
  for (size_t j = 0; j < active.size(); ++j)
    if (active[j])
      for (int k = 0; k < 3; ++k) d.rotation(int(j))[k] = std::clamp(d.rotation(int(j))[k], -limit, limit);
}

void boundRotations(ceres::Problem& problem, FrameDeltas& d, const std::vector<char>& active, double limit) {
  for (size_t j = 0; j < active.size(); ++j) {
    if (!active[j] || !problem.HasParameterBlock(d.rotation(int(j)))) continue;
    for (int k = 0; k < 3; ++k) {
      problem.SetParameterLowerBound(d.rotation(int(j)), k, -limit);
      problem.SetParameterUpperBound(d.rotation(int(j)), k, limit);
    }
  }
}

// Drawn point matched to each frame by the timing clip's projected path
// (the source segment: refine/trajectory.h).
std::vector<std::vector<Vec2>> matchTargets(const Clip& clip, const JointRoles& roles,
                                            const std::vector<TrajectoryTarget>& targets, const SketchCamera& camera,
                                            const LineTimingOptions& lineTiming) {
  std::vector<std::vector<Vec2>> out;
  for (const auto& t : targets) out.push_back(timeDrawnLine(clip, roles, t.joint, camera, t.drawn, lineTiming, t.kept));
  return out;
}

FootContacts footPolicy(const FootContacts& source, const Clip& timing, const JointRoles& roles,
                        const std::vector<TrajectoryTarget>& targets, std::vector<std::vector<Vec2>>& matched,
                        const SketchCamera& camera, const RefineOptions& o) {
  if (!o.plantFeet) return {};
  if (!o.drawnFeetOverridePlants) return source;
  return resolveFootIntent(source, timing, roles, targets, matched, camera, o).contacts;
}

FootContacts endConsistentPlants(const FootContacts& feet, const Clip& ends, const RefineOptions& o) {
  if (o.endPlantGapCm <= 0) return feet;
  return releaseContradictedPlants(feet, ends, o.endPlantGapCm);
}

// The canonical joints whose position the active joints (or the body
// translation) move: they carry the depth and velocity terms.
std::vector<int> trackedJoints(const Skeleton& s, const JointRoles& roles, const std::vector<char>& active) {
  const int root = roles[SketchJoint::root];
  std::set<int> tracked{root};
  for (int k = 0; k < kSketchJointCount; ++k) {
    if (!roles.has(SketchJoint(k))) continue;
    int j = roles[SketchJoint(k)];
    if (!isDescendantOrSelf(s, j, root)) continue;
    for (int a = s.joints[j].parent; a >= 0 && a != s.joints[root].parent; a = s.joints[a].parent)
      if (active[a]) tracked.insert(j);
  }
  return {tracked.begin(), tracked.end()};
}

static ceres::Solver::Options solverOptions(const RefineOptions& o, bool sparse) {
  ceres::Solver::Options so;
  so.linear_solver_type = sparse ? ceres::SPARSE_NORMAL_CHOLESKY : ceres::DENSE_NORMAL_CHOLESKY;
  // Measured on bench_refine: Eigen's sparse Cholesky beats SuiteSparse's
  // supernodal one on these small banded systems (~2000 unknowns).
  so.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  so.max_num_iterations = o.maxIterations;
  so.function_tolerance = 1e-6;
  so.num_threads = std::max(1, o.threads);
  so.logging_type = ceres::SILENT;
  return so;
}

std::vector<ContactRun> contactRuns(const FootContacts& feet, const std::vector<std::vector<Vec3>>& positions) {
  std::vector<ContactRun> runs;
  const int n = int(positions.size());
  for (size_t k = 0; k < feet.joints.size(); ++k) {
    for (int f = 0; f < n;) {
      if (!feet.planted[k][f]) {
        ++f;
        continue;
      }
      int g = f;
      while (g + 1 < n && feet.planted[k][g + 1]) ++g;
      ContactRun r;
      r.foot = int(k), r.first = f, r.last = g;
      r.touchesEnd = f == 0 || g == n - 1;
      r.anchorFrame = f == 0 ? 0 : (g == n - 1 ? n - 1 : (f + g) / 2);
      r.plant = positions[r.anchorFrame][feet.joints[k]];
      r.lastPlant = positions[f == 0 && g == n - 1 ? g : r.anchorFrame][feet.joints[k]];
      runs.push_back(r);
      f = g + 1;
    }
  }
  return runs;
}

Vec3 runPlantAt(const ContactRun& run, int frame) {
  if (run.last <= run.first) return run.plant;
  const double x = std::clamp(double(frame - run.first) / (run.last - run.first), 0.0, 1.0);
  return run.plant + (run.lastPlant - run.plant) * (x * x * (3 - 2 * x));
}

// ---- continuity solve --------------------------------------------------------

int solveContinuity(Clip& clip, const Clip& timing, const JointRoles& roles,
                    const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                    const SketchCamera& camera, const RefineOptions& o) {
  const Skeleton& s = *clip.skeleton;
  const int n = clip.frameCount, root = roles[SketchJoint::root];
  if (n < 3) return 0;
  auto matched = matchTargets(timing, roles, targets, camera, o.lineTiming);
  const FootContacts feet =
      endConsistentPlants(footPolicy(contacts, timing, roles, targets, matched, camera, o), clip, o);
  std::vector<char> active =
      midFrameActiveJoints(s, roles, targets, feet, o.freeTorsoForArmLines, o.freeTorsoForTorsoLines);
  const int counter = pelvisCounterChild(s, roles, active);
  std::vector<int> tracked = trackedJoints(s, roles, active);
  const TrajectoryWeights& w = o.weights;
  CameraParams cam = CameraParams::from(camera);
  const Clip reference = clip;  // the blended motion: depth, velocity and chains refer to it

  // Reference world positions of the tracked joints and plant positions.
  std::vector<std::vector<Vec3>> P(n);
  for (int f = 0; f < n; ++f) P[f] = framePositions(reference, f);
  // A plant position per contact run (detail/trajectory_solve.h), fixed.
  std::vector<std::vector<Vec3>> plant(feet.joints.size(), std::vector<Vec3>(n));
  for (const ContactRun& run : contactRuns(feet, P))
    for (int h = run.first; h <= run.last; ++h) plant[run.foot][h] = runPlantAt(run, h);

  std::vector<FrameDeltas> d(n, FrameDeltas(s.jointCount()));
  std::vector<std::vector<Chain>> chains(n, std::vector<Chain>(s.jointCount()));
  auto chain = [&](int f, int joint) -> const Chain& {
    Chain& c = chains[f][joint];
    if (c.links.empty()) c = buildChain(reference, f, root, joint, active, counter);
    return c;
  };
  const double limit = o.jointLimitDegrees * M_PI / 180.0;
  int iterations = 0;
  {
    ceres::Problem::Options po;
    ceres::Problem problem(po);
    for (int f = 1; f + 1 < n; ++f) {
      for (size_t t = 0; t < targets.size(); ++t) {
        const Chain& c = chain(f, targets[t].joint);
        problem.AddResidualBlock(ProjectedJointResidual::Create(c, cam, matched[t][f], w.trajectory), nullptr,
                                 chainBlocks(d[f], c));
      }
      for (int j : tracked) {
        const Chain& c = chain(f, j);
        problem.AddResidualBlock(DepthChangeResidual::Create(c, cam, camera.depth(P[f][j]), w.depth), nullptr,
                                 chainBlocks(d[f], c));
      }
      for (size_t k = 0; k < feet.joints.size(); ++k) {
        if (!feet.planted[k][f]) continue;
        const Chain& c = chain(f, feet.joints[k]);
        problem.AddResidualBlock(FootPlantResidual::Create(c, plant[k][f], w.footPlant), nullptr,
                                 chainBlocks(d[f], c));
      }
      problem.AddResidualBlock(DeltaPriorResidual::Create(w.rootShift), nullptr, d[f].translation());
      for (int j = 0; j < s.jointCount(); ++j) {
        if (!active[j]) continue;
        problem.AddResidualBlock(
            DeltaPriorResidual::Create(w.posture * (active[j] == kTorsoJoint ? w.torsoPostureScale : 1.0)), nullptr,
            d[f].rotation(j));
        problem.AddResidualBlock(SoftLimitResidual::Create(limit, 100.0), nullptr, d[f].rotation(j));
      }
    }
    // Diff(V) in joint space (cheap: no FK), over every frame triple.
    for (int f = 1; f + 1 < n; ++f) {
      problem.AddResidualBlock(DeltaVelocityChangeResidual::Create(w.velocity * w.translationVelocityScale), nullptr,
                               d[f - 1].translation(), d[f].translation(), d[f + 1].translation());
      for (int j = 0; j < s.jointCount(); ++j)
        if (active[j])
          problem.AddResidualBlock(DeltaVelocityChangeResidual::Create(w.velocity), nullptr, d[f - 1].rotation(j),
                                   d[f].rotation(j), d[f + 1].rotation(j));
    }
    // The end frames were set by posture adjustment and stay fixed.
    for (int f : {0, n - 1}) {
      for (int j = -1; j < s.jointCount(); ++j) {
        double* p = j < 0 ? d[f].translation() : d[f].rotation(j);
        if (problem.HasParameterBlock(p)) problem.SetParameterBlockConstant(p);
      }
    }

    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions(o, true), &problem, &summary);
    iterations += int(summary.iterations.size());
    for (int f = 1; f + 1 < n; ++f) clampRotations(d[f], active, limit);
  }
  for (int f = 1; f + 1 < n; ++f) applyFrameDeltas(clip, f, root, active, d[f], counter);
  return iterations;
}

// ---- per-frame baseline -------------------------------------------------------

int solvePerFrame(Clip& clip, const Clip& timing, const JointRoles& roles,
                  const std::vector<TrajectoryTarget>& targets, const SketchCamera& camera, const RefineOptions& o) {
  const Skeleton& s = *clip.skeleton;
  const int n = clip.frameCount, root = roles[SketchJoint::root];
  std::vector<char> active =
      midFrameActiveJoints(s, roles, targets, FootContacts{}, o.freeTorsoForArmLines, o.freeTorsoForTorsoLines);
  const int counter = pelvisCounterChild(s, roles, active);
  CameraParams cam = CameraParams::from(camera);
  const auto matched = matchTargets(timing, roles, targets, camera, o.lineTiming);
  const double limit = o.jointLimitDegrees * M_PI / 180.0;
  int iterations = 0;
  for (int f = 1; f + 1 < n; ++f) {
    FrameDeltas d(s.jointCount());
    ceres::Problem problem;
    for (size_t t = 0; t < targets.size(); ++t) {
      Chain c = buildChain(clip, f, root, targets[t].joint, active, counter);
      auto blocks = chainBlocks(d, c);
      problem.AddResidualBlock(ProjectedJointResidual::Create(std::move(c), cam, matched[t][f], 1.0), nullptr,
                               blocks);
    }
    boundRotations(problem, d, active, limit);
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions(o, false), &problem, &summary);
    iterations += int(summary.iterations.size());
    applyFrameDeltas(clip, f, root, active, d, counter);
  }
  return iterations;
}

}  // namespace ms::refine_detail
