#include "refine/posture.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "motion/forward_kinematics.h"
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

// An elbow or knee bends to the side it bends in the source, never through
// straight to the other side (a hinge). In the upper bone's frame the upper
// bone is the middle joint's offset a and the lower bone R exp(delta) b (b
// the end joint's offset, R the middle joint's source rotation), so the bend
// normal n = a x R exp(delta) b depends on the middle joint's delta alone.
//   r = w * max(0, -(n . n0) / (|a| |b|))   [1 residual; n0 the source's unit normal]
// (n . n0 / (|a| |b|) is the sine of the bend where the normals agree.)
struct HingeSideResidual {
  double a[3], b[3], R[4], n0[3];
  double weight;
  template <typename T>
  bool operator()(const T* d, T* r) const {
    T e[4], q[4], Rq[4] = {T(R[0]), T(R[1]), T(R[2]), T(R[3])};
    ceres::AngleAxisToQuaternion(d, e);
    ceres::QuaternionProduct(Rq, e, q);
    T bt[3] = {T(b[0]), T(b[1]), T(b[2])}, l[3];
    ceres::UnitQuaternionRotatePoint(q, bt, l);
    T n[3] = {T(a[1]) * l[2] - T(a[2]) * l[1], T(a[2]) * l[0] - T(a[0]) * l[2], T(a[0]) * l[1] - T(a[1]) * l[0]};
    const double scale =
        std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    T side = (n[0] * T(n0[0]) + n[1] * T(n0[1]) + n[2] * T(n0[2])) / T(scale);
    r[0] = side < T(0) ? -T(weight) * side : T(0);
    return true;
  }
};

// The hinge residual of joint `mid` (child `end`) at `frame`, or nullptr
// when the source bends it by less than minBendDegrees (no side to keep).
ceres::CostFunction* hingeSideCost(const Clip& clip, int frame, int mid, int end, double weight,
                                   double minBendDegrees) {
  HingeSideResidual h;
  Vec3 a = clip.translation(frame, mid), b = clip.translation(frame, end);
  Quat R = clip.rotation(frame, mid);
  Vec3 l = rotate(R, b), n = cross(a, l);
  const double la = length(a), lb = length(b);
  if (!(la > 1e-9 && lb > 1e-9) || length(n) < la * lb * std::sin(minBendDegrees * M_PI / 180)) return nullptr;
  n = n * (1.0 / length(n));
  h = {{a.x, a.y, a.z}, {b.x, b.y, b.z}, {R.w, R.x, R.y, R.z}, {n.x, n.y, n.z}, weight};
  return new ceres::AutoDiffCostFunction<HingeSideResidual, 1, 3>(new HingeSideResidual(h));
}

// The terms of Delta_posture (and the joint term) of every sketched joint on
// one chain, evaluated together: the same residuals as
// ProjectedJointResidual, BoneAngleResidual and LimbRatioResidual
// (refine/detail/cost_functors.h) from one forward kinematics of the chain.
// A chain runs to its deepest sketched joint (a wrist, toe, head) and holds
// the terms of the sketched joints on it that no deeper chain took.
//   per position term:  wj (Pi(P_link) - s)                          [2, px]
//   per angle term:     wa atan2(u x v, u . v), u = Pi(P_child) - Pi(P_parent)   [1, rad]
//   per ratio term:     wr (S1 / S2 - 1)                             [1]
// Unused residuals (up to kResiduals) are 0.
struct ChainTermsResidual {
  static constexpr int kResiduals = 24;
  struct Position {
    int link;
    double target[2];
    double weight;
  };
  struct Angle {
    int parent, child;
    double dir[2];
    double weight;
  };
  struct Ratio {
    int proximal, middle, distal;
    double ratio, weight;
  };
  Chain chain;
  CameraParams camera;
  std::vector<Position> positions;
  std::vector<Angle> angles;
  std::vector<Ratio> ratios;
  int residualCount() const { return 2 * int(positions.size()) + int(angles.size()) + int(ratios.size()); }
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    std::array<T, 2 * kMaxChainLinks> c;
    for (size_t i = 0; i < chain.links.size(); ++i) camera.project(&P[3 * i], &c[2 * i]);
    int k = 0;
    for (const Position& t : positions) {
      r[k++] = T(t.weight) * (c[2 * t.link] - T(t.target[0]));
      r[k++] = T(t.weight) * (c[2 * t.link + 1] - T(t.target[1]));
    }
    for (const Angle& t : angles) {
      T ux = c[2 * t.child] - c[2 * t.parent], uy = c[2 * t.child + 1] - c[2 * t.parent + 1];
      T cr = ux * T(t.dir[1]) - uy * T(t.dir[0]);
      T dt = ux * T(t.dir[0]) + uy * T(t.dir[1]);
      r[k++] = T(t.weight) * atan2(cr, dt);
    }
    for (const Ratio& t : ratios) {
      const T* w = &c[2 * t.distal];
      const T* e = &c[2 * t.middle];
      const T* sp = &c[2 * t.proximal];
      T distal = sqrt((w[0] - e[0]) * (w[0] - e[0]) + (w[1] - e[1]) * (w[1] - e[1]) + T(1e-9));
      T proximal = sqrt((sp[0] - e[0]) * (sp[0] - e[0]) + (sp[1] - e[1]) * (sp[1] - e[1]) + T(1e-9));
      r[k++] = T(t.weight) * (distal / proximal / T(t.ratio) - T(1));
    }
    for (; k < kResiduals; ++k) r[k] = T(0);
    return true;
  }
};

// sign(e) max(0, |e| - t): zero inside the tolerance, linear beyond it.
template <typename T>
T deadZone(T e, double t) {
  if (e > T(t)) return e - T(t);
  if (e < T(-t)) return e + T(t);
  return T(0) * e;
}

// A posture bone read in the drawing's own proportions (FigureReading::
// Proportions): the projected bone u = Pi(child) - Pi(parent) against the
// drawn direction v and foreshortening f (drawn length over the T-pose's,
// capped at 1), each beyond its tolerance only:
//   r0 = wd * deadZone(atan2(u x v, u . v), td)              [rad]
//   r1 = wf * deadZone(|u| / (s L) - f, tf)                  [1]
// with s L the bone's full length on the canvas (scale x 3D length).
struct DrawnBoneResidual {
  static constexpr int kResiduals = 2;
  Chain chain;  // to the child joint; the parent is chain.links[parentLink]
  int parentLink = 0;
  CameraParams camera;
  double dir[2] = {0, 0};
  double foreshortening = 1, fullPx = 1;
  double angleTolerance = 0, foreshorteningTolerance = 0;
  double directionWeight = 0, foreshorteningWeight = 0;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    T u[2];
    projectedBone(chain, parentLink, camera, p, u);
    const T ux = u[0], uy = u[1];
    const T cr = ux * T(dir[1]) - uy * T(dir[0]), dt = ux * T(dir[0]) + uy * T(dir[1]);
    r[0] = T(directionWeight) * deadZone(atan2(cr, dt), angleTolerance);
    const T len = sqrt(ux * ux + uy * uy + T(1e-9));
    r[1] = T(foreshorteningWeight) * deadZone(len / T(fullPx) - T(foreshortening), foreshorteningTolerance);
    return true;
  }
};

// The body keeps its height: r = w dt.y   [1, cm] on the translation delta.
struct RootHeightResidual {
  double weight = 0;
  template <typename T>
  bool operator()(const T* dt, T* r) const {
    r[0] = T(weight) * dt[1];
    return true;
  }
};

// A joint never goes below the floor: r = w max(0, floor - y)   [1, cm]
struct BelowFloorResidual {
  static constexpr int kResiduals = 1;
  Chain chain;
  double floor = 0, weight = 0;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::array<T, 3 * kMaxChainLinks> P;
    chainPositions(chain, p, P.data());
    const T y = P[3 * (chain.links.size() - 1) + 1];
    r[0] = y < T(floor) ? T(weight) * (T(floor) - y) : T(0) * y;
    return true;
  }
};

// The Proportions reading's terms: a DrawnBoneResidual per drawn bone
// whose parent joint lies on the child's chain, the root across the view,
// and every mapped joint above the floor. Returns the blocks added.
int addDrawnFigureTerms(ceres::Problem& problem, FrameDeltas& d, const Clip& clip, int frame, const JointRoles& roles,
                        const Figure& fig, const PostureDrawing& drawing, const SketchCamera& camera,
                        const PostureOptions& o, const std::vector<char>& active) {
  const Skeleton& s = *clip.skeleton;
  const int root = roles[SketchJoint::root];
  const CameraParams cam = CameraParams::from(camera);
  const std::vector<Vec3> P = framePositions(clip, frame);
  int added = 0;
  // The 15 stick-figure bones: a frontal T-pose shows no foot's length (the toes point at the viewer).
  for (int k = 0; k < 15; ++k) {
    auto [a, b] = sketchBones()[k];
    if (!roles.has(a) || !roles.has(b) || !isDescendantOrSelf(s, roles[b], root)) continue;
    const std::optional<DrawnBone> drawn = readDrawnBone(fig, *drawing.tpose, a, b);
    if (!drawn) continue;
    Chain c = buildChain(clip, frame, root, roles[b], active);
    const int parentLink = c.find(roles[a]);
    if (parentLink < 0 || parentLink + 1 == int(c.links.size())) continue;
    const double full = camera.scale * length(P[roles[b]] - P[roles[a]]);
    if (!(full > 1e-6)) continue;
    const BoneTolerance tol = boneTolerance(*drawn, drawing.imprecision);
    DrawnBoneResidual r;
    r.parentLink = parentLink, r.camera = cam;
    r.dir[0] = drawn->direction.x, r.dir[1] = drawn->direction.y;
    r.foreshortening = std::min(drawn->foreshortening, 1.0), r.fullPx = full;
    r.angleTolerance = tol.angleRad, r.foreshorteningTolerance = tol.foreshortening;
    // A bone drawn nearly end-on has no reliable direction.
    r.directionWeight = o.drawnDirection * std::min(1.0, drawn->foreshortening / 0.3);
    r.foreshorteningWeight = o.drawnForeshortening;
    const int blocks = chainBlockCount(c);
    auto params = chainBlocks(d, c);
    r.chain = std::move(c);
    problem.AddResidualBlock(makeChainCost(std::move(r), blocks), nullptr, params);
    ++added;
  }
  if (fig.has(SketchJoint::root) && o.joint > 0) {
    Chain c = buildChain(clip, frame, root, root, active);
    auto params = chainBlocks(d, c);
    // Where the root stands on the canvas; the body's height is held by
    // RootHeightResidual and the feet, so a root drawn higher or lower is met
    // by moving in depth, or left.
    problem.AddResidualBlock(ProjectedJointResidual::Create(std::move(c), cam, fig.at(SketchJoint::root), o.joint),
                             nullptr, params);
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RootHeightResidual, 1, 3>(new RootHeightResidual{o.bodyHeight}), nullptr,
        d.translation());
    ++added;
  }
  if (std::isfinite(drawing.floorHeight) && o.belowFloor > 0 && added > 0)
    for (int k = 0; k < kSketchJointCount; ++k) {
      const SketchJoint sj = SketchJoint(k);
      if (!roles.has(sj) || sj == SketchJoint::root || !isDescendantOrSelf(s, roles[sj], root)) continue;
      Chain c = buildChain(clip, frame, root, roles[sj], active);
      const int blocks = chainBlockCount(c);
      auto params = chainBlocks(d, c);
      problem.AddResidualBlock(
          makeChainCost(BelowFloorResidual{std::move(c), drawing.floorHeight, o.belowFloor}, blocks), nullptr, params);
    }
  return added;
}

// The frame being adjusted and its figure.
struct PostureFrame {
  const Clip& clip;
  int frame;
  const JointRoles& roles;
  const Figure& fig;
  const Skeleton& s;
  int root;
  bool present(SketchJoint j) const { return roles.has(j) && fig.has(j) && isDescendantOrSelf(s, roles[j], root); }
};

// The Positions and Paper readings' terms: each sketched joint's position,
// each bone's angle (w1, w2) and each limb's ratio (w3); with
// PostureOptions::fusedChains those on one chain share one block.
class PositionReadingTerms {
 public:
  PositionReadingTerms(const PostureFrame& pf, const std::vector<char>& active, const CameraParams& cam)
      : pf_(pf),
        active_(active),
        cam_(cam),
        hostOf_(kSketchJointCount, -1),
        fused_(kSketchJointCount),
        used_(kSketchJointCount, 0) {
    // A sketched joint's host: its deepest sketched descendant-or-self
    // (depth = ancestors), whose chain passes through it.
    const Skeleton& s = pf.s;
    auto depth = [&](int j) {
      int n = 0;
      for (int a = j; a >= 0; a = s.joints[a].parent) ++n;
      return n;
    };
    for (int k = 0; k < kSketchJointCount; ++k) {
      if (!pf.present(SketchJoint(k))) continue;
      for (int h = 0; h < kSketchJointCount; ++h)
        if (pf.present(SketchJoint(h)) && isDescendantOrSelf(s, pf.roles[SketchJoint(h)], pf.roles[SketchJoint(k)]) &&
            (hostOf_[k] < 0 || depth(pf.roles[SketchJoint(h)]) > depth(pf.roles[SketchJoint(hostOf_[k])])))
          hostOf_[k] = h;
    }
  }
  void add(ceres::Problem& problem, FrameDeltas& d, const PostureOptions& o) {
    addPositions(problem, d, o);
    addAngles(problem, d, o);
    addRatios(problem, d, o);
    for (int k = 0; k < kSketchJointCount; ++k) {
      if (!used_[k] || fused_[k].residualCount() == 0) continue;
      const int blocks = chainBlockCount(fused_[k].chain);
      auto params = chainBlocks(d, fused_[k].chain);
      problem.AddResidualBlock(makeChainCost(std::move(fused_[k]), blocks), nullptr, params);
    }
  }

 private:
  Chain chainTo(SketchJoint sj) const { return buildChain(pf_.clip, pf_.frame, pf_.root, pf_.roles[sj], active_); }
  // The chain holding joint sj's terms (nullptr when it is full).
  ChainTermsResidual* hostFor(SketchJoint sj, int extraResiduals) {
    const int h = hostOf_[int(sj)];
    if (h < 0) return nullptr;
    ChainTermsResidual& f = fused_[h];
    if (!used_[h]) {
      used_[h] = 1;
      f.chain = chainTo(SketchJoint(h));
      f.camera = cam_;
    }
    if (f.residualCount() + extraResiduals > ChainTermsResidual::kResiduals) return nullptr;
    return &f;
  }
  void addPositions(ceres::Problem& problem, FrameDeltas& d, const PostureOptions& o) {
    for (int k = 0; k < kSketchJointCount; ++k) {
      SketchJoint sj = SketchJoint(k);
      if (!pf_.present(sj) || o.joint <= 0) continue;
      if (ChainTermsResidual* f = o.fusedChains ? hostFor(sj, 2) : nullptr) {
        const int link = f->chain.find(pf_.roles[sj]);
        if (link >= 0) {
          f->positions.push_back({link, {pf_.fig.at(sj).x, pf_.fig.at(sj).y}, o.joint});
          continue;
        }
      }
      Chain c = chainTo(sj);
      auto blocks = chainBlocks(d, c);
      problem.AddResidualBlock(ProjectedJointResidual::Create(std::move(c), cam_, pf_.fig.at(sj), o.joint), nullptr,
                               blocks);
    }
  }
  // Every sketch bone whose parent joint is on the child's chain.
  void addAngles(ceres::Problem& problem, FrameDeltas& d, const PostureOptions& o) {
    for (auto [a, b] : sketchBones()) {
      if (!pf_.present(a) || !pf_.present(b)) continue;
      Vec2 dir = pf_.fig.at(b) - pf_.fig.at(a);
      if (length(dir) < 1.0) continue;  // a bone drawn end-on has no angle
      Chain c = chainTo(b);
      int parentLink = c.find(pf_.roles[a]);
      if (parentLink < 0 || parentLink + 1 == int(c.links.size())) continue;
      double w = isDistalBone(b) ? o.angleDistal : o.angleProximal;
      if (ChainTermsResidual* f = o.fusedChains ? hostFor(b, 1) : nullptr) {
        const int parent = f->chain.find(pf_.roles[a]), child = f->chain.find(pf_.roles[b]);
        if (parent >= 0 && child > parent) {
          f->angles.push_back({parent, child, {dir.x, dir.y}, w});
          continue;
        }
      }
      auto blocks = chainBlocks(d, c);
      problem.AddResidualBlock(BoneAngleResidual::Create(std::move(c), parentLink, cam_, dir, w), nullptr, blocks);
    }
  }
  void addRatios(ceres::Problem& problem, FrameDeltas& d, const PostureOptions& o) {
    const SketchJoint limbs[4][3] = {{SketchJoint::l_shoulder, SketchJoint::l_elbow, SketchJoint::l_wrist},
                                     {SketchJoint::r_shoulder, SketchJoint::r_elbow, SketchJoint::r_wrist},
                                     {SketchJoint::l_hip, SketchJoint::l_knee, SketchJoint::l_ankle},
                                     {SketchJoint::r_hip, SketchJoint::r_knee, SketchJoint::r_ankle}};
    const JointRoles& roles = pf_.roles;
    for (const auto& limb : limbs) {
      if (!pf_.present(limb[0]) || !pf_.present(limb[1]) || !pf_.present(limb[2]) || o.ratio <= 0) continue;
      double proximal = length(pf_.fig.at(limb[0]) - pf_.fig.at(limb[1]));
      double distal = length(pf_.fig.at(limb[2]) - pf_.fig.at(limb[1]));
      if (proximal < 1.0 || distal < 1.0) continue;
      Chain c = chainTo(limb[2]);
      int sl = c.find(roles[limb[0]]), el = c.find(roles[limb[1]]);
      if (sl < 0 || el < 0) continue;
      if (ChainTermsResidual* f = o.fusedChains ? hostFor(limb[2], 1) : nullptr) {
        const int hs = f->chain.find(roles[limb[0]]), he = f->chain.find(roles[limb[1]]),
                  hw = f->chain.find(roles[limb[2]]);
        if (hs >= 0 && he >= 0 && hw >= 0) {
          f->ratios.push_back({hs, he, hw, distal / proximal, o.ratio});
          continue;
        }
      }
      auto blocks = chainBlocks(d, c);
      problem.AddResidualBlock(LimbRatioResidual::Create(std::move(c), sl, el, cam_, distal / proximal, o.ratio),
                               nullptr, blocks);
    }
  }

  const PostureFrame& pf_;
  const std::vector<char>& active_;
  const CameraParams cam_;
  std::vector<int> hostOf_;
  std::vector<ChainTermsResidual> fused_;
  std::vector<char> used_;
};

// Held feet (only when the figure moves their chain).
void addFootHolds(ceres::Problem& problem, FrameDeltas& d, const PostureFrame& pf, const std::vector<char>& active,
                  const std::vector<FootHold>& holds, double weight) {
  if (problem.NumResidualBlocks() == 0 || weight <= 0) return;
  for (const FootHold& hold : holds) {
    if (hold.joint < 0 || !isDescendantOrSelf(pf.s, hold.joint, pf.root)) continue;
    Chain c = buildChain(pf.clip, pf.frame, pf.root, hold.joint, active);
    auto blocks = chainBlocks(d, c);
    problem.AddResidualBlock(FootHeightResidual::Create(std::move(c), hold.height, weight), nullptr, blocks);
  }
}

// The Proportions reading's prior on joint j's rotation change: a turn of
// theta at j turns every stick-figure bone below it by theta, so the pose
// changes by sqrt(n) theta over its n bones (at least 1).
double drawnPriorWeight(const PostureFrame& pf, int j, const PostureOptions& o) {
  int n = 0;
  for (auto [a, b] : sketchBones())
    if (pf.roles.has(b) && pf.roles[b] != j && isDescendantOrSelf(pf.s, pf.roles[b], j)) ++n;
  return o.drawnPrior * std::sqrt(double(std::max(n, 1)));
}

// Priors and joint limits: a box of `limit` per axis around the source
// rotation; and elbows and knees keep the side they bend to
// (HingeSideResidual).
void addPriorsAndLimits(ceres::Problem& problem, FrameDeltas& d, const PostureFrame& pf,
                        const std::vector<char>& active, const PostureOptions& o, double limit, bool byProportions) {
  problem.AddResidualBlock(DeltaPriorResidual::Create(o.rootShift), nullptr, d.translation());
  for (int j = 0; j < pf.s.jointCount(); ++j) {
    if (!active[j]) continue;
    problem.AddResidualBlock(DeltaPriorResidual::Create(byProportions ? drawnPriorWeight(pf, j, o) : o.prior), nullptr,
                             d.rotation(j));
    for (int k = 0; k < 3; ++k) {
      problem.SetParameterLowerBound(d.rotation(j), k, -limit);
      problem.SetParameterUpperBound(d.rotation(j), k, limit);
    }
  }
  if (o.hingeSide <= 0) return;
  const SketchJoint hinges[4][2] = {{SketchJoint::l_elbow, SketchJoint::l_wrist},
                                    {SketchJoint::r_elbow, SketchJoint::r_wrist},
                                    {SketchJoint::l_knee, SketchJoint::l_ankle},
                                    {SketchJoint::r_knee, SketchJoint::r_ankle}};
  for (const auto& h : hinges) {
    if (!pf.roles.has(h[0]) || !pf.roles.has(h[1])) continue;
    const int mid = pf.roles[h[0]], end = pf.roles[h[1]];
    if (!active[mid] || pf.s.joints[end].parent != mid) continue;
    if (ceres::CostFunction* cost = hingeSideCost(pf.clip, pf.frame, mid, end, o.hingeSide, o.hingeMinBendDegrees))
      problem.AddResidualBlock(cost, nullptr, d.rotation(mid));
  }
}

// The solve, then adaptive limits: while the figure is not reached and some
// rotation sits on its bound, widen exactly those axes (by
// adaptiveLimitStepDegrees, up to adaptiveLimitMaxDegrees) and solve on from
// where the last solve stopped. Joints the figure does not press keep the
// box of `limit`. `reached` reads the deltas as they are.
void solveWithAdaptiveLimits(ceres::Problem& problem, FrameDeltas& d, const PostureFrame& pf,
                             const std::vector<char>& active, const PostureOptions& o, double limit,
                             const std::function<bool()>& reached, PostureReport& report) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  so.max_num_iterations = o.maxIterations;
  so.function_tolerance = o.functionTolerance;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  report.iterations = int(summary.iterations.size());
  const double widest = std::max(limit, o.adaptiveLimitMaxDegrees * M_PI / 180.0);
  const double step = o.adaptiveLimitStepDegrees * M_PI / 180.0;
  std::vector<double> bound(3 * size_t(pf.s.jointCount()), limit);  // per joint and axis, rad
  for (int round = 0; round < o.adaptiveLimitRounds && widest > limit && step > 0; ++round) {
    if (reached()) break;
    int widened = 0;
    for (int j = 0; j < pf.s.jointCount(); ++j) {
      if (!active[j]) continue;
      double* r = d.rotation(j);
      for (int k = 0; k < 3; ++k) {
        double& b = bound[3 * size_t(j) + k];
        if (std::abs(r[k]) < b - 1e-6 || b >= widest) continue;
        b = std::min(b + step, widest);
        problem.SetParameterLowerBound(r, k, -b);
        problem.SetParameterUpperBound(r, k, b);
        ++widened;
      }
    }
    if (widened == 0) break;
    ceres::Solve(so, &problem, &summary);
    report.iterations += int(summary.iterations.size());
    ++report.limitRounds;
  }
  for (int j = 0; j < pf.s.jointCount(); ++j)
    for (int k = 0; k < 3; ++k)
      report.widestLimitDegrees =
          std::max(report.widestLimitDegrees, active[j] ? bound[3 * size_t(j) + k] * 180 / M_PI : 0.0);
  report.residualBlocks = problem.NumResidualBlocks();
  report.lastSolveMs = 1e3 * summary.total_time_in_seconds;
}

}  // namespace

PostureReport adjustPosture(Clip& clip, int frame, const JointRoles& roles, const Figure& fig,
                            const SketchCamera& camera, const PostureOptions& o) {
  return adjustPosture(clip, frame, roles, fig, camera, o, {});
}

const char* figureReadingName(FigureReading r) {
  switch (r) {
    case FigureReading::Positions:
      return "positions";
    case FigureReading::Paper:
      return "paper";
    case FigureReading::Proportions:
      break;
  }
  return "proportions";
}

std::optional<FigureReading> figureReadingFromName(const std::string& name) {
  for (FigureReading r : {FigureReading::Proportions, FigureReading::Positions, FigureReading::Paper})
    if (name == figureReadingName(r)) return r;
  return std::nullopt;
}

PostureReport adjustPosture(Clip& clip, int frame, const JointRoles& roles, const Figure& fig,
                            const SketchCamera& camera, const PostureOptions& o, const std::vector<FootHold>& holds) {
  return adjustPosture(clip, frame, roles, fig, camera, o, holds, PostureDrawing{});
}

PostureReport adjustPosture(Clip& clip, int frame, const JointRoles& roles, const Figure& fig,
                            const SketchCamera& camera, const PostureOptions& options,
                            const std::vector<FootHold>& holds, const PostureDrawing& drawing) {
  const bool byProportions = options.reading == FigureReading::Proportions && drawing.tpose;
  PostureOptions o = options;
  if (o.reading == FigureReading::Paper) o.joint = 0;  // the paper's Delta_posture alone
  PostureReport report;
  report.errorBeforePx = figureErrorPx(clip, frame, roles, fig, camera);
  const Skeleton& s = *clip.skeleton;
  const int root = roles[SketchJoint::root];
  const PostureFrame pf{clip, frame, roles, fig, s, root};

  // Unknowns: the rotations of every joint above a sketched one.
  std::vector<char> active(s.jointCount(), 0);
  for (int k = 0; k < kSketchJointCount; ++k)
    if (pf.present(SketchJoint(k))) markAncestors(s, root, roles[SketchJoint(k)], active);

  FrameDeltas d(s.jointCount());
  ceres::Problem problem;
  if (byProportions)
    addDrawnFigureTerms(problem, d, clip, frame, roles, fig, drawing, camera, o, active);
  else
    PositionReadingTerms(pf, active, CameraParams::from(camera)).add(problem, d, o);
  addFootHolds(problem, d, pf, active, holds, byProportions ? o.drawnFootHold : o.footHeight);
  if (problem.NumResidualBlocks() == 0) {
    report.errorAfterPx = report.errorBeforePx;
    return report;
  }
  const double limit = o.jointLimitDegrees * M_PI / 180.0;
  addPriorsAndLimits(problem, d, pf, active, o, limit, byProportions);

  // The adjusted frame alone, as the solve has it now (reads only `frame`:
  // the other end may be adjusted on another thread).
  auto trialFrame = [&] {
    Clip trial;
    trial.skeleton = clip.skeleton;
    trial.frameCount = 1;
    const size_t J = size_t(clip.jointCount());
    trial.translations.assign(clip.translations.begin() + frame * J, clip.translations.begin() + (frame + 1) * J);
    trial.rotations.assign(clip.rotations.begin() + frame * J, clip.rotations.begin() + (frame + 1) * J);
    applyFrameDeltas(trial, 0, root, active, d);
    return trial;
  };
  // The figure is reached when its joints are within adaptiveLimitAbovePx,
  // or under the Proportions reading when every drawn bone is within its tolerance.
  auto reached = [&] {
    const Clip trial = trialFrame();
    if (byProportions)
      return figureAgreement(trial, 0, roles, fig, *drawing.tpose, camera, drawing.imprecision).unmet.empty();
    return figureErrorPx(trial, 0, roles, fig, camera) <= o.adaptiveLimitAbovePx;
  };
  solveWithAdaptiveLimits(problem, d, pf, active, o, limit, reached, report);
  applyFrameDeltas(clip, frame, root, active, d);
  report.errorAfterPx = figureErrorPx(clip, frame, roles, fig, camera);
  return report;
}

}  // namespace ms
