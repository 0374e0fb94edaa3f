// The default continuity solve (refine/refine.h, RefineMethod::Continuity):
// Delta_motion = w1 Diff(TD) + w2 Delta_posture + w3 Diff(Z) + w4 Diff(V)
// over a cubic B-spline displacement (detail/displacement_spline.h) instead
// of every frame's every joint. Unknowns: per free control i (1 .. C-2) one
// block of 3 for the body translation delta and one per active joint, plus
// one plant position per movable contact run. Per frame f in 1 .. n-2:
//   Diff(TD)  ProjectedJointResidual on the spline delta at f (per line);
//   Diff(Z)   DepthChangeResidual per tracked joint (every other frame);
//   plants    MovablePlantResidual (a pinned plant is a fixed value, not an unknown).
// Per control, quadratic terms (LinearTerm below): Delta_posture (w2 sqrt(h)
// times the delta, as DeltaPriorResidual), the soft joint limit (as
// SoftLimitResidual), and Diff(V) as the second difference of consecutive
// controls (as DeltaVelocityChangeResidual, w4 sqrt(h) / h^2, h = frames per
// span: the spline's acceleration is that difference over h^2, summed over h
// frames; with RefineOptions::splineAdaptiveKnots the spans differ and h is
// their mean, so the term is a smoothness prior on the controls rather than
// the exact acceleration). Each movable plant has PlantPriorResidual's prior.
//
// Solver: Levenberg-Marquardt written here rather than ceres::Solve. Each
// frame's residuals (the functors of refine/detail/cost_functors.h) and their
// Jacobians are accumulated in the frame's own small space (its translation and
// active joints, its plants); the frame's Gauss-Newton block J^T J is then
// projected onto the four controls of the frame (H_ik += w_i w_k H_f, the
// chain rule through delta(f) = sum_i w_i c_i). Giving Ceres the spline
// costs directly (a first version of this file did, with a wrapper
// CostFunction) makes it form J^T J over four times the blocks per residual,
// which measured slower than the all-frames solve.
//
// The Jacobians are the closed form of detail/chain_jacobian.h (the
// residuals are linear in the chain target's position), and the normal
// matrix is block-banded (detail/block_band.h: control blocks coupled to +-3
// neighbours, the plants by Schur complement), factored by blocks. With
// RefineOptions::splineReferenceSolver the Jacobians come from the Ceres
// autodiff functors and the assembled matrix is factored by Eigen's
// SimplicialLDLT (AMD ordering), as before: the same objective and steps,
// kept to check the fast path against (tests/refine/test_spline_solver.cpp).
#include <ceres/ceres.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "motion/forward_kinematics.h"
#include "refine/detail/block_band.h"
#include "refine/detail/chain_jacobian.h"
#include "refine/detail/cost_functors.h"
#include "refine/detail/displacement_spline.h"
#include "refine/detail/foot_intent.h"
#include "refine/detail/frame_deltas.h"
#include "refine/detail/trajectory_solve.h"

namespace ms::refine_detail {

namespace {

// One per-frame residual on the position x of its chain's target:
//   projected  r = w (Pi(x) - target)       (ProjectedJointResidual)
//   depth      r = w (view(x).z - depth)    (DepthChangeResidual)
//   plant      r = w (x - y - o), y the plant, o the frame's offset from it (MovablePlantResidual)
// `cost` is the same residual as a Ceres autodiff functor (the reference path).
struct Term {
  enum Kind { projectedJoint, depthChange, movablePlant } kind;
  Chain chain;
  double target[3] = {0, 0, 0};  // projected: px; depth: target[0], cm; plant: offset from the run's plant, cm
  double weight = 1;
  std::unique_ptr<ceres::CostFunction> cost;
  std::vector<int> slots;  // per chain block
  int plant = -1;          // plant run (kind plant)
  int line = -1;           // trajectory line (kind projected)
  int residuals() const { return kind == projectedJoint ? 2 : kind == depthChange ? 1 : 3; }
};

// Unknown layout: control i (1 .. C-2) holds 3 * S values (S slots), then 3 per plant.
struct Layout {
  int slotsPerFrame = 0, freeControls = 0, plants = 0;
  int control(int i, int slot) const { return ((i - 1) * slotsPerFrame + slot) * 3; }
  int plant(int p) const { return (freeControls * slotsPerFrame + p) * 3; }
  int size() const { return (freeControls * slotsPerFrame + plants) * 3; }
};

struct LinearTerm {  // r = w * (sum_k coef_k x[index_k + e]) for e = 0..2, minus target
  std::vector<std::pair<int, double>> entries;  // (unknown offset, coefficient)
  double weight;
  double target[3] = {0, 0, 0};
};

// Residuals of `t` at blocks (the chain's, then the plant's) into r, and
// with J their Jacobian, row-major residuals x 3 * blocks, by the closed form
// of detail/chain_jacobian.h.
void evaluateAnalytic(const Term& t, const double* const* blocks, const CameraParams& cam, const double* camRot,
                      double* r, double* J) {
  const int cb = chainBlockCount(t.chain), cols = 3 * (cb + (t.kind == Term::movablePlant ? 1 : 0));
  double x[3], dx[3 * 3 * (kMaxChainLinks + 1)];
  chainTargetJacobian(t.chain, blocks, x, J ? dx : nullptr);
  const int dxCols = 3 * cb;
  // Rows of dr/dx: residual k = w * (a_k . x) + constant.
  double a[3][3];
  int nr = t.residuals();
  if (t.kind == Term::projectedJoint) {
    double c[2];
    cam.project(x, c);
    r[0] = t.weight * (c[0] - t.target[0]);
    r[1] = t.weight * (c[1] - t.target[1]);
    for (int k = 0; k < 3; ++k) a[0][k] = cam.scale * camRot[k], a[1][k] = -cam.scale * camRot[3 + k];
  } else if (t.kind == Term::depthChange) {
    double v[3];
    cam.view(x, v);
    r[0] = t.weight * (v[2] - t.target[0]);
    for (int k = 0; k < 3; ++k) a[0][k] = camRot[6 + k];
  } else {
    const double* y = blocks[cb];
    for (int k = 0; k < 3; ++k) r[k] = t.weight * (x[k] - y[k] - t.target[k]);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) a[i][k] = i == k ? 1.0 : 0.0;
  }
  if (!J) return;
  for (int i = 0; i < nr; ++i) {
    for (int col = 0; col < dxCols; ++col)
      J[i * cols + col] = t.weight * (a[i][0] * dx[col] + a[i][1] * dx[dxCols + col] + a[i][2] * dx[2 * dxCols + col]);
    if (t.kind == Term::movablePlant)
      for (int k = 0; k < 3; ++k) J[i * cols + dxCols + k] = i == k ? -t.weight : 0.0;
  }
}

// Where the displacement must change fast (RefineOptions::splineAdaptiveKnots):
// per frame 1 + strength * c(f) / mean(c), c(f) the summed speed (px/frame)
// of the lines' initial residuals, drawn point minus projected joint.
std::vector<double> correctionDensity(const std::vector<std::vector<Vec3>>& P,
                                      const std::vector<TrajectoryTarget>& targets,
                                      const std::vector<std::vector<Vec2>>& matched, const SketchCamera& camera,
                                      double strength) {
  const int n = int(P.size());
  std::vector<double> c(n, 0.0);
  for (size_t t = 0; t < targets.size(); ++t) {
    auto residual = [&](int f) { return matched[t][f] - camera.project(P[f][targets[t].joint]); };
    for (int f = 0; f < n; ++f)
      c[f] += 0.5 * length(residual(std::min(f + 1, n - 1)) - residual(std::max(f - 1, 0)));
  }
  double mean = 0;
  for (double v : c) mean += v / n;
  std::vector<double> density(n, 1.0);
  if (mean > 1e-9)
    for (int f = 0; f < n; ++f) density[f] = 1 + strength * c[f] / mean;
  return density;
}

}  // namespace

int solveContinuitySpline(Clip& clip, const Clip& timing, const JointRoles& roles,
                          const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                          const SketchCamera& camera, const RefineOptions& o) {
  const Skeleton& s = *clip.skeleton;
  const int n = clip.frameCount, root = roles[SketchJoint::root];
  if (n < 3) return 0;
  const bool reference = o.splineReferenceSolver;
  // Drawn points per frame, and the foot intent policy (detail/foot_intent.h):
  // which plants a foot line keeps, and one target per kept plant.
  auto matched = matchTargets(timing, roles, targets, camera, o.lineTiming);
  const FootContacts feet =
      endConsistentPlants(footPolicy(contacts, timing, roles, targets, matched, camera, o), clip, o);
  const std::vector<char> active =
      midFrameActiveJoints(s, roles, targets, feet, o.freeTorsoForArmLines, o.freeTorsoForTorsoLines);
  const int counter = pelvisCounterChild(s, roles, active);
  const std::vector<int> tracked = trackedJoints(s, roles, active);
  const TrajectoryWeights& w = o.weights;
  const CameraParams cam = CameraParams::from(camera);
  double camRot[9];
  ceres::QuaternionToRotation(cam.q, camRot);
  const Clip blended = clip;  // the blended motion
  std::vector<std::vector<Vec3>> P(n);
  for (int f = 0; f < n; ++f) P[f] = framePositions(blended, f);
  const DisplacementSpline spline = o.splineAdaptiveKnots > 0
                                        ? makeDisplacementSpline(n, o.splineSpacingFrames,
                                                                 correctionDensity(P, targets, matched, camera, o.splineAdaptiveKnots))
                                        : makeDisplacementSpline(n, o.splineSpacingFrames);
  const int C = spline.controls;
  const double h = double(n - 1) / (C - 3);  // frames per span
  std::vector<int> slotOf(s.jointCount(), -1), activeJoints;
  for (int j = 0; j < s.jointCount(); ++j)
    if (active[j]) slotOf[j] = 1 + int(activeJoints.size()), activeJoints.push_back(j);

  const std::vector<ContactRun> runs = contactRuns(feet, P);
  // Plants: movable runs are unknowns; others are fixed values.
  Layout L;
  L.slotsPerFrame = 1 + int(activeJoints.size());
  L.freeControls = C - 2;
  std::vector<int> plantUnknown(runs.size(), -1);
  for (size_t r = 0; r < runs.size(); ++r)
    if (o.movablePlants && !runs[r].touchesEnd) plantUnknown[r] = L.plants++;
  const int N = L.size();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
  std::vector<std::array<double, 3>> fixedPlant(runs.size());
  for (size_t r = 0; r < runs.size(); ++r) fixedPlant[r] = {runs[r].plant.x, runs[r].plant.y, runs[r].plant.z};
  for (size_t r = 0; r < runs.size(); ++r)
    if (plantUnknown[r] >= 0)
      for (int k = 0; k < 3; ++k) x[L.plant(plantUnknown[r]) + k] = fixedPlant[r][k];

  // Per-frame residuals.
  std::vector<std::vector<Term>> terms(n);
  auto addTerm = [&](int f, Term::Kind kind, Chain c, const double* target, double weight, int plant) {
    Term t;
    t.kind = kind;
    t.weight = weight;
    t.plant = plant;
    t.slots.push_back(0);
    for (int j : c.blockJoints) t.slots.push_back(slotOf[j]);
    if (target) std::copy_n(target, kind == Term::projectedJoint ? 2 : kind == Term::depthChange ? 1 : 3, t.target);
    if (reference) {
      if (kind == Term::projectedJoint) t.cost.reset(ProjectedJointResidual::Create(c, cam, {target[0], target[1]}, weight));
      else if (kind == Term::depthChange) t.cost.reset(DepthChangeResidual::Create(c, cam, target[0], weight));
      else t.cost.reset(MovablePlantResidual::Create(c, weight, t.target));
    }
    t.chain = std::move(c);
    terms[f].push_back(std::move(t));
  };
  for (int f = 1; f + 1 < n; ++f) {
    for (size_t t = 0; t < targets.size(); ++t) {
      const double target[2] = {matched[t][f].x, matched[t][f].y};
      addTerm(f, Term::projectedJoint, buildChain(blended, f, root, targets[t].joint, active, counter), target,
              w.trajectory, -1);
      terms[f].back().line = int(t);
    }
    // Diff(Z) on every other frame with sqrt(2) the weight: the displacement
    // is smooth over a span of several frames, so this keeps the term's
    // total and halves its cost.
    if (f % 2 == 0 || f == n - 2)
      for (int j : tracked) {
        const double wz = w.depth * (f == n - 2 && f % 2 ? 1.0 : M_SQRT2), depth = camera.depth(P[f][j]);
        addTerm(f, Term::depthChange, buildChain(blended, f, root, j, active, counter), &depth, wz, -1);
      }
  }
  for (size_t r = 0; r < runs.size(); ++r)
    for (int f = std::max(runs[r].first, 1); f <= std::min(runs[r].last, n - 2); ++f) {
      const Vec3 d = runPlantAt(runs[r], f) - runs[r].plant;  // (detail/trajectory_solve.h)
      const double offset[3] = {d.x, d.y, d.z};
      addTerm(f, Term::movablePlant, buildChain(blended, f, root, feet.joints[runs[r].foot], active, counter),
              offset, w.footPlantSpline, int(r));
    }

  // Quadratic terms on the unknowns: priors, Diff(V) on controls, plant priors.
  const double sh = std::sqrt(h);
  std::vector<LinearTerm> linear;
  for (int i = 1; i + 1 < C; ++i)
    for (int slot = 0; slot < L.slotsPerFrame; ++slot) {
      bool translation = slot == 0;
      const bool torsoSlot = !translation && active[activeJoints[slot - 1]] == kTorsoJoint;
      linear.push_back(
          {{{L.control(i, slot), 1.0}}, (translation ? w.rootShift : w.posture * (torsoSlot ? w.torsoPostureScale : 1.0)) * sh});
      LinearTerm v{{}, w.velocity * (translation ? w.translationVelocityScale : torsoSlot ? w.torsoVelocityScale : 1.0) * sh / (h * h)};
      for (int k = -1; k <= 1; ++k)
        if (i + k >= 1 && i + k <= C - 2) v.entries.push_back({L.control(i + k, slot), k == 0 ? -2.0 : 1.0});
      linear.push_back(v);
    }
  const double limit = o.jointLimitDegrees * M_PI / 180.0, limitWeight = 100.0;

  // Per frame: the movable plants it touches (its local space is its slots,
  // then 3 per such plant).
  const int S3 = 3 * L.slotsPerFrame;
  std::vector<std::vector<int>> framePlants(n);
  for (int f = 1; f + 1 < n; ++f)
    for (const Term& t : terms[f]) {
      if (t.plant >= 0 && plantUnknown[t.plant] >= 0 &&
          std::find(framePlants[f].begin(), framePlants[f].end(), t.plant) == framePlants[f].end())
        framePlants[f].push_back(t.plant);
    }

  // Cost, and (with H, g) the Gauss-Newton normal equations at x.
  std::vector<double> deltaBuf(size_t(n) * S3);
  auto frameDelta = [&](const Eigen::VectorXd& xv, int f) {
    double* d = &deltaBuf[size_t(f) * S3];
    std::fill(d, d + S3, 0.0);
    for (int i = 0; i < 4; ++i) {
      int c = spline.firstControl[f] + i;
      if (c < 1 || c > C - 2) continue;
      const double wi = spline.weights[f][i];
      for (int e = 0; e < S3; ++e) d[e] += wi * xv[L.control(c, 0) + e];
    }
    return d;
  };
  auto plantPtr = [&](const Eigen::VectorXd& xv, int r) -> const double* {
    return plantUnknown[r] >= 0 ? xv.data() + L.plant(plantUnknown[r]) : fixedPlant[r].data();
  };
  double plantScale = 1;  // on the plant terms and priors (raised with the lines, below)
  BlockBandMatrix H(C - 2, S3, 3, 3 * L.plants);
  Eigen::VectorXd g(N);
  const int Nc = H.controlSize();
  Eigen::MatrixXd Hf, HssFull;
  Eigen::VectorXd gf;
  auto evaluate = [&](const Eigen::VectorXd& xv, bool withJacobians) {
    double cost = 0;
    if (withJacobians) H.setZero(), g.setZero();
    for (int f = 1; f + 1 < n; ++f) {
      const double* d = frameDelta(xv, f);
      const std::vector<int>& fp = framePlants[f];
      const int Lf = S3 + 3 * int(fp.size());
      if (withJacobians) Hf.setZero(Lf, Lf), gf.setZero(Lf);
      for (const Term& t : terms[f]) {
        const double* blocks[kMaxBlocks + 1];
        int local[kMaxBlocks + 1];
        int nb = 0;
        for (int slot : t.slots) local[nb] = 3 * slot, blocks[nb++] = d + 3 * slot;
        if (t.plant >= 0) {
          blocks[nb] = plantPtr(xv, t.plant);
          const int pi = int(std::find(fp.begin(), fp.end(), t.plant) - fp.begin());
          local[nb++] = plantUnknown[t.plant] >= 0 ? S3 + 3 * pi : -1;
        }
        const int nr = t.residuals(), cols = 3 * nb;
        double r[3], jac[3 * 3 * (kMaxBlocks + 1)];  // row-major, nr x cols
        if (reference) {  // Ceres autodiff: one nr x 3 block per parameter block
          double blockJac[kMaxBlocks + 1][9];
          double* jp[kMaxBlocks + 1];
          for (int b = 0; b < nb; ++b) jp[b] = blockJac[b];
          t.cost->Evaluate(blocks, r, withJacobians ? jp : nullptr);
          if (withJacobians)
            for (int b = 0; b < nb; ++b)
              for (int k = 0; k < nr; ++k)
                for (int p = 0; p < 3; ++p) jac[k * cols + 3 * b + p] = blockJac[b][3 * k + p];
        } else {
          evaluateAnalytic(t, blocks, cam, camRot, r, withJacobians ? jac : nullptr);
        }
        for (int k = 0; k < nr; ++k) cost += r[k] * r[k];
        if (!withJacobians) continue;
        // J^T J and J^T r by the term's 3-wide blocks (lower triangle of Hf: local[a] >= local[b]).
        for (int a = 0; a < nb; ++a) {
          if (local[a] < 0) continue;
          for (int p = 0; p < 3; ++p) {
            double gp = 0;
            for (int k = 0; k < nr; ++k) gp += jac[k * cols + 3 * a + p] * r[k];
            gf[local[a] + p] += gp;
          }
          for (int b = 0; b < nb; ++b) {
            if (local[b] < 0 || local[b] > local[a]) continue;
            for (int p = 0; p < 3; ++p)
              for (int q = 0; q < 3; ++q) {
                double v = 0;
                for (int k = 0; k < nr; ++k) v += jac[k * cols + 3 * a + p] * jac[k * cols + 3 * b + q];
                Hf(local[a] + p, local[b] + q) += v;
              }
          }
        }
      }
      if (!withJacobians) continue;
      // Project onto the unknowns: slot entries through the frame's controls.
      int ctrl[4];
      double wt[4];
      int nc = 0;
      for (int i = 0; i < 4; ++i) {
        int c = spline.firstControl[f] + i;
        if (c >= 1 && c <= C - 2 && spline.weights[f][i] != 0) ctrl[nc] = c, wt[nc++] = spline.weights[f][i];
      }
      // Block form of H_ck += w_c w_k H_f (slots), H_cp += w_c H_f (slot-plant), H_pp += H_f,
      // lower triangles (controls ascend: ctrl[i] >= ctrl[k] for i >= k).
      const int np = int(fp.size());
      const auto Hss = Hf.topLeftCorner(S3, S3);
      HssFull = Hss.selfadjointView<Eigen::Lower>();
      for (int i = 0; i < nc; ++i) {
        const int ci = L.control(ctrl[i], 0);
        g.segment(ci, S3) += wt[i] * gf.head(S3);
        for (int k = 0; k <= i; ++k) H.block(ctrl[i] - 1, ctrl[i] - ctrl[k]) += (wt[i] * wt[k]) * HssFull;
        for (int p = 0; p < np; ++p)
          H.coupling.block(ci, L.plant(plantUnknown[fp[p]]) - Nc, S3, 3) += wt[i] * Hf.block(S3 + 3 * p, 0, 3, S3).transpose();
      }
      for (int p = 0; p < np; ++p) {
        const int gp = L.plant(plantUnknown[fp[p]]);
        g.segment(gp, 3) += gf.segment(S3 + 3 * p, 3);
        for (int q = 0; q < np; ++q) {
          const int gq = L.plant(plantUnknown[fp[q]]);
          // Hf's lower triangle holds (S3 + 3 max(p, q), S3 + 3 min(p, q)).
          Eigen::Matrix3d b = p >= q ? Eigen::Matrix3d(Hf.block(S3 + 3 * p, S3 + 3 * q, 3, 3))
                                     : Eigen::Matrix3d(Hf.block(S3 + 3 * q, S3 + 3 * p, 3, 3).transpose());
          if (p == q) b = Eigen::Matrix3d(b.selfadjointView<Eigen::Lower>());
          if (gp >= gq) H.corner.block(gp - Nc, gq - Nc, 3, 3) += b;
        }
      }
    }
    for (const LinearTerm& t : linear)
      for (int e = 0; e < 3; ++e) {
        double r = -t.target[e];
        for (auto [idx, coef] : t.entries) r += coef * xv[idx + e];
        r *= t.weight;
        cost += r * r;
        if (!withJacobians) continue;
        for (auto [i1, c1] : t.entries) {
          g[i1 + e] += t.weight * c1 * r;
          for (auto [i2, c2] : t.entries) H.accumulateLower(i1 + e, i2 + e, t.weight * t.weight * c1 * c2);
        }
      }
    for (int i = 1; i + 1 < C; ++i)  // soft joint limits on controls (the convex hull bounds every frame)
      for (int slot = 1; slot < L.slotsPerFrame; ++slot)
        for (int e = 0; e < 3; ++e) {
          const int idx = L.control(i, slot) + e;
          const double excess = std::abs(xv[idx]) - limit;
          if (excess <= 0) continue;
          const double r = limitWeight * excess, jac = limitWeight * (xv[idx] > 0 ? 1.0 : -1.0);
          cost += r * r;
          if (withJacobians) g[idx] += jac * r, H.accumulateLower(idx, idx, jac * jac);
        }
    for (size_t rr = 0; rr < runs.size(); ++rr) {
      if (plantUnknown[rr] < 0) continue;
      const int idx = L.plant(plantUnknown[rr]);
      const double wk[3] = {plantScale * w.plantPriorHorizontal, plantScale * w.plantPriorVertical,
                            plantScale * w.plantPriorHorizontal};
      for (int e = 0; e < 3; ++e) {
        const double r = wk[e] * (xv[idx + e] - fixedPlant[rr][e]);
        cost += r * r;
        if (withJacobians) g[idx + e] += wk[e] * r, H.accumulateLower(idx + e, idx + e, wk[e] * wk[e]);
      }
    }
    return 0.5 * cost;
  };

  using Clock = std::chrono::steady_clock;
  double tEval = 0, tFactor = 0, tTrial = 0;
  int attempts = 0;
  auto since = [](Clock::time_point a) { return std::chrono::duration<double, std::milli>(Clock::now() - a).count(); };
  auto tStart = Clock::now();
  // Levenberg-Marquardt on the normal equations.
  BlockBandCholesky band;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;  // the reference path
  bool analysed = false;
  std::vector<std::pair<int, int>> pattern;
  double lambda = 1e-4, nu = 2;
  auto t0 = Clock::now();
  double cost = evaluate(x, true);
  tEval += since(t0);
  int iterations = 0, shortenedSteps = 0;
  // Step length (RefineOptions::splineStepLength): the cost along the step,
  // f(a) ~ f(0) + a g.step + a^2 c with c from f(1), is least at
  // a* = -g.step / 2c. Where the lines and the priors pull against each
  // other the Gauss-Newton model misses curvature and the full step
  // overshoots (gain ratios of 0.2-0.4 over many iterations); a* < 0.9
  // is tried (never below 0.1), and kept where it costs less. On return
  // `trial` and `trialCost` are the point taken; true when shortened.
  auto shortened = [&](const Eigen::VectorXd& step, Eigen::VectorXd& trial, double& trialCost) {
    if (!o.splineStepLength) return false;
    const double slope = g.dot(step), c = trialCost - cost - slope;
    if (!(slope < 0) || !(c > 0)) return false;
    const double a = std::max(0.1, -slope / (2 * c));
    if (a >= 0.9) return false;
    Eigen::VectorXd shorter = x + a * step;
    auto tt = Clock::now();
    const double shorterCost = evaluate(shorter, false);
    tTrial += since(tt);
    if (!(shorterCost < trialCost)) return false;
    trial = std::move(shorter), trialCost = shorterCost;
    ++shortenedSteps;
    return true;
  };
  auto levenbergMarquardt = [&] {  // from x, cost, lambda: on until converged or out of iterations
    for (int it = 0; it < o.splineMaxIterations; ++it) {
      ++iterations;
      bool accepted = false;
      for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
        ++attempts;
        auto tf = Clock::now();
        Eigen::VectorXd step;
        if (reference) {
          // The previous path: the pattern of the first normal matrix (its
          // non-zeros and the diagonal), analysed once.
          if (pattern.empty()) pattern = H.lowerPattern();
          std::vector<Eigen::Triplet<double>> trip;
          trip.reserve(pattern.size());
          for (auto [r, c] : pattern) {
            const double v = H.lower(r, c);
            trip.emplace_back(r, c, r == c ? v * (1 + lambda) + 1e-9 : v);
          }
          Eigen::SparseMatrix<double> A(N, N);
          A.setFromTriplets(trip.begin(), trip.end());
          if (!analysed) ldlt.analyzePattern(A), analysed = true;
          ldlt.factorize(A);
          if (ldlt.info() != Eigen::Success) {
            lambda *= 10;
            continue;
          }
          step = ldlt.solve(-g);
        } else {
          if (!band.factor(H, lambda, 1e-9)) {
            lambda *= 10;
            continue;
          }
          step = band.solve(-g);
        }
        tFactor += since(tf);
        Eigen::VectorXd trial = x + step;
        auto tt = Clock::now();
        double trialCost = evaluate(trial, false);
        tTrial += since(tt);
        // Gain ratio against the model decrease -(g.step + 0.5 step.H.step)
        // (Nielsen's damping update).
        Eigen::VectorXd Hs = H.multiply(step);
        const double predicted = -(g.dot(step) + 0.5 * step.dot(Hs));
        const double rho = predicted > 0 ? (cost - trialCost) / predicted : -1;
        shortened(step, trial, trialCost);
        if (trialCost < cost) {
          const double decrease = (cost - trialCost) / std::max(cost, 1e-12);
          x = trial;
          // Where only a shortened step went down hill (rho <= 0 for the full
          // step), damp more.
          lambda *= rho > 0 ? std::max(1.0 / 3, 1 - std::pow(2 * rho - 1, 3)) : 2.0;
          lambda = std::max(lambda, 1e-9);
          nu = 2;
          accepted = true;
          if (decrease < o.splineTolerance) it = o.splineMaxIterations;  // converged
          else {
            auto te = Clock::now();
            cost = evaluate(x, true);
            tEval += since(te);
          }
        } else {
          lambda *= nu;
          nu *= 2;
        }
      }
      if (!accepted) break;
    }
  };
  levenbergMarquardt();
  // A line the solve left farther than splineLineTolerancePx (RMS over the
  // frames between the ends) from the drawing gets twice the weight and the
  // solve goes on from where it stopped, up to splineLineRounds times: the
  // fixed weights balance smoothness against the lines for a typical drawing,
  // and where they leave one line visibly off (a body that must travel much
  // farther than the source's), the artist's line wins over smoothness. Not
  // over a planted foot: the plant terms and priors are raised alike, so a
  // line never gains on a plant it contradicts (the foot policy decided that).
  for (int round = 0; round < o.splineLineRounds && o.splineLineTolerancePx > 0 && !targets.empty(); ++round) {
    std::vector<double> sum(targets.size(), 0.0);
    std::vector<int> count(targets.size(), 0);
    for (int f = 1; f + 1 < n; ++f) {
      const double* d = frameDelta(x, f);
      for (const Term& t : terms[f]) {
        if (t.kind != Term::projectedJoint) continue;
        const double* blocks[kMaxBlocks + 1];
        int nb = 0;
        for (int slot : t.slots) blocks[nb++] = d + 3 * slot;
        double r[3];
        if (reference) t.cost->Evaluate(blocks, r, nullptr);
        else evaluateAnalytic(t, blocks, cam, camRot, r, nullptr);
        sum[t.line] += (r[0] * r[0] + r[1] * r[1]) / (t.weight * t.weight);
        count[t.line]++;
      }
    }
    std::vector<char> raise(targets.size(), 0);
    bool any = false;
    for (size_t l = 0; l < targets.size(); ++l)
      if (count[l] && std::sqrt(sum[l] / count[l]) > o.splineLineTolerancePx) raise[l] = 1, any = true;
    if (!any) break;
    plantScale *= 2;
    for (int f = 1; f + 1 < n; ++f)
      for (Term& t : terms[f]) {
        const bool line = t.kind == Term::projectedJoint && raise[t.line], plant = t.kind == Term::movablePlant;
        if (!line && !plant) continue;
        t.weight *= 2;
        if (reference && line)
          t.cost.reset(ProjectedJointResidual::Create(t.chain, cam, {t.target[0], t.target[1]}, t.weight));
        if (reference && plant) t.cost.reset(MovablePlantResidual::Create(t.chain, t.weight, t.target));
      }
    cost = evaluate(x, true);
    lambda = 1e-4, nu = 2;
    levenbergMarquardt();
  }
  if (std::getenv("MS_REFINE_PROFILE"))  // diagnostics for bench_refine runs
    std::fprintf(stderr,
                 "spline solve%s: N=%d plants=%d nnz=%zu iterations=%d shortened=%d attempts=%d eval %.1f ms, factor %.1f ms, trial %.1f ms, "
                 "total %.1f ms\n",
                 reference ? " (reference)" : "", N, L.plants, pattern.size(), iterations, shortenedSteps, attempts, tEval, tFactor, tTrial,
                 since(tStart));

  // Clamp controls to the limits, then every frame's delta from the spline.
  for (int i = 1; i + 1 < C; ++i)
    for (int slot = 1; slot < L.slotsPerFrame; ++slot)
      for (int e = 0; e < 3; ++e) {
        double& v = x[L.control(i, slot) + e];
        v = std::clamp(v, -limit, limit);
      }
  for (int f = 1; f + 1 < n; ++f) {
    const double* d = frameDelta(x, f);
    FrameDeltas fd(s.jointCount());
    for (int e = 0; e < 3; ++e) fd.translation()[e] = d[e];
    for (int j : activeJoints)
      for (int e = 0; e < 3; ++e) fd.rotation(j)[e] = d[3 * slotOf[j] + e];
    applyFrameDeltas(clip, f, root, active, fd, counter);
  }
  return iterations;
}

}  // namespace ms::refine_detail
