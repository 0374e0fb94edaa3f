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

struct LinearTerm {                             // r = w * (sum_k coef_k x[index_k + e]) for e = 0..2, minus target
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
    for (int f = 0; f < n; ++f) c[f] += 0.5 * length(residual(std::min(f + 1, n - 1)) - residual(std::max(f - 1, 0)));
  }
  double mean = 0;
  for (double v : c) mean += v / n;
  std::vector<double> density(n, 1.0);
  if (mean > 1e-9)
    for (int f = 0; f < n; ++f) density[f] = 1 + strength * c[f] / mean;
  return density;
}

// The unknowns, residual terms and normal equations of one solve: the spline
// controls and the movable plants of the layout above.
class SplineProblem {
 public:
  SplineProblem(const Clip& clip, const Clip& timing, const JointRoles& roles,
                const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts, const SketchCamera& camera,
                const RefineOptions& o);
  int unknowns() const { return L_.size(); }
  int plants() const { return L_.plants; }
  // Zero deltas, the movable plants where the source has them.
  Eigen::VectorXd start() const;
  // 0.5 * the cost at x; with Jacobians, H and g become the Gauss-Newton
  // normal equations at x.
  double evaluate(const Eigen::VectorXd& x, bool withJacobians);
  // Doubles the weight of each line left farther than tolerancePx (RMS over
  // the inner frames) from the drawing at x, and the plants' alike; false
  // when every line is within it.
  bool raiseUnmetLines(const Eigen::VectorXd& x, double tolerancePx);
  // Clamps x's rotation controls to the joint limit and writes every inner
  // frame's delta into clip.
  void apply(Eigen::VectorXd& x, Clip& clip);

  BlockBandMatrix H;
  Eigen::VectorXd g;

 private:
  void addTerm(int f, Term::Kind kind, Chain c, const double* target, double weight, int plant);
  void addFrameTerms(const std::vector<TrajectoryTarget>& targets, const std::vector<std::vector<Vec2>>& matched,
                     const std::vector<int>& tracked, const std::vector<std::vector<Vec3>>& P);
  void addPlantTerms();
  void addQuadraticTerms();
  void findFramePlants();
  const double* frameDelta(const Eigen::VectorXd& x, int f);
  const double* plantAt(const Eigen::VectorXd& x, int run) const {
    return plantUnknown_[run] >= 0 ? x.data() + L_.plant(plantUnknown_[run]) : fixedPlant_[run].data();
  }
  // One term's residuals r and (jac non-null) Jacobian, row-major
  // residuals x 3 * blocks.
  void evaluateTerm(const Term& t, const double* const* blocks, int nb, double* r, double* jac) const;
  double evaluateFrame(const Eigen::VectorXd& x, int f, bool withJacobians);  // its J^T J, J^T r into Hf_, gf_
  void projectFrame(int f);  // Hf_, gf_ through the frame's controls into H, g
  double evaluateQuadratic(const Eigen::VectorXd& x, bool withJacobians);

  const Clip blended_;  // the blended motion the deltas apply to
  const Skeleton& s_;
  const SketchCamera camera_;
  const RefineOptions& o_;
  const TrajectoryWeights& w_;
  const bool reference_;
  const int n_, root_;
  const CameraParams cam_;
  double camRot_[9];
  std::vector<char> active_;
  int counter_ = -1;
  int lines_ = 0;  // trajectory lines
  DisplacementSpline spline_;
  int C_ = 0;
  double h_ = 1;  // frames per span
  std::vector<int> slotOf_, activeJoints_;
  FootContacts feet_;
  std::vector<ContactRun> runs_;
  Layout L_;
  int S3_ = 0;
  std::vector<int> plantUnknown_;
  std::vector<std::array<double, 3>> fixedPlant_;
  std::vector<std::vector<Term>> terms_;
  std::vector<LinearTerm> linear_;
  std::vector<std::vector<int>> framePlants_;
  std::vector<double> deltaBuf_;
  double limit_ = 0;
  double plantScale_ = 1;  // on the plant terms and priors (raised with the lines)
  Eigen::MatrixXd Hf_, HssFull_;
  Eigen::VectorXd gf_;
};

SplineProblem::SplineProblem(const Clip& clip, const Clip& timing, const JointRoles& roles,
                             const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                             const SketchCamera& camera, const RefineOptions& o)
    : blended_(clip),
      s_(*clip.skeleton),
      camera_(camera),
      o_(o),
      w_(o.weights),
      reference_(o.splineReferenceSolver),
      n_(clip.frameCount),
      root_(roles[SketchJoint::root]),
      cam_(CameraParams::from(camera)) {
  ceres::QuaternionToRotation(cam_.q, camRot_);
  // Drawn points per frame, and the foot intent policy (detail/foot_intent.h):
  // which plants a foot line keeps, and one target per kept plant.
  auto matched = matchTargets(timing, roles, targets, camera, o.lineTiming);
  feet_ = endConsistentPlants(footPolicy(contacts, timing, roles, targets, matched, camera, o), clip, o);
  active_ = midFrameActiveJoints(s_, roles, targets, feet_, o.freeTorsoForArmLines, o.freeTorsoForTorsoLines);
  counter_ = pelvisCounterChild(s_, roles, active_);
  std::vector<std::vector<Vec3>> P(n_);
  for (int f = 0; f < n_; ++f) P[f] = framePositions(blended_, f);
  spline_ = o.splineAdaptiveKnots > 0
                ? makeDisplacementSpline(n_, o.splineSpacingFrames,
                                         correctionDensity(P, targets, matched, camera, o.splineAdaptiveKnots))
                : makeDisplacementSpline(n_, o.splineSpacingFrames);
  C_ = spline_.controls;
  h_ = double(n_ - 1) / (C_ - 3);
  slotOf_.assign(s_.jointCount(), -1);
  for (int j = 0; j < s_.jointCount(); ++j)
    if (active_[j]) slotOf_[j] = 1 + int(activeJoints_.size()), activeJoints_.push_back(j);

  // Plants: movable runs are unknowns; others are fixed values.
  runs_ = contactRuns(feet_, P);
  L_.slotsPerFrame = 1 + int(activeJoints_.size());
  L_.freeControls = C_ - 2;
  S3_ = 3 * L_.slotsPerFrame;
  plantUnknown_.assign(runs_.size(), -1);
  fixedPlant_.resize(runs_.size());
  for (size_t r = 0; r < runs_.size(); ++r) {
    if (o.movablePlants && !runs_[r].touchesEnd) plantUnknown_[r] = L_.plants++;
    fixedPlant_[r] = {runs_[r].plant.x, runs_[r].plant.y, runs_[r].plant.z};
  }
  limit_ = o.jointLimitDegrees * M_PI / 180.0;
  terms_.resize(n_);
  addFrameTerms(targets, matched, trackedJoints(s_, roles, active_), P);
  addPlantTerms();
  addQuadraticTerms();
  findFramePlants();
  deltaBuf_.resize(size_t(n_) * S3_);
  H = BlockBandMatrix(C_ - 2, S3_, 3, 3 * L_.plants);
  g.resize(unknowns());
}

Eigen::VectorXd SplineProblem::start() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(unknowns());
  for (size_t r = 0; r < runs_.size(); ++r)
    if (plantUnknown_[r] >= 0)
      for (int k = 0; k < 3; ++k) x[L_.plant(plantUnknown_[r]) + k] = fixedPlant_[r][k];
  return x;
}

void SplineProblem::addTerm(int f, Term::Kind kind, Chain c, const double* target, double weight, int plant) {
  Term t;
  t.kind = kind;
  t.weight = weight;
  t.plant = plant;
  t.slots.push_back(0);
  for (int j : c.blockJoints) t.slots.push_back(slotOf_[j]);
  if (target) std::copy_n(target, kind == Term::projectedJoint ? 2 : kind == Term::depthChange ? 1 : 3, t.target);
  if (reference_) {
    if (kind == Term::projectedJoint)
      t.cost.reset(ProjectedJointResidual::Create(c, cam_, {target[0], target[1]}, weight));
    else if (kind == Term::depthChange)
      t.cost.reset(DepthChangeResidual::Create(c, cam_, target[0], weight));
    else
      t.cost.reset(MovablePlantResidual::Create(c, weight, t.target));
  }
  t.chain = std::move(c);
  terms_[f].push_back(std::move(t));
}

// Diff(TD) per line and frame; Diff(Z) on every other frame with sqrt(2) the
// weight: the displacement is smooth over a span of several frames, so this
// keeps the term's total and halves its cost.
void SplineProblem::addFrameTerms(const std::vector<TrajectoryTarget>& targets,
                                  const std::vector<std::vector<Vec2>>& matched, const std::vector<int>& tracked,
                                  const std::vector<std::vector<Vec3>>& P) {
  lines_ = int(targets.size());
  for (int f = 1; f + 1 < n_; ++f) {
    for (size_t t = 0; t < targets.size(); ++t) {
      const double target[2] = {matched[t][f].x, matched[t][f].y};
      addTerm(f, Term::projectedJoint, buildChain(blended_, f, root_, targets[t].joint, active_, counter_), target,
              w_.trajectory, -1);
      terms_[f].back().line = int(t);
    }
    if (f % 2 == 0 || f == n_ - 2)
      for (int j : tracked) {
        const double wz = w_.depth * (f == n_ - 2 && f % 2 ? 1.0 : M_SQRT2), depth = camera_.depth(P[f][j]);
        addTerm(f, Term::depthChange, buildChain(blended_, f, root_, j, active_, counter_), &depth, wz, -1);
      }
  }
}

void SplineProblem::addPlantTerms() {
  for (size_t r = 0; r < runs_.size(); ++r)
    for (int f = std::max(runs_[r].first, 1); f <= std::min(runs_[r].last, n_ - 2); ++f) {
      const Vec3 d = runPlantAt(runs_[r], f) - runs_[r].plant;  // (detail/trajectory_solve.h)
      const double offset[3] = {d.x, d.y, d.z};
      addTerm(f, Term::movablePlant, buildChain(blended_, f, root_, feet_.joints[runs_[r].foot], active_, counter_),
              offset, w_.footPlantSpline, int(r));
    }
}

// Per control: Delta_posture as a prior on its delta, Diff(V) as the second
// difference of consecutive controls.
void SplineProblem::addQuadraticTerms() {
  const double sh = std::sqrt(h_);
  for (int i = 1; i + 1 < C_; ++i)
    for (int slot = 0; slot < L_.slotsPerFrame; ++slot) {
      bool translation = slot == 0;
      const bool torsoSlot = !translation && active_[activeJoints_[slot - 1]] == kTorsoJoint;
      linear_.push_back({{{L_.control(i, slot), 1.0}},
                         (translation ? w_.rootShift : w_.posture * (torsoSlot ? w_.torsoPostureScale : 1.0)) * sh});
      LinearTerm v{{},
                   w_.velocity *
                       (translation ? w_.translationVelocityScale
                        : torsoSlot ? w_.torsoVelocityScale
                                    : 1.0) *
                       sh / (h_ * h_)};
      for (int k = -1; k <= 1; ++k)
        if (i + k >= 1 && i + k <= C_ - 2) v.entries.push_back({L_.control(i + k, slot), k == 0 ? -2.0 : 1.0});
      linear_.push_back(v);
    }
}

// A frame's local space is its slots, then 3 per movable plant it touches.
void SplineProblem::findFramePlants() {
  framePlants_.assign(n_, {});
  for (int f = 1; f + 1 < n_; ++f)
    for (const Term& t : terms_[f]) {
      if (t.plant >= 0 && plantUnknown_[t.plant] >= 0 &&
          std::find(framePlants_[f].begin(), framePlants_[f].end(), t.plant) == framePlants_[f].end())
        framePlants_[f].push_back(t.plant);
    }
}

const double* SplineProblem::frameDelta(const Eigen::VectorXd& x, int f) {
  double* d = &deltaBuf_[size_t(f) * S3_];
  std::fill(d, d + S3_, 0.0);
  for (int i = 0; i < 4; ++i) {
    int c = spline_.firstControl[f] + i;
    if (c < 1 || c > C_ - 2) continue;
    const double wi = spline_.weights[f][i];
    for (int e = 0; e < S3_; ++e) d[e] += wi * x[L_.control(c, 0) + e];
  }
  return d;
}

void SplineProblem::evaluateTerm(const Term& t, const double* const* blocks, int nb, double* r, double* jac) const {
  if (!reference_) return evaluateAnalytic(t, blocks, cam_, camRot_, r, jac);
  // Ceres autodiff: one nr x 3 block per parameter block.
  const int nr = t.residuals(), cols = 3 * nb;
  double blockJac[kMaxBlocks + 1][9];
  double* jp[kMaxBlocks + 1];
  for (int b = 0; b < nb; ++b) jp[b] = blockJac[b];
  t.cost->Evaluate(blocks, r, jac ? jp : nullptr);
  if (jac)
    for (int b = 0; b < nb; ++b)
      for (int k = 0; k < nr; ++k)
        for (int p = 0; p < 3; ++p) jac[k * cols + 3 * b + p] = blockJac[b][3 * k + p];
}

double SplineProblem::evaluateFrame(const Eigen::VectorXd& x, int f, bool withJacobians) {
  double cost = 0;
  const double* d = frameDelta(x, f);
  const std::vector<int>& fp = framePlants_[f];
  const int Lf = S3_ + 3 * int(fp.size());
  if (withJacobians) Hf_.setZero(Lf, Lf), gf_.setZero(Lf);
  for (const Term& t : terms_[f]) {
    const double* blocks[kMaxBlocks + 1];
    int local[kMaxBlocks + 1];
    int nb = 0;
    for (int slot : t.slots) local[nb] = 3 * slot, blocks[nb++] = d + 3 * slot;
    if (t.plant >= 0) {
      blocks[nb] = plantAt(x, t.plant);
      const int pi = int(std::find(fp.begin(), fp.end(), t.plant) - fp.begin());
      local[nb++] = plantUnknown_[t.plant] >= 0 ? S3_ + 3 * pi : -1;
    }
    const int nr = t.residuals(), cols = 3 * nb;
    double r[3], jac[3 * 3 * (kMaxBlocks + 1)];  // row-major, nr x cols
    evaluateTerm(t, blocks, nb, r, withJacobians ? jac : nullptr);
    for (int k = 0; k < nr; ++k) cost += r[k] * r[k];
    if (!withJacobians) continue;
    // J^T J and J^T r by the term's 3-wide blocks (lower triangle of Hf: local[a] >= local[b]).
    for (int a = 0; a < nb; ++a) {
      if (local[a] < 0) continue;
      for (int p = 0; p < 3; ++p) {
        double gp = 0;
        for (int k = 0; k < nr; ++k) gp += jac[k * cols + 3 * a + p] * r[k];
        gf_[local[a] + p] += gp;
      }
      for (int b = 0; b < nb; ++b) {
        if (local[b] < 0 || local[b] > local[a]) continue;
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q) {
            double v = 0;
            for (int k = 0; k < nr; ++k) v += jac[k * cols + 3 * a + p] * jac[k * cols + 3 * b + q];
            Hf_(local[a] + p, local[b] + q) += v;
          }
      }
    }
  }
  return cost;
}

// Block form of H_ck += w_c w_k H_f (slots), H_cp += w_c H_f (slot-plant),
// H_pp += H_f, lower triangles (controls ascend: ctrl[i] >= ctrl[k] for i >= k).
void SplineProblem::projectFrame(int f) {
  int ctrl[4];
  double wt[4];
  int nc = 0;
  for (int i = 0; i < 4; ++i) {
    int c = spline_.firstControl[f] + i;
    if (c >= 1 && c <= C_ - 2 && spline_.weights[f][i] != 0) ctrl[nc] = c, wt[nc++] = spline_.weights[f][i];
  }
  const std::vector<int>& fp = framePlants_[f];
  const int np = int(fp.size()), Nc = H.controlSize();
  const auto Hss = Hf_.topLeftCorner(S3_, S3_);
  HssFull_ = Hss.selfadjointView<Eigen::Lower>();
  for (int i = 0; i < nc; ++i) {
    const int ci = L_.control(ctrl[i], 0);
    g.segment(ci, S3_) += wt[i] * gf_.head(S3_);
    for (int k = 0; k <= i; ++k) H.block(ctrl[i] - 1, ctrl[i] - ctrl[k]) += (wt[i] * wt[k]) * HssFull_;
    for (int p = 0; p < np; ++p)
      H.coupling.block(ci, L_.plant(plantUnknown_[fp[p]]) - Nc, S3_, 3) +=
          wt[i] * Hf_.block(S3_ + 3 * p, 0, 3, S3_).transpose();
  }
  for (int p = 0; p < np; ++p) {
    const int gp = L_.plant(plantUnknown_[fp[p]]);
    g.segment(gp, 3) += gf_.segment(S3_ + 3 * p, 3);
    for (int q = 0; q < np; ++q) {
      const int gq = L_.plant(plantUnknown_[fp[q]]);
      // Hf's lower triangle holds (S3 + 3 max(p, q), S3 + 3 min(p, q)).
      Eigen::Matrix3d b = p >= q ? Eigen::Matrix3d(Hf_.block(S3_ + 3 * p, S3_ + 3 * q, 3, 3))
                                 : Eigen::Matrix3d(Hf_.block(S3_ + 3 * q, S3_ + 3 * p, 3, 3).transpose());
      if (p == q) b = Eigen::Matrix3d(b.selfadjointView<Eigen::Lower>());
      if (gp >= gq) H.corner.block(gp - Nc, gq - Nc, 3, 3) += b;
    }
  }
}

// The linear terms, the soft joint limits on the controls (the convex hull
// bounds every frame) and the movable plants' priors.
double SplineProblem::evaluateQuadratic(const Eigen::VectorXd& x, bool withJacobians) {
  double cost = 0;
  for (const LinearTerm& t : linear_)
    for (int e = 0; e < 3; ++e) {
      double r = -t.target[e];
      for (auto [idx, coef] : t.entries) r += coef * x[idx + e];
      r *= t.weight;
      cost += r * r;
      if (!withJacobians) continue;
      for (auto [i1, c1] : t.entries) {
        g[i1 + e] += t.weight * c1 * r;
        for (auto [i2, c2] : t.entries) H.accumulateLower(i1 + e, i2 + e, t.weight * t.weight * c1 * c2);
      }
    }
  const double limitWeight = 100.0;
  for (int i = 1; i + 1 < C_; ++i)
    for (int slot = 1; slot < L_.slotsPerFrame; ++slot)
      for (int e = 0; e < 3; ++e) {
        const int idx = L_.control(i, slot) + e;
        const double excess = std::abs(x[idx]) - limit_;
        if (excess <= 0) continue;
        const double r = limitWeight * excess, jac = limitWeight * (x[idx] > 0 ? 1.0 : -1.0);
        cost += r * r;
        if (withJacobians) g[idx] += jac * r, H.accumulateLower(idx, idx, jac * jac);
      }
  for (size_t rr = 0; rr < runs_.size(); ++rr) {
    if (plantUnknown_[rr] < 0) continue;
    const int idx = L_.plant(plantUnknown_[rr]);
    const double wk[3] = {plantScale_ * w_.plantPriorHorizontal, plantScale_ * w_.plantPriorVertical,
                          plantScale_ * w_.plantPriorHorizontal};
    for (int e = 0; e < 3; ++e) {
      const double r = wk[e] * (x[idx + e] - fixedPlant_[rr][e]);
      cost += r * r;
      if (withJacobians) g[idx + e] += wk[e] * r, H.accumulateLower(idx + e, idx + e, wk[e] * wk[e]);
    }
  }
  return cost;
}

double SplineProblem::evaluate(const Eigen::VectorXd& x, bool withJacobians) {
  double cost = 0;
  if (withJacobians) H.setZero(), g.setZero();
  for (int f = 1; f + 1 < n_; ++f) {
    cost += evaluateFrame(x, f, withJacobians);
    if (withJacobians) projectFrame(f);
  }
  cost += evaluateQuadratic(x, withJacobians);
  return 0.5 * cost;
}

bool SplineProblem::raiseUnmetLines(const Eigen::VectorXd& x, double tolerancePx) {
  const int lines = lines_;
  std::vector<double> sum(lines, 0.0);
  std::vector<int> count(lines, 0);
  for (int f = 1; f + 1 < n_; ++f) {
    const double* d = frameDelta(x, f);
    for (const Term& t : terms_[f]) {
      if (t.kind != Term::projectedJoint) continue;
      const double* blocks[kMaxBlocks + 1];
      int nb = 0;
      for (int slot : t.slots) blocks[nb++] = d + 3 * slot;
      double r[3];
      evaluateTerm(t, blocks, nb, r, nullptr);
      sum[t.line] += (r[0] * r[0] + r[1] * r[1]) / (t.weight * t.weight);
      count[t.line]++;
    }
  }
  std::vector<char> raise(lines, 0);
  bool any = false;
  for (int l = 0; l < lines; ++l)
    if (count[l] && std::sqrt(sum[l] / count[l]) > tolerancePx) raise[l] = 1, any = true;
  if (!any) return false;
  plantScale_ *= 2;
  for (int f = 1; f + 1 < n_; ++f)
    for (Term& t : terms_[f]) {
      const bool line = t.kind == Term::projectedJoint && raise[t.line], plant = t.kind == Term::movablePlant;
      if (!line && !plant) continue;
      t.weight *= 2;
      if (reference_ && line)
        t.cost.reset(ProjectedJointResidual::Create(t.chain, cam_, {t.target[0], t.target[1]}, t.weight));
      if (reference_ && plant) t.cost.reset(MovablePlantResidual::Create(t.chain, t.weight, t.target));
    }
  return true;
}

void SplineProblem::apply(Eigen::VectorXd& x, Clip& clip) {
  for (int i = 1; i + 1 < C_; ++i)
    for (int slot = 1; slot < L_.slotsPerFrame; ++slot)
      for (int e = 0; e < 3; ++e) {
        double& v = x[L_.control(i, slot) + e];
        v = std::clamp(v, -limit_, limit_);
      }
  for (int f = 1; f + 1 < n_; ++f) {
    const double* d = frameDelta(x, f);
    FrameDeltas fd(s_.jointCount());
    for (int e = 0; e < 3; ++e) fd.translation()[e] = d[e];
    for (int j : activeJoints_)
      for (int e = 0; e < 3; ++e) fd.rotation(j)[e] = d[3 * slotOf_[j] + e];
    applyFrameDeltas(clip, f, root_, active_, fd, counter_);
  }
}

// The damped normal equations' solution: the block band Cholesky, or (the
// reference path) Eigen's SimplicialLDLT on the pattern of the first normal
// matrix (its non-zeros and the diagonal), analysed once.
class StepSolver {
 public:
  explicit StepSolver(bool reference) : reference_(reference) {}
  bool solve(const BlockBandMatrix& H, const Eigen::VectorXd& g, double lambda, Eigen::VectorXd& step) {
    if (!reference_) {
      if (!band_.factor(H, lambda, 1e-9)) return false;
      step = band_.solve(-g);
      return true;
    }
    if (pattern_.empty()) pattern_ = H.lowerPattern();
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(pattern_.size());
    for (auto [r, c] : pattern_) {
      const double v = H.lower(r, c);
      trip.emplace_back(r, c, r == c ? v * (1 + lambda) + 1e-9 : v);
    }
    Eigen::SparseMatrix<double> A(H.size(), H.size());
    A.setFromTriplets(trip.begin(), trip.end());
    if (!analysed_) ldlt_.analyzePattern(A), analysed_ = true;
    ldlt_.factorize(A);
    if (ldlt_.info() != Eigen::Success) return false;
    step = ldlt_.solve(-g);
    return true;
  }
  size_t nonZeros() const { return pattern_.size(); }

 private:
  bool reference_;
  BlockBandCholesky band_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  bool analysed_ = false;
  std::vector<std::pair<int, int>> pattern_;
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point a) { return std::chrono::duration<double, std::milli>(Clock::now() - a).count(); }

// Step length (RefineOptions::splineStepLength): the cost along the step,
// f(a) ~ f(0) + a g.step + a^2 c with c from f(1), is least at
// a* = -g.step / 2c. Where the lines and the priors pull against each other
// the Gauss-Newton model misses curvature and the full step overshoots (gain
// ratios of 0.2-0.4 over many iterations); a* < 0.9 is tried (never below
// 0.1), and kept where it costs less. On return `trial` and `trialCost` are
// the point taken; true when shortened.
bool shortenStep(SplineProblem& p, const Eigen::VectorXd& x, double cost, const Eigen::VectorXd& step,
                 Eigen::VectorXd& trial, double& trialCost, TrajectorySolveReport& report) {
  const double slope = p.g.dot(step), c = trialCost - cost - slope;
  if (!(slope < 0) || !(c > 0)) return false;
  const double a = std::max(0.1, -slope / (2 * c));
  if (a >= 0.9) return false;
  Eigen::VectorXd shorter = x + a * step;
  auto tt = Clock::now();
  const double shorterCost = p.evaluate(shorter, false);
  report.trialMs += msSince(tt);
  if (!(shorterCost < trialCost)) return false;
  trial = std::move(shorter), trialCost = shorterCost;
  ++report.shortenedSteps;
  return true;
}

// Levenberg-Marquardt on the normal equations from x (p.H and p.g evaluated
// at x, cost the cost there), on until converged or out of iterations;
// Nielsen's damping update on the gain ratio. True when stopped by
// `cancelRequested` (RefineCall).
bool levenbergMarquardt(SplineProblem& p, StepSolver& solver, Eigen::VectorXd& x, double& cost, const RefineOptions& o,
                        const std::function<bool()>& cancelRequested, TrajectorySolveReport& report) {
  double lambda = 1e-4, nu = 2;
  for (int it = 0; it < o.splineMaxIterations; ++it) {
    if (cancelRequested && cancelRequested()) return true;  // refineSegment reports it
    ++report.iterations;
    bool accepted = false;
    for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
      ++report.attempts;
      auto tf = Clock::now();
      Eigen::VectorXd step;
      if (!solver.solve(p.H, p.g, lambda, step)) {
        lambda *= 10;
        continue;
      }
      report.factorMs += msSince(tf);
      Eigen::VectorXd trial = x + step;
      auto tt = Clock::now();
      double trialCost = p.evaluate(trial, false);
      report.trialMs += msSince(tt);
      // Gain ratio against the model decrease -(g.step + 0.5 step.H.step).
      Eigen::VectorXd Hs = p.H.multiply(step);
      const double predicted = -(p.g.dot(step) + 0.5 * step.dot(Hs));
      const double rho = predicted > 0 ? (cost - trialCost) / predicted : -1;
      if (o.splineStepLength) shortenStep(p, x, cost, step, trial, trialCost, report);
      if (trialCost < cost) {
        const double decrease = (cost - trialCost) / std::max(cost, 1e-12);
        x = trial;
        // Where only a shortened step went down hill (rho <= 0 for the full
        // step), damp more.
        lambda *= rho > 0 ? std::max(1.0 / 3, 1 - std::pow(2 * rho - 1, 3)) : 2.0;
        lambda = std::max(lambda, 1e-9);
        nu = 2;
        accepted = true;
        if (decrease < o.splineTolerance) return false;  // converged
        auto te = Clock::now();
        cost = p.evaluate(x, true);
        report.evaluateMs += msSince(te);
      } else {
        lambda *= nu;
        nu *= 2;
      }
    }
    if (!accepted) return false;
  }
  return false;
}

}  // namespace

TrajectorySolveReport solveContinuitySpline(Clip& clip, const Clip& timing, const JointRoles& roles,
                                            const std::vector<TrajectoryTarget>& targets, const FootContacts& contacts,
                                            const SketchCamera& camera, const RefineOptions& o,
                                            const std::function<bool()>& cancelRequested) {
  TrajectorySolveReport report;
  if (clip.frameCount < 3) return report;
  const auto tStart = Clock::now();
  SplineProblem p(clip, timing, roles, targets, contacts, camera, o);
  StepSolver solver(o.splineReferenceSolver);
  Eigen::VectorXd x = p.start();
  auto t0 = Clock::now();
  double cost = p.evaluate(x, true);
  report.evaluateMs += msSince(t0);
  const bool cancelled = levenbergMarquardt(p, solver, x, cost, o, cancelRequested, report);
  // A line the solve left farther than splineLineTolerancePx (RMS over the
  // frames between the ends) from the drawing gets twice the weight and the
  // solve goes on from where it stopped, up to splineLineRounds times: the
  // fixed weights balance smoothness against the lines for a typical drawing,
  // and where they leave one line visibly off (a body that must travel much
  // farther than the source's), the artist's line wins over smoothness. Not
  // over a planted foot: the plant terms and priors are raised alike, so a
  // line never gains on a plant it contradicts (the foot policy decided that).
  for (int round = 0; !cancelled && round < o.splineLineRounds && o.splineLineTolerancePx > 0 && !targets.empty();
       ++round) {
    if (!p.raiseUnmetLines(x, o.splineLineTolerancePx)) break;
    cost = p.evaluate(x, true);
    if (levenbergMarquardt(p, solver, x, cost, o, cancelRequested, report)) break;
  }
  report.unknowns = p.unknowns();
  report.plants = p.plants();
  report.nonZeros = solver.nonZeros();
  report.totalMs = msSince(tStart);
  // Clamp controls to the limits, then every frame's delta from the spline.
  p.apply(x, clip);
  return report;
}

}  // namespace ms::refine_detail
