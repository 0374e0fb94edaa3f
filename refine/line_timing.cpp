#include "refine/line_timing.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>

#include "motion/forward_kinematics.h"
#include "refine/foot_contact.h"
#include "refine/trajectory.h"

namespace ms {

const char* lineTimingName(LineTiming t) { return t == LineTiming::ArcFraction ? "arc-fraction" : "minimum-jerk"; }

namespace {

// A polyline parameterised by arc length s in [0, L] (px): its point and
// unit tangent (the segment's; at a vertex, the following segment's).
struct ArcLine {
  std::vector<Vec2> points;
  std::vector<double> s;  // cumulative arc length at each vertex

  explicit ArcLine(const std::vector<Vec2>& line) {
    for (const Vec2& p : line)
      if (points.empty() || length(p - points.back()) > 1e-9) points.push_back(p);
    s.assign(points.size(), 0.0);
    for (size_t i = 1; i < points.size(); ++i) s[i] = s[i - 1] + length(points[i] - points[i - 1]);
  }
  double total() const { return s.empty() ? 0.0 : s.back(); }
  // Point and tangent at arc length x (clamped to the line).
  void at(double x, Vec2& point, Vec2& tangent) const {
    if (points.size() < 2) {
      point = points.empty() ? Vec2{} : points.front(), tangent = {};
      return;
    }
    x = std::clamp(x, 0.0, total());
    size_t i = size_t(std::upper_bound(s.begin(), s.end(), x) - s.begin());
    i = std::clamp<size_t>(i, 1, points.size() - 1);
    const double span = s[i] - s[i - 1];
    tangent = (points[i] - points[i - 1]) * (1.0 / span);
    point = points[i - 1] + tangent * (x - s[i - 1]);
  }
};

// Third difference of the target over frames f..f+3: sum_k c_k gamma(s_k),
// c = (-1, 3, -3, 1), px / frame^3; d/ds_k = c_k gamma'(s_k).
class JerkResidual : public ceres::SizedCostFunction<2, 1, 1, 1, 1> {
 public:
  explicit JerkResidual(const ArcLine* line) : line_(line) {}
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    static constexpr double c[4] = {-1, 3, -3, 1};
    r[0] = r[1] = 0;
    for (int k = 0; k < 4; ++k) {
      Vec2 p, t;
      line_->at(x[k][0], p, t);
      r[0] += c[k] * p.x, r[1] += c[k] * p.y;
      if (J && J[k]) J[k][0] = c[k] * t.x, J[k][1] = c[k] * t.y;
    }
    return true;
  }

 private:
  const ArcLine* line_;
};

// w (s - target), px.
class PaceResidual : public ceres::SizedCostFunction<1, 1> {
 public:
  PaceResidual(double target, double weight) : target_(target), weight_(weight) {}
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    r[0] = weight_ * (x[0][0] - target_);
    if (J && J[0]) J[0][0] = weight_;
    return true;
  }

 private:
  double target_, weight_;
};

// w min(0, s_next - s): the target never runs back along the line.
class MonotoneResidual : public ceres::SizedCostFunction<1, 1, 1> {
 public:
  explicit MonotoneResidual(double weight) : weight_(weight) {}
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    const double d = x[1][0] - x[0][0];
    r[0] = d < 0 ? weight_ * d : 0.0;
    if (J) {
      if (J[0]) J[0][0] = d < 0 ? -weight_ : 0.0;
      if (J[1]) J[1][0] = d < 0 ? weight_ : 0.0;
    }
    return true;
  }

 private:
  double weight_;
};

// The projected path of `joint` and where it holds still (see line_timing.h).
void pathAndStill(const Clip& timing, const JointRoles& roles, int joint, const SketchCamera& camera,
                  const LineTimingOptions& o, std::vector<Vec2>& path, std::vector<char>& still) {
  const int n = timing.frameCount;
  std::vector<Vec3> P(n);
  for (int f = 0; f < n; ++f) P[f] = framePositions(timing, f)[joint];
  path.assign(n, Vec2{});
  still.assign(n, 0);
  for (int f = 0; f < n; ++f) {
    path[f] = camera.project(P[f]);
    still[f] = 0.5 * length(P[std::min(f + 1, n - 1)] - P[std::max(f - 1, 0)]) < o.holdSpeed;
  }
  // A foot's ankle and toe: the frames where the source plants either.
  for (auto [ankle, toe] :
       {std::pair{SketchJoint::l_ankle, SketchJoint::l_toe}, std::pair{SketchJoint::r_ankle, SketchJoint::r_toe}}) {
    const bool isAnkle = roles.has(ankle) && roles[ankle] == joint, isToe = roles.has(toe) && roles[toe] == joint;
    if (!isAnkle && !isToe) continue;
    const FootContacts contacts = detectFootContacts(timing, roles);
    for (size_t k = 0; k < contacts.joints.size(); ++k) {
      const int j = contacts.joints[k];
      if ((roles.has(ankle) && j == roles[ankle]) || (roles.has(toe) && j == roles[toe]))
        for (int f = 0; f < n; ++f) still[f] = still[f] || contacts.planted[k][f];
    }
  }
}

}  // namespace

// The last few minimum-jerk timings and their inputs, compared in full
// (the answer is a pure function of them).
struct LineTimingMemo::Impl {
  static constexpr size_t kEntries = 16;
  struct Entry {
    std::vector<Vec2> path, drawn;
    LineTimingOptions options;
    std::vector<char> still;
    std::vector<double> kept, out;
  };
  static bool samePoints(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
    return true;
  }
  // Bit for bit, so that NaN (not kept) equals NaN.
  static bool sameValues(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  }
  static bool same(const Entry& e, const std::vector<Vec2>& path, const std::vector<Vec2>& drawn,
                   const LineTimingOptions& o, const std::vector<char>& still, const std::vector<double>& kept) {
    return e.options.mode == o.mode && e.options.sourcePace == o.sourcePace && e.options.holdSpeed == o.holdSpeed &&
           e.options.maxIterations == o.maxIterations && e.still == still && sameValues(e.kept, kept) &&
           samePoints(e.path, path) && samePoints(e.drawn, drawn);
  }
  std::mutex mutex;
  std::deque<Entry> entries;
};

LineTimingMemo::LineTimingMemo() : impl_(std::make_unique<Impl>()) {}
LineTimingMemo::~LineTimingMemo() = default;

bool LineTimingMemo::find(const std::vector<Vec2>& path, const std::vector<Vec2>& drawn, const LineTimingOptions& o,
                          const std::vector<char>& still, const std::vector<double>& kept,
                          std::vector<double>& out) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (const Impl::Entry& e : impl_->entries)
    if (Impl::same(e, path, drawn, o, still, kept)) {
      out = e.out;
      return true;
    }
  return false;
}

void LineTimingMemo::add(const std::vector<Vec2>& path, const std::vector<Vec2>& drawn, const LineTimingOptions& o,
                         const std::vector<char>& still, const std::vector<double>& kept,
                         const std::vector<double>& out) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->entries.size() >= Impl::kEntries) impl_->entries.pop_front();
  LineTimingOptions stored = o;
  stored.memo = nullptr;
  impl_->entries.push_back({path, drawn, stored, still, kept, out});
}

LineTime measuredFrom(const LineTime& t, bool fromLast, double lineLength) {
  if (t.fromLast == fromLast) return t;
  LineTime out{t.arc, fromLast};
  for (double& a : out.arc) a = lineLength - a;
  return out;
}

std::vector<double> timeDrawnLineArcs(const std::vector<Vec2>& sourcePath, const std::vector<Vec2>& orientedDrawn,
                                      const LineTimingOptions& o, const std::vector<char>& still,
                                      const std::vector<double>& kept) {
  const int n = int(sourcePath.size());
  const ArcLine line(orientedDrawn);
  const double L = line.total();
  const std::vector<double> u = arcFractions(sourcePath);
  // Each frame's starting place and the prior's: the source's pace (its arc
  // fraction) across the whole line, or with kept frames across each part
  // between two of them.
  std::vector<double> s(n);
  std::vector<char> held(n, 0);  // kept frames
  for (int f = 0; f < n; ++f) s[f] = u[f] * L;
  if (int(kept.size()) == n && n >= 2) {
    for (int f = 1; f + 1 < n; ++f)
      if (std::isfinite(kept[f])) s[f] = std::clamp(kept[f], 0.0, L), held[f] = 1;
    s.front() = 0, s.back() = L;
    for (int prev = 0, f = 1; f < n; ++f) {
      if (!held[f] && f + 1 < n) continue;
      const double u0 = u[prev], u1 = u[f], s0 = s[prev], s1 = s[f];
      for (int g = prev + 1; g < f; ++g) {
        const double w = u1 - u0 > 1e-12 ? (u[g] - u0) / (u1 - u0) : double(g - prev) / double(f - prev);
        s[g] = s0 + w * (s1 - s0);
      }
      prev = f;
    }
  }
  s.front() = 0, s.back() = L;
  if (o.mode == LineTiming::ArcFraction || n < 5 || L <= 1e-6) return s;

  std::vector<double> out;
  if (o.memo && o.memo->find(sourcePath, orientedDrawn, o, still, kept, out)) return out;
  const std::vector<double> pace = s;

  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  for (int f = 0; f < n; ++f) problem.AddParameterBlock(&s[f], 1);
  for (int f = 0; f + 3 < n; ++f)
    problem.AddResidualBlock(new JerkResidual(&line), nullptr, &s[f], &s[f + 1], &s[f + 2], &s[f + 3]);
  for (int f = 1; f + 1 < n; ++f) problem.AddResidualBlock(new PaceResidual(pace[f], o.sourcePace), nullptr, &s[f]);
  for (int f = 0; f + 1 < n; ++f) problem.AddResidualBlock(new MonotoneResidual(10.0), nullptr, &s[f], &s[f + 1]);
  problem.SetParameterBlockConstant(&s.front());
  problem.SetParameterBlockConstant(&s.back());
  int free = 0;
  for (int f = 1; f + 1 < n; ++f) {
    if (held[f] || (int(still.size()) == n && still[f])) {
      problem.SetParameterBlockConstant(&s[f]);
      continue;
    }
    ++free;
    problem.SetParameterLowerBound(&s[f], 0, 0.0);
    problem.SetParameterUpperBound(&s[f], 0, L);
  }
  if (free > 0) {
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
    so.max_num_iterations = o.maxIterations;
    so.function_tolerance = 1e-6;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
  }
  if (o.memo) o.memo->add(sourcePath, orientedDrawn, o, still, kept, s);
  return s;
}

std::vector<Vec2> timeDrawnLine(const std::vector<Vec2>& sourcePath, const std::vector<Vec2>& orientedDrawn,
                                const LineTimingOptions& o, const std::vector<char>& still,
                                const std::vector<double>& kept) {
  const int n = int(sourcePath.size());
  const ArcLine line(orientedDrawn);
  if (kept.empty() && (o.mode == LineTiming::ArcFraction || n < 5 || line.total() <= 1e-6))
    return matchByArcFraction(sourcePath, orientedDrawn);
  const std::vector<double> s = timeDrawnLineArcs(sourcePath, orientedDrawn, o, still, kept);
  std::vector<Vec2> out(n);
  for (int f = 0; f < n; ++f) {
    Vec2 t;
    line.at(s[f], out[f], t);
  }
  return out;
}

std::vector<double> timeDrawnLineArcs(const Clip& timing, const JointRoles& roles, int joint,
                                      const SketchCamera& camera, const std::vector<Vec2>& orientedDrawn,
                                      const LineTimingOptions& o, const std::vector<double>& kept) {
  std::vector<Vec2> path;
  std::vector<char> still;
  pathAndStill(timing, roles, joint, camera, o, path, still);
  return timeDrawnLineArcs(path, orientedDrawn, o, still, kept);
}

std::vector<Vec2> timeDrawnLine(const Clip& timing, const JointRoles& roles, int joint, const SketchCamera& camera,
                                const std::vector<Vec2>& orientedDrawn, const LineTimingOptions& o,
                                const std::vector<double>& kept) {
  std::vector<Vec2> path;
  std::vector<char> still;
  pathAndStill(timing, roles, joint, camera, o, path, still);
  return timeDrawnLine(path, orientedDrawn, o, still, kept);
}

}  // namespace ms
