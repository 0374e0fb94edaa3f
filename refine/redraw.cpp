#include "refine/redraw.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motion/forward_kinematics.h"

namespace ms {

namespace {

// Index of the line point nearest to p, and its distance.
std::pair<size_t, double> nearestPoint(const std::vector<InkPoint>& line, const InkPoint& p) {
  size_t best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < line.size(); ++i) {
    double d = std::hypot(line[i].x - p.x, line[i].y - p.y);
    if (d < bestD) bestD = d, best = i;
  }
  return {best, bestD};
}

// Cumulative arc length at each point, px.
std::vector<double> cumulativeArc(const std::vector<InkPoint>& line) {
  std::vector<double> s(line.size(), 0.0);
  for (size_t i = 1; i < line.size(); ++i)
    s[i] = s[i - 1] + std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
  return s;
}

bool samePoint(const InkPoint& a, const InkPoint& b) { return a.x == b.x && a.y == b.y; }

// `r`'s metrics measured along its own lines' timing (RefineResult::lineTimes),
// as restoreSavedMotion measures the motion saved from it, so a sketch saved
// and opened again says the same numbers. refineSegment measures along the
// timing it was given (RefineCall::keptLineTimes; none: the drawn lines timed
// afresh): the same timing where the lines are followed as drawn, but read on
// the body (FigureReading::Proportions) the solve times the moved lines, and
// the two differ.
void measureAlongItsTiming(RefineResult& r, const Clip& source, const JointRoles& roles, const SketchDocument& sketch,
                           const RefineOptions& options) {
  const double read = r.metrics.readTrajectoryErrorPx;
  r.metrics = measureRefinement(source, r.clip, roles, sketch, r.camera, options, r.lineTimes);
  r.metrics.readTrajectoryErrorPx = read;
}

std::optional<Error> apply(EditSession& s, SketchDocument edited) {
  auto r = refineEdit(s.source, s.roles, s.camera, s.options, &s.current, edited, s.edit);
  if (!r) return r.error();
  s.undoStack.push_back(std::move(s.current));
  s.current = {std::move(edited), std::move(*r)};
  return std::nullopt;
}

std::optional<Error> checkTrajectory(const EditSession& s, int t, const std::vector<InkPoint>& stroke) {
  if (t < 0 || t >= int(s.current.sketch.trajectories.size()))
    return Error{"", 0, "trajectories[" + std::to_string(t) + "]", "no such trajectory"};
  if (stroke.size() < 2) return Error{"", 0, "stroke", "needs at least 2 points"};
  return std::nullopt;
}

}  // namespace

std::vector<InkPoint> overdrawLine(const std::vector<InkPoint>& line, const std::vector<InkPoint>& strokeIn,
                                   double snapPx) {
  if (line.empty() || strokeIn.empty()) return strokeIn;
  auto [a, da] = nearestPoint(line, strokeIn.front());
  auto [b, db] = nearestPoint(line, strokeIn.back());
  if (da > snapPx || db > snapPx || a == b) return strokeIn;
  std::vector<InkPoint> stroke = strokeIn;
  if (a > b) {
    std::swap(a, b);
    std::reverse(stroke.begin(), stroke.end());
  }
  std::vector<InkPoint> out(line.begin(), line.begin() + a);
  out.insert(out.end(), stroke.begin(), stroke.end());
  out.insert(out.end(), line.begin() + b + 1, line.end());
  return out;
}

namespace {
// carryLineTime for a complete timing measured from the lines' first points
// (frame 0 at the first point); empty when nothing is kept.
std::vector<double> carryForward(const std::vector<InkPoint>& before, const std::vector<double>& raw,
                                 const std::vector<InkPoint>& after, int easeFrames) {
  const size_t nb = before.size(), na = after.size();
  const int n = int(raw.size());
  size_t k = 0, m = 0;  // points kept at the start and at the end
  while (k < nb && k < na && samePoint(before[k], after[k])) ++k;
  while (m + k < nb && m + k < na && samePoint(before[nb - 1 - m], after[na - 1 - m])) ++m;
  if ((k == 0 && m == 0) || n < 2) return {};
  const std::vector<double> arcB = cumulativeArc(before), arcA = cumulativeArc(after);
  // The kept start ends at before's point k-1; the kept end starts at
  // before's point nb-m, which is after's point na-m (without a kept end,
  // the last frame stays at the line's end).
  constexpr double eps = 1e-9;
  const double startEnd = k > 0 ? arcB[k - 1] : -1.0;
  const double endStart = m > 0 ? arcB[nb - m] : std::numeric_limits<double>::infinity();
  const double shift = m > 0 ? arcA[na - m] - arcB[nb - m] : arcA.back() - arcB.back();
  // Kept: the frames up to fa (the run on the kept start) and from fb on
  // (the run on the kept end).
  int fa = 0, fb = n - 1;
  while (fa + 1 < n - 1 && raw[fa + 1] <= startEnd + eps) ++fa;
  while (fb - 1 > fa && raw[fb - 1] >= endStart - eps) --fb;
  auto place = [&](int f) { return f <= fa ? raw[f] : raw[f] + shift; };
  // A longer stroke needs the motion to go faster somewhere. The frames
  // timed anew take at most twice, on average, the speed at which they
  // crossed the line before (a joint that held still counted as moving at
  // the line's mean speed): where the new part is too long for that, kept
  // frames next to it are timed anew as well, alternately on either side.
  constexpr double kMostSpeedUp = 2.0;
  const double meanSpeed = arcB.back() / double(n - 1);
  auto tooFast = [&] {
    return place(fb) - place(fa) > kMostSpeedUp * std::max(raw[fb] - raw[fa], meanSpeed * (fb - fa)) * (1 + 1e-9);
  };
  for (bool side = true; tooFast() && (fa > 0 || fb < n - 1); side = !side) {
    if (side && fa > 0) --fa;
    else if (!side && fb < n - 1) ++fb;
  }
  // The pace eases into the new part: easeFrames more on either side are timed anew.
  if (fa < fb - 1) fa = std::max(0, fa - easeFrames), fb = std::min(n - 1, fb + easeFrames);
  std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
  for (int f = 0; f <= fa; ++f) out[f] = raw[f];
  for (int f = fb; f < n; ++f) out[f] = raw[f] + shift;
  return out;
}
}  // namespace

LineTime carryLineTime(const std::vector<InkPoint>& before, const LineTime& times,
                       const std::vector<InkPoint>& after, int easeFrames) {
  if (before.size() == after.size() && std::equal(before.begin(), before.end(), after.begin(), samePoint))
    return times;
  for (double x : times.arc)
    if (!std::isfinite(x)) return {};  // (a refinement's timing is complete)
  if (times.fromLast) {
    // Frame 0 at the last point: the same on the lines read backwards.
    const std::vector<InkPoint> b(before.rbegin(), before.rend()), a(after.rbegin(), after.rend());
    return {carryForward(b, times.arc, a, easeFrames), true};
  }
  return {carryForward(before, times.arc, after, easeFrames), false};
}

LineTimes carryLineTimes(const SketchDocument& before, const LineTimes& times, const SketchDocument& after,
                         int easeFrames) {
  LineTimes out(after.trajectories.size());
  for (size_t i = 0; i < after.trajectories.size() && i < before.trajectories.size() && i < times.size(); ++i)
    // (A line whose timing was switched to or from the pen is timed afresh.)
    if (before.trajectories[i].joint == after.trajectories[i].joint &&
        before.trajectories[i].penTiming == after.trajectories[i].penTiming)
      out[i] = carryLineTime(before.trajectories[i].points, times[i], after.trajectories[i].points, easeFrames);
  return out;
}

namespace {
bool sameJoints(const Figure& a, const Figure& b) {
  for (int j = 0; j < kSketchJointCount; ++j) {
    if (a.joints[j].has_value() != b.joints[j].has_value()) return false;
    if (a.joints[j] && (a.joints[j]->x != b.joints[j]->x || a.joints[j]->y != b.joints[j]->y)) return false;
  }
  return true;
}
}  // namespace

Expected<RefineResult> refineEdit(const Clip& source, const JointRoles& roles, const SketchCamera& camera,
                                  const RefineOptions& options, const EditState* previous,
                                  const SketchDocument& edited, const EditOptions& edit,
                                  const std::function<bool()>& cancelRequested) {
  RefineCall call;
  call.cancelRequested = cancelRequested;
  auto measured = [&](Expected<RefineResult> r) {
    if (r) measureAlongItsTiming(*r, source, roles, edited, options);
    return r;
  };
  if (!previous || !edit.keepLineTiming) return measured(refineSegment(source, roles, edited, camera, options, call));
  call.keptLineTimes = carryLineTimes(previous->sketch, previous->result.lineTimes, edited, edit.timingEaseFrames);
  auto r = refineSegment(source, roles, edited, camera, options, call);
  const Clip& was = previous->result.clip;
  // The motion is kept only where the edit could leave it: the same lines
  // (one may have changed) and the same end figures (a moved joint changes
  // the end pose, blended through the whole segment).
  if (!r || !edit.keepMotion || was.frameCount != r->clip.frameCount || was.skeleton != r->clip.skeleton ||
      edited.trajectories.size() != previous->sketch.trajectories.size() ||
      !sameJoints(previous->sketch.initial, edited.initial) || !sameJoints(previous->sketch.closing, edited.closing))
    return measured(std::move(r));
  // How much of the new motion each frame takes: all of it where a line was
  // re-timed (or timed afresh), fading to none over fadeFrames beside.
  const int n = r->clip.frameCount;
  std::vector<double> take(n, 0.0);
  for (size_t i = 0; i < edited.trajectories.size(); ++i) {
    const std::vector<double>* kept = i < call.keptLineTimes.size() ? &call.keptLineTimes[i].arc : nullptr;
    for (int f = 0; f < n; ++f)
      if (!kept || int(kept->size()) != n || !std::isfinite((*kept)[f])) take[f] = 1.0;
  }
  const int fade = std::max(0, edit.fadeFrames);
  auto weights = [&] {
    std::vector<double> w = take;
    for (int f = 0; f < n; ++f) {
      if (take[f] == 1.0) continue;
      int d = fade + 1;
      for (int g = std::max(0, f - fade); g <= std::min(n - 1, f + fade); ++g)
        if (take[g] == 1.0) d = std::min(d, std::abs(g - f));
      const double x = 1.0 - double(d) / double(fade + 1);  // 1 beside a re-timed frame, 0 beyond the fade
      w[f] = x <= 0 ? 0.0 : x * x * x * (x * (6 * x - 15) + 10);  // smootherstep: no velocity or acceleration step
    }
    return w;
  };
  const int J = r->clip.jointCount();
  auto blendFrame = [&](Clip& out, int f, double w) {
    for (int j = 0; j < J; ++j) {
      if (w == 0.0) {
        out.rotation(f, j) = was.rotation(f, j), out.translation(f, j) = was.translation(f, j);
        continue;
      }
      out.rotation(f, j) = slerp(was.rotation(f, j), r->clip.rotation(f, j), w);
      out.translation(f, j) = was.translation(f, j) + (r->clip.translation(f, j) - was.translation(f, j)) * w;
    }
  };
  // Where to fade. Two refinements may reach the same drawn point through
  // different postures (the arm, the back and the body's translation share
  // the reach); faded joint by joint, the point between them leaves the line
  // (by tens of pixels in a dash after a few edits). Where a line's joint, faded,
  // strays more than fadeTolerancePx from between its two projections, the
  // new motion takes two frames more on that side, until the fade lies where
  // the two postures agree.
  std::vector<int> lineJoints;
  for (const Trajectory& t : edited.trajectories)
    if (roles.has(t.joint)) lineJoints.push_back(roles[t.joint]);
  // The two motions' joints per frame, found once for every round that asks.
  std::vector<std::vector<Vec3>> wasAt(n), newAt(n);
  auto positionsOf = [](std::vector<std::vector<Vec3>>& memo, const Clip& c, int f) -> const std::vector<Vec3>& {
    if (memo[f].empty()) memo[f] = framePositions(c, f);
    return memo[f];
  };
  std::vector<double> w = weights();
  Clip blended = r->clip;
  for (int round = 0; edit.fadeTolerancePx > 0 && round < n; ++round) {
    w = weights();
    bool grown = false;
    for (int f = 0; f < n; ++f) {
      if (w[f] <= 0 || w[f] >= 1) continue;
      blendFrame(blended, f, w[f]);
      const std::vector<Vec3> P = framePositions(blended, f);
      const std::vector<Vec3>& A = positionsOf(wasAt, was, f);
      const std::vector<Vec3>& B = positionsOf(newAt, r->clip, f);
      bool strays = false;
      for (int j : lineJoints) {
        const Vec2 a = r->camera.project(A[j]), b = r->camera.project(B[j]), p = r->camera.project(P[j]);
        strays |= length(p - (a + (b - a) * w[f])) > edit.fadeTolerancePx;
      }
      if (!strays) continue;
      int g = -1;  // the nearest frame taking the new motion
      for (int k = 1; k <= fade && g < 0; ++k)
        if (f - k >= 0 && take[f - k] == 1.0) g = f - k;
        else if (f + k < n && take[f + k] == 1.0) g = f + k;
      if (g < 0) continue;
      const int step = g < f ? 1 : -1;  // toward f, away from the new motion
      for (int k = 1; k <= 2; ++k)
        if (g + step * k >= 0 && g + step * k < n) take[g + step * k] = 1.0;
      grown = true;
      f = g > f ? g : f + fade;  // on past this band
    }
    if (!grown) break;
  }
  for (int f = 0; f < n; ++f) blendFrame(blended, f, w[f]);
  r->clip = std::move(blended);
  measureAlongItsTiming(*r, source, roles, edited, options);
  r->editWeights = std::move(w);
  return r;
}

Expected<EditSession> startEditSession(Clip source, const JointRoles& roles, const SketchDocument& sketch,
                                       const SketchCamera& camera, const RefineOptions& options) {
  EditSession s{std::move(source), roles, camera, options, {}, {}, {}};
  if (!s.options.lineTiming.memo) s.options.lineTiming.memo = s.timingMemo.get();
  auto r = refineSegment(s.source, roles, sketch, camera, s.options);
  if (!r) return r.error();
  measureAlongItsTiming(*r, s.source, roles, sketch, s.options);
  s.current = {sketch, std::move(*r)};
  return s;
}

std::optional<Error> overdrawTrajectory(EditSession& s, int t, const std::vector<InkPoint>& stroke, double snapPx) {
  if (auto e = checkTrajectory(s, t, stroke)) return e;
  SketchDocument edited = s.current.sketch;
  edited.trajectories[t].points = overdrawLine(edited.trajectories[t].points, stroke, snapPx);
  return apply(s, std::move(edited));
}

std::optional<Error> redrawTrajectory(EditSession& s, int t, const std::vector<InkPoint>& stroke) {
  if (auto e = checkTrajectory(s, t, stroke)) return e;
  SketchDocument edited = s.current.sketch;
  edited.trajectories[t].points = stroke;
  return apply(s, std::move(edited));
}

std::optional<Error> dragFigureJoint(EditSession& s, EditedFigure which, SketchJoint joint, Vec2 position) {
  SketchDocument edited = s.current.sketch;
  Figure& fig = which == EditedFigure::Initial ? edited.initial : edited.closing;
  if (!fig.has(joint))
    return Error{"", 0, std::string(which == EditedFigure::Initial ? "initial" : "closing") + ".joints." +
                            sketchJointName(joint),
                 "the figure has no such joint"};
  fig.set(joint, position);
  return apply(s, std::move(edited));
}

bool undoEdit(EditSession& s) {
  if (s.undoStack.empty()) return false;
  s.current = std::move(s.undoStack.back());
  s.undoStack.pop_back();
  return true;
}

}  // namespace ms
