#include "retrieval/segment_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "recon/pelvis_plane.h"
#include "recon/sketch_view.h"
#include "sketch/document.h"

namespace ms {

std::vector<int> monotoneAssignment(const std::vector<Vec2>& q, const std::vector<Vec2>& p, double* costOut) {
  const int n = int(q.size()), m = int(p.size());
  std::vector<int> a(size_t(std::max(n, 0)), 0);
  if (n == 0 || m == 0) {
    if (costOut) *costOut = 0;
    return a;
  }
  auto c = [&](int i, int j) {
    const Vec2 d = q[i] - p[j];
    return dot(d, d);
  };
  if (n == 1) {
    if (costOut) *costOut = c(0, 0);
    return a;
  }
  const double inf = std::numeric_limits<double>::infinity();
  // D[j] = best cost of points 0..i with point i on frame j;
  // from[i][j] = the frame of point i - 1 on that best warp.
  std::vector<double> D(static_cast<size_t>(m), inf), nextRow(static_cast<size_t>(m), 0.0);
  std::vector<int> from(size_t(n) * size_t(m), 0);
  D[0] = c(0, 0);
  for (int i = 1; i < n; ++i) {
    double best = inf;
    int arg = 0;
    for (int j = 0; j < m; ++j) {
      if (D[j] < best) best = D[j], arg = j;  // min over frames j' <= j
      nextRow[j] = best + c(i, j);
      from[size_t(i) * m + j] = arg;
    }
    std::swap(D, nextRow);
  }
  if (costOut) *costOut = D[m - 1];
  a[n - 1] = m - 1;
  for (int i = n - 1; i > 0; --i) a[i - 1] = from[size_t(i) * m + a[i]];
  return a;
}

namespace {

constexpr int kParams = 5;  // yaw, elevation, log scale, offset x, offset y

struct Camera {
  Mat3 m;
  double s;
  Vec2 o;
  Vec2 project(const Vec3& w) const {
    const double vx = m.m[0][0] * w.x + m.m[0][1] * w.y + m.m[0][2] * w.z;
    const double vy = m.m[1][0] * w.x + m.m[1][1] * w.y + m.m[1][2] * w.z;
    return {s * vx + o.x, -s * vy + o.y};
  }
};

struct Problem {
  const SegmentSketch& sketch;
  const SegmentPoses& poses;
  const SketchCamera& start;
  const SegmentFitOptions& o;

  Quat rotation(const double* x) const { return rotationX(x[1]) * start.rotation * rotationY(x[0]); }
  Camera camera(const double* x) const {
    return {toMatrix(rotation(x)), start.scale * std::exp(x[2]), {start.offset.x + x[3], start.offset.y + x[4]}};
  }
};

// Quantities held fixed during one step: the bones' along-sigmas and the warps.
struct Frozen {
  std::array<std::array<double, kPostureBones>, 2> alongSigma{};
  std::vector<std::vector<int>> warp;
};

using Row = std::array<double, kParams>;

// The shares of each line point's layout shift (SegmentSketch::towardClosing), 0 where none.
double towardClosingShare(const SegmentSketch& s, size_t line, size_t i) {
  if (!s.closingLaidOut || line >= s.towardClosing.size() || i >= s.towardClosing[line].size()) return 0;
  return s.towardClosing[line][i];
}

// A projected point and its derivatives by the 5 parameters at the current
// camera: yaw about world +Y (before the view), elevation about view +X
// (after), log scale, offset x, offset y.
struct ProjectedPoint {
  Vec2 p;
  std::array<Vec2, kParams> d;
};
ProjectedPoint projectWithDerivatives(const Camera& c, const Vec3& w) {
  auto rowDot = [&](int r, const Vec3& v) { return c.m.m[r][0] * v.x + c.m.m[r][1] * v.y + c.m.m[r][2] * v.z; };
  const double vx = rowDot(0, w), vy = rowDot(1, w), vz = rowDot(2, w);
  const Vec3 gy{w.z, 0, -w.x};  // d/dyaw of R_y(yaw) w, before the view
  ProjectedPoint out;
  out.p = {c.s * vx + c.o.x, -c.s * vy + c.o.y};
  out.d[0] = {c.s * rowDot(0, gy), -c.s * rowDot(1, gy)};
  out.d[1] = {0, c.s * vz};  // R_x: dy'/de = -z
  out.d[2] = {c.s * vx, -c.s * vy};
  out.d[3] = {1, 0};
  out.d[4] = {0, 1};
  return out;
}

// Normalised residuals at x under the frozen sigmas / warps into r (weights
// folded in), their derivatives into J if given (the warp's interpolation
// parameter held fixed), the parts of the cost into `parts` if given.
void residuals(const Problem& P, const Frozen& F, const double* x, std::vector<double>& r, std::vector<Row>* J,
               SegmentFit* parts) {
  r.clear();
  if (J) J->clear();
  const Camera cam = P.camera(x);
  const auto& bones = sketchBones();
  const double sj = P.o.jointSigmaPx, sp = std::sqrt(2.0) * sj;
  double bone = 0, root = 0, line = 0;
  ProjectedPoint closingRoot{};
  auto push = [&](double v, const Row& row) {
    r.push_back(v);
    if (J) J->push_back(row);
  };
  for (int k = 0; k < 2; ++k) {
    std::array<ProjectedPoint, kPostureJoints> proj{};
    for (int j = 0; j < kPostureJoints; ++j)
      if (J) proj[j] = projectWithDerivatives(cam, P.poses.figure[k][j]);
      else proj[j].p = cam.project(P.poses.figure[k][j]);
    for (int b = 0; b < kPostureBones; ++b) {
      const int pa = int(bones[b].first), ch = int(bones[b].second);
      const Vec2 pb = proj[ch].p - proj[pa].p, sb = P.sketch.figure[k][ch] - P.sketch.figure[k][pa];
      const double L = length(pb);
      const bool ok = L > 1e-6;
      const Vec2 u = ok ? pb * (1 / L) : Vec2{1, 0};
      const Vec2 d = sb - pb;
      const double sa = F.alongSigma[k][b];
      const double ra = dot(d, u) / sa, rp = (u.x * d.y - u.y * d.x) / sp;
      Row ja{}, jp{};
      for (int q = 0; q < kParams && J; ++q) {
        const Vec2 dpb = proj[ch].d[q] - proj[pa].d[q];
        const Vec2 du = ok ? (dpb - u * dot(u, dpb)) * (1 / L) : Vec2{0, 0};
        ja[q] = (-dot(dpb, u) + dot(d, du)) / sa;
        jp[q] = (du.x * d.y - u.x * dpb.y - du.y * d.x + u.y * dpb.x) / sp;
      }
      push(ra, ja), push(rp, jp);
      bone += 0.5 * (ra * ra + rp * rp);
    }
    if (k == 1) closingRoot = proj[0];
    if (k == 1 && P.sketch.closingLaidOut) continue;  // placed by the page's layout
    const Vec2 d = P.sketch.figure[k][0] - proj[0].p;
    Row jx{}, jy{};
    for (int q = 0; q < kParams && J; ++q) jx[q] = -proj[0].d[q].x / sj, jy[q] = -proj[0].d[q].y / sj;
    push(d.x / sj, jx), push(d.y / sj, jy);
    root += 0.5 * dot(d, d) / (sj * sj);
  }
  // The lines' layout shift: drawn minus projected closing root (0 unless laid out).
  const Vec2 shift = P.sketch.figure[1][0] - closingRoot.p;
  std::vector<Vec2> path;
  for (size_t l = 0; l < P.sketch.lines.size(); ++l) {
    const auto& q = P.sketch.lines[l];
    const double own = l < P.sketch.lineWeights.size() ? P.sketch.lineWeights[l] : 1.0;
    const double lw = std::sqrt(std::max(0.0, P.o.lineWeight * own)) / P.o.lineSigmaPx;
    path.clear();
    for (const Vec3& w : P.poses.paths[l]) path.push_back(cam.project(w));
    const int m = int(path.size());
    for (size_t i = 0; i < q.size(); ++i) {
      // The point as read: less its share of the layout shift, which moves
      // with the camera (d qi / dx = u dP / dx, P the projected closing root).
      const double u = towardClosingShare(P.sketch, l, i);
      const Vec2 qi = q[i] - shift * u;
      // The nearest point of the projected path on the two pieces around the
      // warped frame (the ends stay on the path's ends): no jump between frames.
      const int a = F.warp[l][i];
      const Vec2 pa = path[size_t(a)];
      Vec2 d = qi - pa;
      int other = a;
      double tBest = 0;
      if (i > 0 && i + 1 < q.size())
        for (int b : {a - 1, a + 1}) {
          if (b < 0 || b >= m) continue;
          const Vec2 e = path[size_t(b)] - pa;
          const double ee = dot(e, e);
          if (ee <= 1e-12) continue;
          const double t = std::clamp(dot(qi - pa, e) / ee, 0.0, 1.0);
          const Vec2 dd = qi - (pa + e * t);
          if (dot(dd, dd) < dot(d, d)) d = dd, other = b, tBest = t;
        }
      Row jx{}, jy{};
      if (J) {
        // d = q - (pa + e t), t = <q - pa, e> / <e, e> while inside (0, 1).
        const ProjectedPoint da = projectWithDerivatives(cam, P.poses.paths[l][size_t(a)]);
        const ProjectedPoint db = other == a ? da : projectWithDerivatives(cam, P.poses.paths[l][size_t(other)]);
        const Vec2 e = path[size_t(other)] - pa, w = qi - pa;
        const double ee = dot(e, e);
        const bool inside = other != a && tBest > 0 && tBest < 1 && ee > 1e-12;
        for (int c = 0; c < kParams; ++c) {
          const Vec2 de = db.d[c] - da.d[c], dq = closingRoot.d[c] * u;
          const double dt = inside ? (dot(dq - da.d[c], e) + dot(w, de) - 2 * tBest * dot(e, de)) / ee : 0.0;
          const Vec2 dp = da.d[c] + de * tBest + e * dt;
          jx[c] = (dq.x - dp.x) * lw, jy[c] = (dq.y - dp.y) * lw;
        }
      }
      push(d.x * lw, jx), push(d.y * lw, jy);
      line += 0.5 * dot(d, d) * lw * lw;
    }
  }
  const double rs = x[2] / P.o.scaleSigma;
  Row js{};
  js[2] = 1 / P.o.scaleSigma;
  push(rs, js);
  if (parts) {
    // The Gaussian normaliser of the along-bone sigmas, so a pose whose bones
    // project longer gains nothing from their looser tolerance.
    for (int k = 0; k < 2; ++k)
      for (int b = 0; b < kPostureBones; ++b) bone += std::log(F.alongSigma[k][b] / sp);
    parts->boneCost = bone, parts->rootCost = root, parts->lineCost = line, parts->scaleCost = 0.5 * rs * rs;
    parts->cost = bone + root + line + parts->scaleCost;
  }
}

// Re-solves the sigmas and warps for the camera at x.
void freeze(const Problem& P, const double* x, Frozen& F, bool rewarp) {
  const Camera cam = P.camera(x);
  const auto& bones = sketchBones();
  const double t2 = P.o.boneTolerance * P.o.boneTolerance / 3, j2 = 2 * P.o.jointSigmaPx * P.o.jointSigmaPx;
  for (int k = 0; k < 2; ++k)
    for (int b = 0; b < kPostureBones; ++b) {
      const double L = length(cam.project(P.poses.figure[k][int(bones[b].second)]) -
                              cam.project(P.poses.figure[k][int(bones[b].first)]));
      F.alongSigma[k][b] = std::sqrt(t2 * L * L + j2);
    }
  if (!rewarp) return;
  F.warp.resize(P.sketch.lines.size());
  const Vec2 shift = P.sketch.figure[1][0] - cam.project(P.poses.figure[1][0]);
  std::vector<Vec2> proj, drawn;
  for (size_t l = 0; l < P.sketch.lines.size(); ++l) {
    proj.clear();
    for (const Vec3& w : P.poses.paths[l]) proj.push_back(cam.project(w));
    drawn = P.sketch.lines[l];
    for (size_t i = 0; i < drawn.size(); ++i) drawn[i] = drawn[i] - shift * towardClosingShare(P.sketch, l, i);
    F.warp[l] = monotoneAssignment(drawn, proj);
  }
}

// Solves the kParams x kParams system A d = b (A symmetric positive definite
// after damping) by Gaussian elimination with partial pivoting.
bool solve(std::array<std::array<double, kParams>, kParams> A, std::array<double, kParams> b,
           std::array<double, kParams>& d) {
  for (int c = 0; c < kParams; ++c) {
    int piv = c;
    for (int r = c + 1; r < kParams; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
    if (std::abs(A[piv][c]) < 1e-300) return false;
    std::swap(A[c], A[piv]), std::swap(b[c], b[piv]);
    for (int r = c + 1; r < kParams; ++r) {
      const double f = A[r][c] / A[c][c];
      for (int k = c; k < kParams; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int c = kParams - 1; c >= 0; --c) {
    double v = b[c];
    for (int k = c + 1; k < kParams; ++k) v -= A[c][k] * d[k];
    d[c] = v / A[c][c];
  }
  return true;
}

double sumSquares(const std::vector<double>& r) {
  double s = 0;
  for (double v : r) s += v * v;
  return s;
}

}  // namespace

SegmentFit fitSegmentCamera(const SegmentSketch& sketch, const SegmentPoses& poses, const SketchCamera& start,
                            const SegmentFitOptions& o) {
  const Problem P{sketch, poses, start, o};
  double x[kParams] = {0, 0, 0, 0, 0};
  Frozen F;
  freeze(P, x, F, true);
  std::vector<double> r, rh;
  std::vector<Row> J;
  double cost = 0;
  double lambda = 1e-3;
  int it = 0;
  for (; it < o.iterations; ++it) {
    // The Jacobian at x (warps, sigmas frozen).
    residuals(P, F, x, r, &J, nullptr);
    cost = sumSquares(r);
    const size_t n = r.size();
    std::array<std::array<double, kParams>, kParams> A{};
    std::array<double, kParams> g{};
    for (size_t i = 0; i < n; ++i)
      for (int a = 0; a < kParams; ++a) {
        g[a] -= J[i][a] * r[i];
        for (int b = a; b < kParams; ++b) A[a][b] += J[i][a] * J[i][b];
      }
    for (int a = 0; a < kParams; ++a)
      for (int b = 0; b < a; ++b) A[a][b] = A[b][a];
    bool improved = false;
    double accepted = cost;
    for (int tries = 0; tries < 6 && !improved; ++tries) {
      auto D = A;
      for (int a = 0; a < kParams; ++a) D[a][a] += lambda * std::max(A[a][a], 1e-9);
      std::array<double, kParams> d{};
      if (!solve(D, g, d)) break;
      double xn[kParams];
      for (int a = 0; a < kParams; ++a) xn[a] = x[a] + d[a];
      residuals(P, F, xn, rh, nullptr, nullptr);
      const double c = sumSquares(rh);
      if (c < cost) {
        accepted = c;
        std::copy(xn, xn + kParams, x);
        improved = true;
        lambda = std::max(1e-7, lambda * 0.3);
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
    // New sigmas (and, after the first `rewarpSteps` steps, warps) for the
    // new camera: the next step starts under them. Later steps keep the warp
    // (the nearest point still slides between neighbouring frames). Stop
    // once a step gains little.
    freeze(P, x, F, it < o.rewarpSteps);
    if (cost - accepted < 1e-4 * accepted + 1e-3) {
      ++it;
      break;
    }
  }
  SegmentFit fit;
  residuals(P, F, x, r, nullptr, &fit);
  fit.iterations = it;
  fit.camera.rotation = P.rotation(x);
  fit.camera.scale = start.scale * std::exp(x[2]);
  fit.camera.offset = {start.offset.x + x[3], start.offset.y + x[4]};
  return fit;
}

}  // namespace ms
