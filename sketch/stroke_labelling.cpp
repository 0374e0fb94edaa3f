#include "sketch/stroke_labelling.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "sketch/ink.h"
#include "sketch/limb_fit.h"
#include "sketch/outlined_torso.h"
#include "sketch/reading_score.h"
#include "sketch/stroke_contacts.h"
#include "sketch/stroke_head.h"

namespace ms {

namespace {
using J = SketchJoint;
constexpr int kSide = 200;  // raster pixels along the figure's longer side

// A standard stick figure (the generated T-pose's proportions), root at 0.
Figure standardFigure() {
  Figure f;
  auto set = [&](J j, double x, double y) { f.set(j, {x, y}); };
  set(J::root, 0, 0), set(J::spine, 0, -70), set(J::neck, 0, -140), set(J::head, 0, -185);
  for (double s : {1.0, -1.0}) {
    const bool l = s > 0;
    set(l ? J::l_shoulder : J::r_shoulder, 38 * s, -125), set(l ? J::l_elbow : J::r_elbow, 108 * s, -125);
    set(l ? J::l_wrist : J::r_wrist, 173 * s, -125), set(l ? J::l_hip : J::r_hip, 22 * s, 12);
    set(l ? J::l_knee : J::r_knee, 22 * s, 107), set(l ? J::l_ankle : J::r_ankle, 22 * s, 197);
  }
  return f;
}

bool labelled(const Figure& f) {
  for (int j = 0; j < kRequiredSketchJoints; ++j)
    if (!f.joints[j]) return false;
  return true;
}

struct Raster {
  cv::Mat ink;                  // CV_8U, 255 = ink
  std::vector<FreedEnd> freed;  // stroke ends pulled back off the strokes they touched (canvas)
  Vec2 origin;
  double scale = 1;  // raster pixels per canvas pixel
  double fine = 1;   // raster pixels per pixel of the standard raster (kSide along the longer side)
  double unit = 1;   // canvas pixels per pixel of the standard raster: tolerances are in those
  Vec2 toCanvas(cv::Point p) const { return origin + Vec2{(p.x + 0.5) / scale, (p.y + 0.5) / scale}; }
  cv::Point toPixel(Vec2 c) const {
    return {int(std::lround((c.x - origin.x) * scale)), int(std::lround((c.y - origin.y) * scale))};
  }
};

// The strokes drawn thick into a raster (all but `leaveOut`, the head's loop: a hand touching or crossing
// the head keeps its line end; ends touching another stroke pulled back clear of it, sketch/stroke_contacts.h,
// so that they stay line ends: a piece so cut off is bridged back below), strokes that nearly touch joined (a closing),
// and pieces left apart bridged to the rest at their nearest points.
// relaxed: ends meeting other strokes' ends are pulled back too (ContactTolerances::freeMeetingEnds).
Raster rasterize(const Figure& f, int leaveOut, double fine, bool relaxed) {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const Stroke& s : f.strokes)
    for (const InkPoint& p : s.points)
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  Raster r;
  const double side = std::max({hi.x - lo.x, hi.y - lo.y, 1.0});
  r.fine = fine, r.scale = fine * kSide / side, r.unit = side / kSide;
  const int margin = 12;
  r.origin = lo - Vec2{margin / r.scale, margin / r.scale};
  r.ink = cv::Mat::zeros(int((hi.y - lo.y) * r.scale) + 2 * margin, int((hi.x - lo.x) * r.scale) + 2 * margin, CV_8U);
  const int thick = 3;
  // Raster pixels: touching is the ink's width and the closing's; clear, four pixels more (rounding to pixels and
  // a line meeting another at a small angle merge them sooner).
  // (Touching and clear are the raster's: a finer one keeps strokes apart that run closer.)
  const ContactTolerances tol{4 / r.scale, 8 / r.scale, 6 * r.unit, 12 * r.unit, relaxed};
  for (const std::vector<Vec2>& s : strokesWithFreedEnds(f, leaveOut, tol, &r.freed)) {
    if (s.empty()) continue;
    std::vector<cv::Point> pts;
    for (const Vec2& p : s) pts.push_back(r.toPixel(p));
    if (pts.size() == 1)
      cv::circle(r.ink, pts[0], thick / 2, 255, cv::FILLED);
    else
      cv::polylines(r.ink, pts, false, 255, thick, cv::LINE_8);
  }
  cv::morphologyEx(r.ink, r.ink, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
  std::vector<std::vector<cv::Point>> parts;
  cv::findContours(r.ink.clone(), parts, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (parts.empty()) return r;
  if (parts.size() > 1) {
    std::sort(parts.begin(), parts.end(),
              [](const auto& a, const auto& b) { return cv::contourArea(a) > cv::contourArea(b); });
    std::vector<cv::Point> joined = parts[0];
    for (size_t k = 1; k < parts.size(); ++k) {
      double best = 1e300;
      cv::Point a, b;
      for (const cv::Point& p : parts[k])
        for (size_t i = 0; i < joined.size(); i += 2) {
          const double d = double((p - joined[i]).dot(p - joined[i]));
          if (d < best) best = d, a = p, b = joined[i];
        }
      cv::line(r.ink, a, b, 255, thick);
      joined.insert(joined.end(), parts[k].begin(), parts[k].end());
    }
  }
  return r;
}

struct InkSkeleton {
  cv::Mat on;  // CV_8U, 1 = skeleton pixel
  int neighbours(cv::Point p) const {
    int n = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx || dy) && at(p + cv::Point(dx, dy))) ++n;
    return n;
  }
  // 0 -> 1 changes around the 8 neighbours: 1 at a line's end (however the
  // thinning left its last pixels), 3 or more at a junction.
  int crossings(cv::Point p) const {
    static const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, dy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    int n = 0;
    for (int i = 0; i < 8; ++i)
      n += !at(p + cv::Point(dx[i], dy[i])) && at(p + cv::Point(dx[(i + 1) % 8], dy[(i + 1) % 8]));
    return n;
  }
  bool at(cv::Point p) const { return p.x >= 0 && p.y >= 0 && p.x < on.cols && p.y < on.rows && on.at<uchar>(p) != 0; }
};

// Short branches the thinning leaves at thick places are cut (ends within
// `spur` pixels of a junction), twice.
void pruneSpurs(InkSkeleton& s, int spur) {
  for (int round = 0; round < 2; ++round) {
    std::vector<cv::Point> ends;
    for (int y = 0; y < s.on.rows; ++y)
      for (int x = 0; x < s.on.cols; ++x)
        if (s.on.at<uchar>(y, x) && s.crossings({x, y}) == 1) ends.push_back({x, y});
    for (cv::Point e : ends) {
      std::vector<cv::Point> path{e};
      cv::Point prev(-1, -1), cur = e;
      bool junction = false;
      while (int(path.size()) <= spur) {
        cv::Point next(-1, -1);
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            cv::Point q = cur + cv::Point(dx, dy);
            if ((dx || dy) && s.at(q) && q != prev && std::find(path.begin(), path.end(), q) == path.end())
              next = q, ++n;
          }
        if (n != 1) {
          junction = n > 1;
          break;
        }
        if (s.neighbours(next) > 2) {
          junction = true;
          break;
        }
        prev = cur, cur = next;
        path.push_back(cur);
      }
      if (junction && int(path.size()) <= spur)
        for (cv::Point p : path) s.on.at<uchar>(p) = 0;
    }
  }
}

double polyLength(const std::vector<Vec2>& p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += length(p[i] - p[i - 1]);
  return l;
}
Vec2 along(const std::vector<Vec2>& p, double d) {  // the point `d` along the polyline from its start
  if (p.empty()) return {};
  for (size_t i = 1; i < p.size(); ++i) {
    const double l = length(p[i] - p[i - 1]);
    if (d <= l && l > 0) return p[i - 1] + (p[i] - p[i - 1]) * (d / l);
    d -= l;
  }
  return p.back();
}
// The head: a hole in the ink at its top (a drawn circle); its centre and
// radius in canvas units.
struct Head {
  std::optional<Vec2> centre;
  double radius = 0;
  double line = 0;  // how much farther out the loop's line runs (a hole's: half the ink's width), canvas px
};
Head findHead(const Raster& r) {
  int topY = r.ink.rows;
  for (int y = 0; y < r.ink.rows && topY == r.ink.rows; ++y)
    if (cv::countNonZero(r.ink.row(y)) > 0) topY = y;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(r.ink.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  Head h;
  double radiusPx = 0;
  for (size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] < 0) continue;  // an outer contour, not a hole
    const double area = cv::contourArea(contours[i]);
    const cv::Rect box = cv::boundingRect(contours[i]);
    if (area < 12 || box.y - topY > 0.12 * kSide * r.fine) continue;
    const cv::Moments m = cv::moments(contours[i]);
    if (!h.centre || area > radiusPx * radiusPx * M_PI) {
      h.centre = r.toCanvas({int(m.m10 / m.m00), int(m.m01 / m.m00)});
      radiusPx = std::sqrt(area / M_PI);
    }
  }
  h.radius = radiusPx / r.scale, h.line = 1.5 / r.scale;  // (a hole: its ring is the thinned loop)
  return h;
}

// Geodesic paths over the thinned ink from its topmost pixel (the head's
// top): per pixel its distance and parent, and the line ends reached.
struct InkPaths {
  const InkSkeleton& sk;
  cv::Point source{-1, -1};
  cv::Mat parent, dist;
  std::vector<cv::Point> ends;

  // from: the source pixel; none: the topmost.
  explicit InkPaths(const InkSkeleton& s, std::optional<cv::Point> from = std::nullopt) : sk(s) {
    if (from) source = *from;
    for (int y = 0; y < sk.on.rows && source.x < 0; ++y)
      for (int x = 0; x < sk.on.cols; ++x)
        if (sk.on.at<uchar>(y, x)) {
          source = {x, y};
          break;
        }
    if (source.x < 0) return;
    parent = cv::Mat(sk.on.size(), CV_32S, cv::Scalar(-1)), dist = cv::Mat(sk.on.size(), CV_32S, cv::Scalar(-1));
    std::deque<cv::Point> queue{source};
    dist.at<int>(source) = 0;
    while (!queue.empty()) {
      cv::Point p = queue.front();
      queue.pop_front();
      if (sk.crossings(p) == 1 && p != source) ends.push_back(p);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          cv::Point q = p + cv::Point(dx, dy);
          if ((dx || dy) && sk.at(q) && dist.at<int>(q) < 0) {
            dist.at<int>(q) = dist.at<int>(p) + 1;
            parent.at<int>(q) = p.y * sk.on.cols + p.x;
            queue.push_back(q);
          }
        }
    }
  }
  // The pixels from e up to the source.
  std::vector<cv::Point> chain(cv::Point e) const {
    std::vector<cv::Point> px{e};
    while (px.back() != source) {
      const int id = parent.at<int>(px.back());
      px.push_back({id % sk.on.cols, id / sk.on.cols});
    }
    return px;
  }
  // Where a's path joins b's; fromA: a's path up to there.
  cv::Point meet(cv::Point a, cv::Point b, std::vector<cv::Point>* fromA) const {
    const auto cb = chain(b);
    std::unordered_set<int> inB;
    for (cv::Point p : cb) inB.insert(p.y * sk.on.cols + p.x);
    fromA->clear();
    for (cv::Point p : chain(a)) {
      fromA->push_back(p);
      if (inB.count(p.y * sk.on.cols + p.x)) return p;
    }
    return source;
  }
};

int junctionCount(const InkSkeleton& sk) {
  int junctions = 0;
  for (int y = 0; y < sk.on.rows; ++y)
    for (int x = 0; x < sk.on.cols; ++x) junctions += sk.on.at<uchar>(y, x) && sk.crossings({x, y}) > 2;
  return junctions;
}

std::vector<Vec2> canvasPoly(const Raster& r, std::vector<cv::Point> px, bool reverse) {
  if (reverse) std::reverse(px.begin(), px.end());
  std::vector<Vec2> v;
  for (cv::Point p : px) v.push_back(r.toCanvas(p));
  return v;
}

// Where the template's spine is: at the arms' height (the arms start at the
// spine, as where an arm stroke crosses the body), else between root and neck.
bool spineAtChest(const Figure* t) {
  if (!t || !t->has(J::spine) || !t->has(J::root)) return false;
  const std::optional<Vec2> arm = t->has(J::l_shoulder) ? t->joints[int(J::l_shoulder)] : t->joints[int(J::l_wrist)];
  const std::optional<Vec2> top = t->has(J::neck) ? t->joints[int(J::neck)] : t->joints[int(J::head)];
  return arm && top && std::abs(t->at(J::spine).y - arm->y) < 0.15 * std::abs(t->at(J::root).y - top->y);
}

// Sides that could be either way round (crossed or overlapping limbs).
void flagAmbiguousSides(StrokeLabelling& out, double torsoLength) {
  const double close = 0.05 * torsoLength;
  if (std::abs(out.joints[int(J::l_wrist)]->x - out.joints[int(J::r_wrist)]->x) < close)
    out.uncertain[int(J::l_wrist)] = out.uncertain[int(J::r_wrist)] = out.uncertain[int(J::l_elbow)] =
        out.uncertain[int(J::r_elbow)] = true;
  if (std::abs(out.joints[int(J::l_ankle)]->x - out.joints[int(J::r_ankle)]->x) < close)
    out.uncertain[int(J::l_ankle)] = out.uncertain[int(J::r_ankle)] = out.uncertain[int(J::l_knee)] =
        out.uncertain[int(J::r_knee)] = true;
}

// The ink's points every pixel or so, and the strokes' end points, leaving out the head's stroke.
struct InkPoints {
  std::vector<Vec2> dense, ends, corners;  // corners: where a stroke turns by more than 60 degrees
  std::vector<Vec2> inward;                // per end: the stroke's point 12 px in from it (or its other end)
  // Per end: another stroke runs on through it (its own line clear of that stroke's ends: a sketchy hand's
  // short strokes overlapping along one line). Such an end is no joint and no end of a body stroke.
  std::vector<bool> covered;
  // `dense` by cells of kCell px (their indices in order): nearestInk looks only in the cells around a point.
  static constexpr double kCell = 8;
  Vec2 cellOrigin;
  int cellCols = 0, cellRows = 0;
  std::vector<std::vector<int>> cells;
};
// A stroke's sharp turns: over `k` px either side, the direction turns by more than 60 degrees (the sharpest
// sample of each run).
void addCorners(const std::vector<Vec2>& dense, int k, std::vector<Vec2>& corners) {
  const int n = int(dense.size());
  double bestTurn = 0;
  int best = -1;
  for (int i = k; i + k < n; ++i) {
    const Vec2 a = dense[i] - dense[i - k], b = dense[i + k] - dense[i];
    const double turn = std::abs(std::atan2(a.x * b.y - a.y * b.x, dot(a, b)));
    if (turn > M_PI / 3 && turn > bestTurn) bestTurn = turn, best = i;
    if (turn <= M_PI / 3 && best >= 0) corners.push_back(dense[best]), best = -1, bestTurn = 0;
  }
  if (best >= 0) corners.push_back(dense[best]);
}
// Where a stroke turns back along itself (by over 120 degrees over `k` px either side) and its two passes then run
// within 5 px of each other for `run` px or more: a bone retraced in the same stroke (a whole body in one stroke
// that goes back over each limb) ends there, whatever else the stroke does; or a bone traced there and back when
// the passes run together to the stroke's ends and it ends back where it began (within 8 px). Not where the
// stroke then ends beside its other pass (within 8 px of it, about as far from the turn): a limb folded back
// along itself (a fist brought back to the shoulder), whose end is the stroke's. (An arm bent hard at the elbow
// turns back too, but its sides part towards the shoulder and the hand.)
void addHairpins(const std::vector<Vec2>& dense, int k, double run, std::vector<size_t>& at) {
  const int n = int(dense.size()), side = std::max(k, 10);
  if (n < 2 * side + 1) return;
  const bool closed = length(dense.front() - dense.back()) < 8;
  double bestTurn = 0;
  int best = -1;
  for (int i = side; i + side < n; ++i) {
    const Vec2 a = dense[i] - dense[i - k], b = dense[i + k] - dense[i];
    const double turn = std::abs(std::atan2(a.x * b.y - a.y * b.x, dot(a, b)));
    bool back = turn > 2 * M_PI / 3;
    if (back) {
      const int most = std::min(i, n - 1 - i);
      int together = 0;  // px the passes run within 5 px of each other
      for (int d = 3; d <= most && length(dense[i - d] - dense[i + d]) < 5; d += 3) together = d;
      back = (closed && together + 8 >= most) || together >= std::max(double(side), run);
      if (back && !closed) {  // the shorter side's end beside the other pass as far from the turn: a fold
        const int dir = i <= n - 1 - i ? 1 : -1;
        const Vec2 end = dense[size_t(i - dir * most)];
        for (int d = int(0.7 * most); d <= int(1.3 * most) && back; d += 2)
          back = i + dir * d < 0 || i + dir * d >= n || length(dense[size_t(i + dir * d)] - end) >= 8;
      }
    }
    if (back && turn > bestTurn) bestTurn = turn, best = i;
    if (!back && best >= 0) at.push_back(size_t(best)), best = -1, bestTurn = 0;
  }
  if (best >= 0) at.push_back(size_t(best));
}
InkPoints inkPoints(const Figure& f, int headStroke) {
  InkPoints ink;
  std::vector<size_t> strokeOf;  // per end
  // Corners are looked for over 2% of the figure's height either side (6 px at least): a smoothed pen
  // rounds a corner over more pixels on a figure drawn larger.
  double top = 1e300, bottom = -1e300;
  for (const Stroke& s : f.strokes)
    for (const InkPoint& p : s.points) top = std::min(top, p.y), bottom = std::max(bottom, p.y);
  const int cornerSpan = std::max(6, int(std::lround(0.02 * (bottom - top))));
  for (size_t k = 0; k < f.strokes.size(); ++k) {
    const auto& pts = f.strokes[k].points;
    if (int(k) == headStroke || pts.empty()) continue;
    ink.ends.push_back({pts.front().x, pts.front().y}), ink.ends.push_back({pts.back().x, pts.back().y});
    std::vector<Vec2> dense{{pts[0].x, pts[0].y}};
    for (size_t i = 1; i < pts.size(); ++i) {
      const Vec2 a{pts[i - 1].x, pts[i - 1].y}, b{pts[i].x, pts[i].y};
      const int n = std::max(1, int(std::ceil(length(b - a))));
      for (int j = 1; j <= n; ++j) dense.push_back(a + (b - a) * (double(j) / n));
    }
    addCorners(dense, cornerSpan, ink.corners);
    const size_t in = std::min<size_t>(12, dense.size() - 1);
    ink.inward.push_back(dense[in]), ink.inward.push_back(dense[dense.size() - 1 - in]);
    strokeOf.push_back(k), strokeOf.push_back(k);
    std::vector<size_t> hairpins;
    addHairpins(dense, cornerSpan, std::min(30.0, 0.08 * (bottom - top)), hairpins);
    for (size_t h : hairpins)
      ink.ends.push_back(dense[h]), ink.inward.push_back(dense[h - std::min<size_t>(12, h)]), strokeOf.push_back(k);
    ink.dense.insert(ink.dense.end(), dense.begin(), dense.end());
  }
  // Covered ends: within 3 px of another stroke's line, 8 px or more from both of that stroke's ends, and
  // running along it (within 25 degrees; an end overshooting across another line is a joint still).
  for (size_t i = 0; i < ink.ends.size(); ++i) {
    bool covered = false;
    const Vec2 e = ink.ends[i], in = e - ink.inward[i];
    for (size_t k = 0; k < f.strokes.size() && !covered; ++k) {
      const auto& pts = f.strokes[k].points;
      if (int(k) == headStroke || k == strokeOf[i] || pts.size() < 2) continue;
      const Vec2 a{pts.front().x, pts.front().y}, b{pts.back().x, pts.back().y};
      if (length(e - a) < 3 || length(e - b) < 3 || distanceToPolyline(pts, e) >= 3) continue;
      double best = 1e300;
      Vec2 dir{0, 0};
      for (size_t j = 1; j < pts.size(); ++j) {
        const Vec2 p{pts[j - 1].x, pts[j - 1].y}, q{pts[j].x, pts[j].y};
        if (const double d = length((p + q) * 0.5 - e); d < best && length(q - p) > 0) best = d, dir = q - p;
      }
      covered = std::abs(in.x * dir.y - in.y * dir.x) < std::sin(25 * M_PI / 180) * length(in) * length(dir);
    }
    ink.covered.push_back(covered);
  }
  if (!ink.dense.empty()) {
    Vec2 lo = ink.dense[0], hi = ink.dense[0];
    for (const Vec2& q : ink.dense)
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)}, hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    ink.cellOrigin = lo;
    ink.cellCols = int((hi.x - lo.x) / InkPoints::kCell) + 1, ink.cellRows = int((hi.y - lo.y) / InkPoints::kCell) + 1;
    ink.cells.resize(size_t(ink.cellCols) * size_t(ink.cellRows));
    for (size_t i = 0; i < ink.dense.size(); ++i) {
      const Vec2 q = ink.dense[i] - lo;
      ink.cells[size_t(int(q.y / InkPoints::kCell)) * size_t(ink.cellCols) + size_t(int(q.x / InkPoints::kCell))]
          .push_back(int(i));
    }
  }
  return ink;
}
// The ink's point nearest p within `within` px (the first of equally near ones), else p.
Vec2 nearestInk(const InkPoints& ink, Vec2 p, double within) {
  Vec2 best = p;
  double d = within * within;
  if (within > 4 * InkPoints::kCell || ink.cells.empty()) {
    for (const Vec2& q : ink.dense)
      if (const double e = dot(q - p, q - p); e < d) d = e, best = q;
    return best;
  }
  const Vec2 a = p - ink.cellOrigin;
  const int x0 = std::max(0, int(std::floor((a.x - within) / InkPoints::kCell))),
            x1 = std::min(ink.cellCols - 1, int(std::floor((a.x + within) / InkPoints::kCell))),
            y0 = std::max(0, int(std::floor((a.y - within) / InkPoints::kCell))),
            y1 = std::min(ink.cellRows - 1, int(std::floor((a.y + within) / InkPoints::kCell)));
  int bestIndex = -1;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int i : ink.cells[size_t(y) * size_t(ink.cellCols) + size_t(x)]) {
        const Vec2 q = ink.dense[size_t(i)];
        if (const double e = dot(q - p, q - p); e < d || (e == d && bestIndex >= 0 && i < bestIndex))
          d = e, best = q, bestIndex = i;
      }
  return best;
}
double arcOfNearest(const std::vector<Vec2>& poly, Vec2 p) {  // arc length of the polyline vertex nearest p
  double arc = 0, bestArc = 0, best = 1e300;
  for (size_t i = 0; i < poly.size(); ++i) {
    if (i) arc += length(poly[i] - poly[i - 1]);
    if (const double d = length(poly[i] - p); d < best) best = d, bestArc = arc;
  }
  return bestArc;
}

// The thinned ink's pixel nearest `want` (canvas); none without ink.
std::optional<cv::Point> nearestSkeletonPixel(const InkSkeleton& sk, const Raster& r, Vec2 want) {
  std::optional<cv::Point> top;
  const cv::Point w = r.toPixel(want);
  double best = 1e300;
  for (int y = 0; y < sk.on.rows; ++y)
    for (int x = 0; x < sk.on.cols; ++x)
      if (const double d = double(x - w.x) * (x - w.x) + double(y - w.y) * (y - w.y); sk.on.at<uchar>(y, x) && d < best)
        best = d, top = cv::Point(x, y);
  return top;
}
// Where the body leaves a loop head: the skeleton pixel nearest the loop's bottom, with 0.75 times its distance
// out from the loop added (a torso bent forward reaches the loop from its side, the ink under the loop then an
// arm's, further out from it). The bottom is straight below the centre, or towards the body's thinned ink on the whole
// (its pixels' mean) where that leans over 10 degrees from straight down (and under 45): a figure leaning forward has
// its neck at the loop's side, and arms held forward pass under the loop's lowest point (label58).
std::optional<cv::Point> loopNeckPixel(const InkSkeleton& sk, const Raster& r, Vec2 centre, double radius) {
  std::vector<cv::Point> on;
  Vec2 sum{0, 0};
  for (int y = 0; y < sk.on.rows; ++y)
    for (int x = 0; x < sk.on.cols; ++x)
      if (sk.on.at<uchar>(y, x)) on.push_back({x, y}), sum = sum + r.toCanvas({x, y});
  Vec2 down{0, 1};
  if (!on.empty()) {
    const Vec2 d = sum * (1.0 / double(on.size())) - centre;
    if (const double l = length(d); l > 1e-9 && d.y > std::cos(M_PI / 4) * l && std::abs(d.x) > std::sin(M_PI / 18) * l)
      down = d * (1 / l);
  }
  const Vec2 bottom = centre + down * radius;
  std::optional<cv::Point> best;
  double bestD = 1e300;
  for (cv::Point p : on) {
    const Vec2 c = r.toCanvas(p);
    if (const double d = length(c - bottom) + 0.75 * std::max(0.0, length(c - centre) - radius); d < bestD)
      bestD = d, best = p;
  }
  return best;
}

double templateLength(const Figure& t, J a, J b) { return length(t.at(a) - t.at(b)); }

// Neck and spine along the torso (arc lengths from the root, px): the neck where the torso enters the head
// circle, at the ink nearest a dot, else at the template's share of the torso; moved to a stroke end on the
// torso below the head (the head's bone drawn as a stroke of its own). The spine at the template's share of
// the neck's, or at a stroke end near it (a body drawn as two strokes, limbs drawn from the chest).
struct TorsoRead {
  double neckAt = 0, spineAt = 0;
};
TorsoRead readTorso(const std::vector<Vec2>& torso, const Head& head, bool dotHead, const InkPoints& ink,
                    const Figure& templ) {
  auto tl = [&](J a, J b) { return templateLength(templ, a, b); };
  const double torsoLength = polyLength(torso);
  const double templNeck = tl(J::root, J::spine) + tl(J::spine, J::neck);
  TorsoRead t;
  t.neckAt = torsoLength * templNeck / std::max(1e-9, templNeck + 2 * tl(J::neck, J::head));
  if (dotHead) {
    t.neckAt = arcOfNearest(torso, nearestInk(ink, *head.centre, 1e9));
  } else if (head.centre) {
    // A hole's ring (the thinned loop the torso goes on round) is where the torso stops nearing the hole's
    // centre, within 1.3 times its radius: a hand or arm inside the loop splits the hole and moves its centre.
    const double w = std::max(2.0, 0.3 * head.radius);
    for (double d = 0; d < torsoLength; d += 0.5) {
      const double from = length(along(torso, d) - *head.centre);
      const bool ring = head.line > 0 && from < 1.3 * head.radius + head.line &&
                        length(along(torso, d + w) - *head.centre) > from - 0.3 * w;
      if (from <= head.radius + head.line + 1.0 || ring) {
        t.neckAt = d;
        break;
      }
    }
  }
  const double spineShare = tl(J::root, J::spine) / std::max(1e-9, templNeck);
  std::vector<double> torsoEnds, bodyEnds;  // bodyEnds: of strokes that run on along the torso
  for (size_t i = 0; i < ink.ends.size(); ++i) {
    const double a = arcOfNearest(torso, ink.ends[i]);
    if (length(along(torso, a) - ink.ends[i]) >= 4) continue;
    const bool runsOn = length(along(torso, arcOfNearest(torso, ink.inward[i])) - ink.inward[i]) < 4;
    if (runsOn && ink.covered[i]) continue;  // one of a sketchy body line's overlapping strokes
    torsoEnds.push_back(a);
    if (runsOn) bodyEnds.push_back(a);
  }
  // (An arm drawn out from the body below the neck ends on the torso too, and leaves it.)
  if (head.centre && !dotHead) {
    double best = -1;
    for (double a : bodyEnds)
      if (a > (spineShare + 0.15) * t.neckAt && a < t.neckAt - 0.08 * torsoLength && a > 0.7 * t.neckAt)
        best = std::max(best, a);
    if (best > 0) t.neckAt = best;
  }
  t.spineAt = t.neckAt * spineShare;
  double nearest = 0.15 * t.neckAt;
  for (double a : torsoEnds)
    if (std::abs(a - t.neckAt * spineShare) < nearest) nearest = std::abs(a - t.neckAt * spineShare), t.spineAt = a;
  return t;
}

// One limb's joints on its path (junction first). The tip is the pen's own stroke end near the path's end
// (thinning eats into a line's end, most on diagonals). The base's expected place: the template's
// junction-to-base length (the junction being the shoulders' or the hips' midpoint) scaled by k, and its
// share of the whole limb, averaged.
struct LimbRead {
  LimbJoints inner;
  Vec2 tip;
};
// baseAt: the base's arc length along the path where the pen marks it (penCornerArc), else the template's.
// across (arms): the unit direction across the body at the chest (perpendicular to the torso), or none. A
// shoulder bone runs across the body, within a shrug of it, or is seen end on: an arm whose line leaves the
// chest steeply downwards (a hanging arm drawn from one point on the body) has its shoulder where it leaves,
// when the ink marks no other place.
// The arc length along `pen` (the pen's own points) of its sharpest turn between `from` and `to` px, where it
// turns by `deg` degrees or more over 5 px either side; none: no such turn.
std::optional<double> penCornerArc(const std::vector<Vec2>& pen, double from, double to, double deg) {
  const double s = 5;
  std::optional<double> at;
  double best = std::cos(deg * M_PI / 180);
  for (double d = std::max(from, s); d <= std::min(to, polyLength(pen) - s); d += 1) {
    const Vec2 p = along(pen, d), a = p - along(pen, d - s), b = along(pen, d + s) - p;
    if (length(a) < 1e-9 || length(b) < 1e-9) continue;
    if (const double c = dot(a, b) / (length(a) * length(b)); c < best) best = c, at = d;
  }
  return at;
}
// The polyline ending at `end`.
std::vector<Vec2> withEnd(std::vector<Vec2> p, Vec2 end) {
  if (p.empty() || length(p.back() - end) > 1e-9) p.push_back(end);
  return p;
}
// A leg drawn as one straight line from the root to the foot (an inverted V: no corner or meeting stroke ends
// mark the hip or the knee; label50) has its hip a little way down the line from the root, halfway between where
// the line has dropped the template's hip drop below the root and the template's root-to-hip length along it
// (drawers differ: the hips at the apex a little apart, or some way down the line), and its knee at the
// template's share of root-to-knee in root-to-knee-to-ankle along the line from the root (the thigh drawn from
// the root, not halfway from the hip on). Where the line bends (over 4% of its length off straight), the fit's
// places stay. The path starts at the root (the thinned legs meet below the apex).
void straightLegJoints(LimbJoints& fit, std::vector<Vec2> path, Vec2 root, const Figure& templ, J base, J mid, J tip,
                       double k, double rasterScale) {
  if (fit.baseFromInk || fit.midFromInk || path.size() < 2) return;
  if (length(path.front() - root) > 1e-9) path.insert(path.begin(), root);
  const double total = polyLength(path), skip = std::min(7 / rasterScale, 0.1 * total);
  if (total < 4 * 7 / rasterScale) return;
  const Vec2 a = along(path, skip), e = path.back(), ae = e - a;
  if (length(ae) < 1e-9) return;
  for (double d = skip; d < total; d += 1) {
    const Vec2 p = along(path, d);
    if (std::abs(ae.x * (a.y - p.y) - (a.x - p.x) * ae.y) / length(ae) > 0.04 * total) return;
  }
  const Vec2 down0 = templ.at(J::root) - templ.at(J::neck);
  if (length(down0) < 1e-9) return;
  const Vec2 down = down0 * (1 / length(down0)), u = ae * (1 / length(ae));
  const double drop = k * dot(templ.at(base) - templ.at(J::root), down),
               reach = k * templateLength(templ, J::root, base);
  const double hipAt = 0.5 * (reach + std::min(reach, drop / std::max(1e-3, dot(u, down))));
  const double toKnee = templateLength(templ, J::root, mid), toAnkle = toKnee + templateLength(templ, mid, tip);
  if (hipAt <= 0 || toAnkle < 1e-9) return;
  fit.base = along(path, hipAt);
  fit.mid = along(path, std::max(hipAt, total * toKnee / toAnkle));
}
LimbRead readLimb(std::vector<Vec2> path, const Figure& templ, J base, J pairBase, J mid, J tip, double k,
                  const InkPoints& ink, const Raster& r, std::optional<Vec2> across = {},
                  std::optional<double> baseAt = {}, bool baseKnown = false) {
  const double rasterScale = 1 / r.unit;
  double nearestEnd = 14 / rasterScale;
  std::optional<Vec2> penEnd;
  for (const Vec2& e : ink.ends)
    if (length(e - path.back()) < nearestEnd) nearestEnd = length(e - path.back()), penEnd = e;
  for (const FreedEnd& e : r.freed)  // a hand or foot pulled back off the stroke it touched ends where the pen did
    if (length(e.cut - path.back()) < nearestEnd) nearestEnd = length(e.cut - path.back()), penEnd = e.pen;
  if (penEnd) path.push_back(*penEnd);
  const Vec2 junction = (templ.at(base) + templ.at(pairBase)) * 0.5;
  const double d0 = length(templ.at(base) - junction), d1 = templateLength(templ, base, mid),
               d2 = templateLength(templ, mid, tip);
  const double total = polyLength(path);
  LimbPrior prior;
  prior.baseAt = 0.5 * (d0 * k + total * d0 / std::max(1e-9, d0 + d1 + d2));
  prior.midRatio = d1 / std::max(1e-9, d1 + d2);
  if (baseAt) prior.baseAt = *baseAt;
  if (across && total > 4 * 7 / rasterScale) {  // (not a stub of a path)
    // The line's direction from past the junction's bend out to where the base would be, where the line runs
    // on straight past there (no bend to mark the base).
    const double skip = std::min(7 / rasterScale, 0.2 * total), out = std::max(prior.baseAt, 2 * skip);
    const double to = std::min(total, 2.5 * out);
    const Vec2 a = along(path, skip), b = along(path, std::min(total, out)), e = along(path, to);
    double bend = 0;
    for (double d = skip; d < to; d += 1) {
      const Vec2 p = along(path, d), ae = e - a;
      bend = std::max(bend, std::abs(ae.x * (a.y - p.y) - (a.x - p.x) * ae.y) / std::max(1e-9, length(ae)));
    }
    if (length(b - a) > 1e-9 && bend < 0.05 * (to - skip)) {
      const Vec2 u = (b - a) * (1 / length(b - a)), down{across->y, -across->x};  // down the body
      const double c = std::abs(dot(u, *across));  // the cosine of its angle to across the body
      const double lo = std::cos(60 * M_PI / 180), hi = std::cos(40 * M_PI / 180);
      // Over 40 degrees from across the body and heading down it (raised, a shoulder may shrug up along the
      // arm), the base moves in towards the junction, all the way from 60 degrees on; a line within 15 degrees
      // of the torso runs along the body, not off it, and is left as it is.
      if (c > std::sin(15 * M_PI / 180) && dot(u, down) > 0)
        prior.straightBaseAt = prior.baseAt * std::clamp((c - lo) / (hi - lo), 0.0, 1.0);
    }
  }
  // Where two strokes' ends meet (a joint drawn bone by bone), the joint is between them: a hurried hand
  // overshoots each line a little, past the other.
  std::vector<Vec2> met, joints;  // joints: where ends meet
  for (const Vec2& e : ink.ends) {
    Vec2 sum{0, 0};
    int count = 0;
    for (const Vec2& f : ink.ends)
      if (length(f - e) < 12) sum = sum + f, ++count;
    met.push_back(sum * (1.0 / count));
    if (count > 1) joints.push_back(met.back());
  }
  // More places where ends meet along the limb than it has inner joints: a sketchy hand's short strokes
  // overlapping along its lines, which say nothing of where the joints are.
  {
    std::vector<Vec2> inner;
    for (const Vec2& c : joints) {
      const double a = arcOfNearest(path, c);
      if (length(along(path, a) - c) > 8 / rasterScale || a < 0.06 * total || a > 0.94 * total) continue;
      if (std::none_of(inner.begin(), inner.end(), [&](Vec2 q) { return length(q - c) < 12; })) inner.push_back(c);
    }
    if (inner.size() > 2) met.clear(), joints.clear();
  }
  LimbJoints fit = fitLimb(path, prior, met, 7 / rasterScale);
  // The pen's own sharp corners on the path, and the places where stroke ends meet beside it (the thinned
  // ink cuts a sharp turn short), are joints: a fitted base or mid within a tenth of the limb of one moves
  // onto it (the fit's smoothing rounds a corner, and a leg drawn from the root turns at the hip inside the
  // stretch where the thinning bends the lines meeting at the root).
  const double baseArc = arcOfNearest(path, fit.base), midArc = arcOfNearest(path, fit.mid);
  double baseBest = 0.1 * total, midBest = 0.1 * total;
  std::optional<Vec2> baseCorner, midCorner;
  // The place and how near the path it must be, px (raster pixels: the thinning cuts a sharp turn by a few).
  std::vector<std::pair<Vec2, double>> pinned;
  for (const Vec2& c : ink.corners) pinned.push_back({c, std::max(4.0, 5 / rasterScale)});
  for (const Vec2& c : joints) pinned.push_back({c, 8 / rasterScale});
  for (const auto& [c, near] : pinned) {
    const double a = arcOfNearest(path, c);
    if (length(along(path, a) - c) > near || a < 0.06 * total || a > 0.94 * total) continue;
    if (std::abs(a - baseArc) < baseBest) baseBest = std::abs(a - baseArc), baseCorner = c;
    if (std::abs(a - midArc) < midBest) midBest = std::abs(a - midArc), midCorner = c;
  }
  if (baseCorner && midCorner && length(*baseCorner - *midCorner) < 1e-9)  // one corner: the nearer joint's
    (baseBest <= midBest ? midCorner : baseCorner).reset();
  if (baseCorner) fit.base = *baseCorner, fit.baseFromInk = true;
  if (midCorner) fit.mid = *midCorner, fit.midFromInk = true;
  // baseKnown: a base whose place the caller knows (both legs on one path: the hips hidden behind each other at
  // the template's drop below the root) and the ink does not mark stays there: the fit's bend where another
  // limb's ink ends beside the path (a hand hanging at the thigh thins into the leg's line) is no joint; the mid
  // then at its share from there.
  if (baseKnown && baseAt && !fit.baseFromInk && *baseAt < total) {
    fit.base = along(path, *baseAt);
    if (!fit.midFromInk) fit.mid = along(path, *baseAt + prior.midRatio * (total - *baseAt));
  }
  // A mid moved onto its corner leaves a base the fit had bent towards that corner (it rounds it with both):
  // where the path from the junction to the mid is straight, the base goes at its expected arc length.
  if (midCorner && !baseCorner) {
    // (From past the junction's bend to short of the corner, which the thinned ink cuts.)
    const double skip = 7 / rasterScale, to = arcOfNearest(path, fit.mid) - 8 / rasterScale;
    const Vec2 a = along(path, skip), b = along(path, to);
    double off = 0;
    for (double d = skip; d < to; d += 1) {
      const Vec2 p = along(path, d), ab = b - a;
      off = std::max(off, std::abs(ab.x * (a.y - p.y) - (a.x - p.x) * ab.y) / std::max(1e-9, length(ab)));
    }
    if (to > skip && off < 0.04 * (to - skip))
      fit.base = along(path, std::min(prior.straightBaseAt >= 0 ? prior.straightBaseAt : prior.baseAt, 0.8 * to)),
      fit.baseFromInk = false;
  }
  return {fit, path.back()};
}

}  // namespace

namespace {
// Junctions: the thinning moves a Y's centre into its stem; the strokes' own
// end there (or a corner, when asked) within `within` px is the joint.
Vec2 penEndNear(const InkPoints& ink, Vec2 p, double within, bool corners = false) {
  const Vec2 from = p;
  for (const auto* set : {&ink.ends, corners ? &ink.corners : &ink.ends})
    for (const Vec2& e : *set)
      if (length(e - from) < within) within = length(e - from), p = e;
  return p;
}

// The chest: where the hands' paths from the root meet (chestPx). An X (arms
// across the body) thins to two Ys; the crossing lies between the junctions
// found from above and below.
Vec2 chestJoint(const Raster& r, const InkPoints& ink, const InkPaths& paths, const std::vector<cv::Point>& hands,
                cv::Point chestPx) {
  Vec2 chest = r.toCanvas(chestPx);
  std::vector<cv::Point> unused;
  const cv::Point fromAbove = paths.meet(hands[0], hands[1], &unused);
  if (std::hypot(fromAbove.x - chestPx.x, fromAbove.y - chestPx.y) < 8 * r.fine)
    chest = (chest + r.toCanvas(fromAbove)) * 0.5;
  return penEndNear(ink, chest, 4 * r.unit);
}

// The cheapest path over the thinned ink from `from` to `to` (pixels from `to` back to `from`), where a step
// onto a pixel of `avoid` costs `weight` times its length: an arm crosses the body but does not run along it.
std::vector<cv::Point> pathAvoiding(const InkSkeleton& sk, cv::Point from, cv::Point to, const cv::Mat& avoid,
                                    double weight) {
  cv::Mat cost(sk.on.size(), CV_64F, cv::Scalar(1e300));
  cv::Mat parent(sk.on.size(), CV_32S, cv::Scalar(-1));
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  cost.at<double>(from) = 0;
  queue.push({0, from.y * sk.on.cols + from.x});
  while (!queue.empty()) {
    const auto [c, id] = queue.top();
    queue.pop();
    const cv::Point p(id % sk.on.cols, id / sk.on.cols);
    if (c > cost.at<double>(p)) continue;
    if (p == to) break;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Point q = p + cv::Point(dx, dy);
        if (!(dx || dy) || !sk.at(q)) continue;
        const double step = (dx && dy ? M_SQRT2 : 1.0) * (avoid.at<uchar>(q) ? weight : 1.0);
        if (c + step < cost.at<double>(q))
          cost.at<double>(q) = c + step, parent.at<int>(q) = id, queue.push({c + step, q.y * sk.on.cols + q.x});
      }
  }
  std::vector<cv::Point> px{to};
  if (parent.at<int>(to) < 0 && to != from) return {};
  while (px.back() != from) {
    const int id = parent.at<int>(px.back());
    px.push_back({id % sk.on.cols, id / sk.on.cols});
  }
  return px;
}

// An arm crossing the body (swung back across it, or folded over it) reaches the torso below the chest:
// its path from the root leaves the torso lower than the other arm's (or both do, lower than where the
// shoulders branch off). Then the chest is where the higher one leaves (or that branch), and each arm's
// path is the one from there that does not run along the torso.
struct ArmPaths {
  cv::Point chest;
  std::vector<cv::Point> path[2];  // hand to chest, per hand; empty: the paths from the root meeting
};
ArmPaths armsAcrossTheBody(const InkSkeleton& sk, const InkPaths& fromRoot, const std::vector<cv::Point>& torsoPx,
                           const std::vector<cv::Point>& hands, cv::Point chestPx, double fine) {
  ArmPaths out{chestPx, {}};
  cv::Mat torso = cv::Mat::zeros(sk.on.size(), CV_8U);
  for (cv::Point p : torsoPx) torso.at<uchar>(p) = 1;
  cv::Point leave[2];
  for (int h = 0; h < 2; ++h) {
    leave[h] = fromRoot.source;
    for (cv::Point p : fromRoot.chain(hands[h]))
      if (torso.at<uchar>(p)) {
        leave[h] = p;
        break;
      }
  }
  const int d0 = fromRoot.dist.at<int>(leave[0]), d1 = fromRoot.dist.at<int>(leave[1]);
  // Both arms folded over the body leave it at the same height, below where the shoulders' ink branches
  // off it: the highest branch on the torso under the neck's tenth of it is then the chest.
  const double margin = 0.15 * double(torsoPx.size());
  std::optional<cv::Point> branch;
  for (size_t i = torsoPx.size() - 1 - torsoPx.size() / 10; i > 0 && !branch; --i)
    if (sk.crossings(torsoPx[i]) > 2) branch = torsoPx[i];
  const bool folded = branch && fromRoot.dist.at<int>(*branch) > std::max(d0, d1) + margin;
  if (std::abs(d0 - d1) < margin && !folded) return out;
  out.chest = folded ? *branch : d0 > d1 ? leave[0] : leave[1];
  cv::circle(torso, out.chest, int(std::lround(4 * fine)), 0, cv::FILLED);
  for (int h = 0; h < 2; ++h) {
    out.path[h] = pathAvoiding(sk, out.chest, hands[h], torso, 25);
    if (out.path[h].empty()) return {chestPx, {}};
  }
  return out;
}
}  // namespace

namespace {
// An arm followed along the pen's own strokes from its hand (the stroke ending nearest `hand`, within
// `within` px), on through strokes whose end meets the one reached (within `joint` px: bones drawn one by
// one), for at most `cap` px: a stroke is continuous where it crosses another, which the thinned ink is not
// (forearms crossed over the chest). Canvas px, from the hand inward; empty when no stroke ends there.
std::vector<Vec2> strokeWalk(const Figure& f, int headStroke, Vec2 hand, double within, double joint, double cap,
                             std::vector<size_t>* strokeEnds = nullptr) {
  auto endOf = [&](size_t k, bool back) {
    const InkPoint& q = back ? f.strokes[k].points.back() : f.strokes[k].points.front();
    return Vec2{q.x, q.y};
  };
  std::vector<bool> used(f.strokes.size(), false);
  // from: where the stroke just walked began (none at the hand): a stroke back there retraces it.
  auto nearestEnd = [&](Vec2 p, double tol, size_t* k, bool* back, std::optional<Vec2> from) {
    bool found = false;
    for (size_t i = 0; i < f.strokes.size(); ++i)
      if (int(i) != headStroke && !used[i] && f.strokes[i].points.size() >= 2)
        for (bool b : {false, true})
          if (const double d = length(endOf(i, b) - p); d < tol) {
            const Vec2 far = endOf(i, !b);
            if (from && length(far - *from) < 0.5 * length(far - endOf(i, b))) continue;
            tol = d, *k = i, *back = b, found = true;
          }
    return found;
  };
  std::vector<Vec2> out;
  size_t k = 0;
  bool back = false;
  double walked = 0;
  if (!nearestEnd(hand, within, &k, &back, std::nullopt)) return out;
  while (walked < cap) {
    used[k] = true;
    const Vec2 start = endOf(k, back);
    const auto& pts = f.strokes[k].points;
    for (size_t i = 0; i < pts.size() && walked < cap; ++i) {
      const InkPoint& q = back ? pts[pts.size() - 1 - i] : pts[i];
      const Vec2 v{q.x, q.y};
      if (!out.empty()) walked += length(v - out.back());
      out.push_back(v);
    }
    if (strokeEnds) strokeEnds->push_back(out.size() - 1);
    if (walked >= cap || !nearestEnd(out.back(), joint, &k, &back, start)) break;
  }
  return out;
}
// Where an arm walked from its hand (strokeWalk) starts, given where it first reached the torso (`cut`): an
// upper arm hanging close along the body (a figure seen from the side, its shoulders a few px off the body
// line) reaches it at a crossing below the shoulder and runs on beside it up to the chest. The walk's highest
// point along the torso within `near` px of it (of those within `near` px as high, the nearest the torso), on
// the same pen stroke and at most `reach` px on from `cut`; the stroke's own end within 2.5 times `near` (an arm
// drawn from the hand toward the body that stops a few px short of it).
size_t armStartAlongTheBody(const std::vector<Vec2>& w, const std::vector<size_t>& strokeEnds, size_t cut,
                            const std::vector<Vec2>& torso, double near, double reach) {
  const auto ownEnd = std::lower_bound(strokeEnds.begin(), strokeEnds.end(), cut);
  const size_t last = ownEnd == strokeEnds.end() ? w.size() - 1 : *ownEnd;
  std::vector<std::pair<size_t, double>> beside{{cut, arcOfNearest(torso, w[cut])}};  // (index, arc on the torso)
  double top = beside[0].second, walked = 0;
  for (size_t i = cut + 1; i <= last && (walked += length(w[i] - w[i - 1])) <= reach; ++i)
    if (const double arc = arcOfNearest(torso, w[i]);
        length(along(torso, arc) - w[i]) < (i == last ? 2.5 : 1) * near)
      beside.push_back({i, arc}), top = std::max(top, arc);
  // (Of the points about as high, the one on the body line: a stroke across the chest runs level from one
  // shoulder to the other.)
  size_t best = cut;
  double off = 1e300;
  for (auto [i, arc] : beside)
    if (const double d = length(along(torso, arc) - w[i]); arc > top - near && d < off) off = d, best = i;
  return best;
}
// Arms crossed over the body: each hand's arm followed along its strokes (strokeWalk) up to its point nearest
// the chest; an arm whose upper part (the fifth of that walk nearest the chest) lies on the other side of the
// chest from its hand is crossed. When both are, and each on the other's side, the sides swap and each
// arm's path is its walk (chest first); else the thinned ink's paths stand.
struct ArmWalks {
  bool crossed = false;
  std::vector<Vec2> path[2];  // per hand (hands[0], hands[1]): chest to hand
};
ArmWalks crossedArms(const Figure& f, int headStroke, const Raster& r, const std::vector<cv::Point>& hands, Vec2 chest,
                     const std::vector<Vec2>& torso, const Figure& templ, double k) {
  ArmWalks out;
  const double limb =
      (length(templ.at(J::l_shoulder) - templ.at(J::l_elbow)) + length(templ.at(J::l_elbow) - templ.at(J::l_wrist))) *
      k;
  const double arm = length(templ.at(J::l_shoulder) - templ.at(J::r_shoulder)) / 2 * k + limb;
  int side[2] = {0, 0};
  for (int h = 0; h < 2; ++h) {
    // (From where the pen ended the hand: one resting on another stroke, a hanging hand on a thigh, is pulled
    // back off it in the raster, by a good part of the forearm: the walk would start at another stroke's end.)
    const Vec2 lineEnd = r.toCanvas(hands[h]);
    Vec2 hand = lineEnd;
    double freedWithin = 14 * r.unit;  // (nearer than any stroke's own end, as readLimb takes the hand)
    for (size_t i = 0; i < f.strokes.size(); ++i)
      if (int(i) != headStroke && !f.strokes[i].points.empty())
        for (const InkPoint& q : {f.strokes[i].points.front(), f.strokes[i].points.back()})
          freedWithin = std::min(freedWithin, length(Vec2{q.x, q.y} - lineEnd));
    for (const FreedEnd& e : r.freed)
      if (length(e.cut - lineEnd) < freedWithin && length(e.pen - e.cut) > 0.25 * limb)
        freedWithin = length(e.cut - lineEnd), hand = e.pen;
    std::vector<size_t> strokeEnds;
    std::vector<Vec2> w = strokeWalk(f, headStroke, hand, 14 * r.unit, 12 * r.unit, 1.5 * arm, &strokeEnds);
    if (w.size() < 3) return {};
    // The arm's start: where the walk first reaches the torso past the forearm (a crossed forearm crosses
    // it on the way), else its point nearest the chest.
    size_t cut = w.size() - 1, nearest = w.size() - 1;
    double walked = 0;
    bool reached = false;
    for (size_t i = 1; i < w.size() && !reached; ++i) {
      if ((walked += length(w[i] - w[i - 1])) <= 0.7 * limb) continue;
      if (length(w[i] - chest) < length(w[nearest] - chest)) nearest = i;
      if (length(along(torso, arcOfNearest(torso, w[i])) - w[i]) < 3 * r.unit) cut = i, reached = true;
    }
    if (reached) cut = armStartAlongTheBody(w, strokeEnds, cut, torso, 3 * r.unit, 0.5 * limb);
    w.resize((reached ? cut : nearest) + 1);
    std::reverse(w.begin(), w.end());
    if (polyLength(w) < 0.5 * arm) return {};
    const Vec2 upper = along(w, 0.2 * polyLength(w));
    side[h] = upper.x > w.front().x ? 1 : -1;
    out.path[h] = w;
  }
  // hands[0] is the canvas right one: crossed, its arm starts on the canvas left and the other's on the right.
  out.crossed = side[0] < 0 && side[1] > 0;
  return out;
}
// The figure with its head's later pieces joined onto its first stroke (a head drawn as two arcs).
Figure withHeadJoined(const Figure& drawn, const DrawnHead& head) {
  Figure joined = drawn;
  for (size_t i = head.strokes.size(); i-- > 1;) {
    const auto& more = joined.strokes[size_t(head.strokes[i])].points;
    auto& first = joined.strokes[size_t(head.stroke)].points;
    first.insert(first.end(), more.begin(), more.end());
    joined.strokes.erase(joined.strokes.begin() + head.strokes[i]);
  }
  return joined;
}

// The figure without the marks drawn at a limb's end: a little circle for a hand, a short stroke for a foot. A
// mark is a stroke of at most 6% of the figure's height across (8 px at least) that touches (within 3 px) the end
// of a stroke three times its size or more, and either loops (a round closed stroke) or leaves that end at 45
// degrees or more to the line (not a sketchy line's last short piece, which runs on along it) with its far half
// clear of other strokes; not the head. The limb then ends where the pen ended it, not at the mark's far side.
// None: no mark.
std::optional<Figure> withoutEndMarks(const Figure& f) {
  double top = 1e300, bottom = -1e300;
  for (const Stroke& s : f.strokes)
    for (const InkPoint& p : s.points) top = std::min(top, p.y), bottom = std::max(bottom, p.y);
  const double most = std::max(8.0, 0.06 * (bottom - top));
  std::vector<bool> mark(f.strokes.size(), false);
  const std::optional<DrawnHead> head = headFromStrokes(f);  // (a small head is no mark)
  for (size_t i = 0; i < f.strokes.size(); ++i) {
    const auto& m = f.strokes[i].points;
    if (m.empty() || (head && std::find(head->strokes.begin(), head->strokes.end(), int(i)) != head->strokes.end()))
      continue;
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (const InkPoint& p : m)
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    const double size = length(hi - lo);
    if (size > most || size < 2) continue;
    // A loop: turning 1.5 times round a half or more, its ends within half its size of each other, round (not a
    // short bone traced there and back).
    double turn = 0;
    for (size_t k = 2; k < m.size(); ++k) {
      const Vec2 a{m[k - 1].x - m[k - 2].x, m[k - 1].y - m[k - 2].y}, b{m[k].x - m[k - 1].x, m[k].y - m[k - 1].y};
      turn += std::abs(std::atan2(a.x * b.y - a.y * b.x, dot(a, b)));
    }
    double area = 0;  // shoelace
    for (size_t k = 0; k < m.size(); ++k) area += m[k].x * m[(k + 1) % m.size()].y - m[(k + 1) % m.size()].x * m[k].y;
    const bool loop = turn > 1.5 * M_PI && std::abs(area) / 2 > 0.4 * (hi.x - lo.x) * (hi.y - lo.y) &&
                      length(Vec2{m.front().x - m.back().x, m.front().y - m.back().y}) < 0.5 * size;
    Vec2 end;  // the line's end it touches
    for (size_t j = 0; j < f.strokes.size() && !mark[i]; ++j) {
      const auto& l = f.strokes[j].points;
      if (j == i || l.size() < 2 || strokeLength(l) < 3 * size) continue;
      for (bool back : {false, true}) {
        const Vec2 e = back ? Vec2{l.back().x, l.back().y} : Vec2{l.front().x, l.front().y};
        if (distanceToPolyline(m, e) > 3) continue;
        Vec2 in = e;  // the line's point 12 px in from its end
        for (size_t k = 0; k < l.size() && length(in - e) < 12; ++k)
          in = back ? Vec2{l[l.size() - 1 - k].x, l[l.size() - 1 - k].y} : Vec2{l[k].x, l[k].y};
        Vec2 far = e;  // the mark's point farthest from the end
        for (const InkPoint& p : m)
          if (length(Vec2{p.x, p.y} - e) > length(far - e)) far = {p.x, p.y};
        const Vec2 along = e - in, off = far - e;
        const bool atAngle =
            length(along) > 0 && length(off) > 0 && dot(along, off) < std::cos(M_PI / 4) * length(along) * length(off);
        if (loop || atAngle) mark[i] = true, end = e;
      }
      // (A short stroke's far half clear of every other stroke, by 6 px: a short bone drawn on its own meets
      // others at both ends.)
      for (size_t k = 0; k < f.strokes.size() && mark[i] && !loop; ++k)
        for (size_t q = 0; q < m.size() && k != i && mark[i]; ++q)
          if (const Vec2 p{m[q].x, m[q].y}; length(p - end) > 0.5 * size)
            mark[i] = distanceToPolyline(f.strokes[k].points, p) >= 6;
    }
  }
  if (std::none_of(mark.begin(), mark.end(), [](bool b) { return b; })) return std::nullopt;
  Figure out = f;
  out.strokes.clear();
  for (size_t i = 0; i < f.strokes.size(); ++i)
    if (!mark[i]) out.strokes.push_back(f.strokes[i]);
  return out;
}

// The figure without the strokes that only draw a line again (a sketchy artist's doubled lines, a bone traced
// twice): a stroke every point of which lies within 4 px of one other stroke as long or longer. The raster merges
// such lines where the figure is drawn large, not where it is small, and their staggered ends are no joints. None:
// no such stroke.
std::optional<Figure> withoutDoubledLines(const Figure& f) {
  std::vector<bool> again(f.strokes.size(), false);
  std::vector<std::pair<Vec2, Vec2>> box;  // per stroke: its points' bounds
  for (const Stroke& s : f.strokes) {
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (const InkPoint& p : s.points)
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    box.push_back({lo, hi});
  }
  const std::optional<DrawnHead> head = headFromStrokes(f);  // (a dot for a head beside the neck stays)
  for (size_t i = 0; i < f.strokes.size(); ++i) {
    const auto& b = f.strokes[i].points;
    if (b.size() < 4 || (head && std::find(head->strokes.begin(), head->strokes.end(), int(i)) != head->strokes.end()))
      continue;
    const double len = strokeLength(b);
    for (size_t j = 0; j < f.strokes.size() && !again[i]; ++j) {
      const auto& a = f.strokes[j].points;
      const auto [lo, hi] = box[j];
      if (j == i || again[j] || a.size() < 4 || strokeLength(a) < len || box[i].first.x < lo.x - 4 ||
          box[i].first.y < lo.y - 4 || box[i].second.x > hi.x + 4 || box[i].second.y > hi.y + 4)
        continue;
      bool all = true;
      for (size_t k = 0; k < b.size() && all; ++k) all = distanceToPolyline(a, {b[k].x, b[k].y}) < 4;
      again[i] = all;
    }
  }
  if (std::none_of(again.begin(), again.end(), [](bool b) { return b; })) return std::nullopt;
  Figure out = f;
  out.strokes.clear();
  for (size_t i = 0; i < f.strokes.size(); ++i)
    if (!again[i]) out.strokes.push_back(f.strokes[i]);
  return out;
}

// The thinned ink's line ends that can be hands and feet.
// relaxed: a head that is a hole in the ink keeps the ends in it that come a long way round too (hands on a
// head drawn in one stroke with the body).
std::vector<cv::Point> limbEnds(const InkPaths& paths, const Raster& r, const Head& head, bool loopHead,
                                const InkPoints& ink, bool relaxed) {
  std::vector<cv::Point> ends = paths.ends;
  // Ends at the head (a head drawn as a stroke, hair) are not limbs; with the loop left out, only those
  // near the neck are (a hand at the head comes a long way round, through the arm).
  std::erase_if(ends, [&](cv::Point e) {
    const Vec2 c = r.toCanvas(e);
    const bool atHead =
        head.centre && length(c - *head.centre) < std::max(1.25 * head.radius, head.radius + 4 * r.unit);
    if (loopHead || (relaxed && head.centre))
      return paths.dist.at<int>(e) < 0.06 * kSide * r.fine ||
             (atHead && paths.dist.at<int>(e) < 2 * head.radius * r.scale);
    if (head.centre) return atHead;
    return paths.dist.at<int>(e) < 0.06 * kSide * r.fine;
  });
  // A line end of the thinned ink with no stroke ending near it is the thinning's (a spur at a sharp
  // corner, where a hand lost in ink it runs beside leaves the arm's corner as its last end).
  std::erase_if(ends, [&](cv::Point e) {
    const Vec2 c = r.toCanvas(e);
    for (const Vec2& p : ink.ends)
      if (length(p - c) < 14 * r.unit) return false;
    for (const FreedEnd& f : r.freed)
      if (length(f.cut - c) < 14 * r.unit) return false;
    return true;
  });
  return ends;
}

// Pen stroke ends the thinned ink lost (a hand resting on the body merges into it), as line ends at the
// thinned ink's pixel nearest them: those away from every line end found and from the ink's top, the
// farthest along the ink first, until there are 4.
void addLostEnds(std::vector<cv::Point>& ends, const InkPaths& paths, const Raster& r, const InkPoints& ink) {
  std::vector<cv::Point> skeleton, lost;
  cv::findNonZero(paths.sk.on, skeleton);
  if (skeleton.empty()) return;
  for (size_t i = 0; i < ink.ends.size(); ++i) {
    const Vec2 e = ink.ends[i];
    if (ink.covered[i] ||
        std::any_of(ends.begin(), ends.end(), [&](cv::Point q) { return length(r.toCanvas(q) - e) < 14 * r.unit; }))
      continue;
    const cv::Point w = r.toPixel(e);
    const cv::Point px = *std::min_element(skeleton.begin(), skeleton.end(), [&](cv::Point a, cv::Point b) {
      return (a - w).dot(a - w) < (b - w).dot(b - w);
    });
    if (paths.dist.at<int>(px) < 0.06 * kSide * r.fine || std::hypot(px.x - w.x, px.y - w.y) > 6 * r.fine) continue;
    if (std::none_of(lost.begin(), lost.end(),
                     [&](cv::Point q) { return std::hypot(q.x - px.x, q.y - px.y) < 6 * r.fine; }))
      lost.push_back(px);
  }
  std::sort(lost.begin(), lost.end(),
            [&](cv::Point a, cv::Point b) { return paths.dist.at<int>(a) > paths.dist.at<int>(b); });
  for (size_t i = 0; i < lost.size() && ends.size() < 4; ++i) ends.push_back(lost[i]);
}

// Of at least 4 line ends: the ankles, the two lowest; the wrists, of the others the two farthest along the
// ink from the head. Each pair with the character's left (the canvas right, front view) first. Where the legs'
// paths would then meet no lower along the ink from the head than the arms' do (a foot kicked up above a
// hand, legs out sideways with an arm down to the ground: a hand taken for a foot puts the root at the chest),
// the lowest pair of ends whose paths meet clearly below the others' is the feet.
std::pair<std::vector<cv::Point>, std::vector<cv::Point>> feetAndHands(std::vector<cv::Point> ends,
                                                                        const InkPaths& paths) {
  std::sort(ends.begin(), ends.end(), [](cv::Point a, cv::Point b) { return a.y > b.y; });
  auto handsOf = [&](const std::vector<cv::Point>& feet) {
    std::vector<cv::Point> rest;
    for (cv::Point e : ends)
      if (e != feet[0] && e != feet[1]) rest.push_back(e);
    std::stable_sort(rest.begin(), rest.end(),
                     [&](cv::Point a, cv::Point b) { return paths.dist.at<int>(a) > paths.dist.at<int>(b); });
    return std::vector<cv::Point>{rest[0], rest[1]};
  };
  // How much farther from the head the feet's paths meet than the hands' do (raster px).
  auto below = [&](const std::vector<cv::Point>& feet, const std::vector<cv::Point>& hands, int& feetMeet) {
    std::vector<cv::Point> unused;
    feetMeet = paths.dist.at<int>(paths.meet(feet[0], feet[1], &unused));
    return feetMeet - paths.dist.at<int>(paths.meet(hands[0], hands[1], &unused));
  };
  std::vector<cv::Point> feet{ends[0], ends[1]}, hands = handsOf(feet);
  int meet = 0;
  if (const int d = below(feet, hands, meet); meet > 0 && std::abs(d) <= 0.2 * meet) {
    double lowest = -1e9;
    for (size_t a = 0; a < ends.size(); ++a)
      for (size_t b = a + 1; b < ends.size(); ++b) {
        const std::vector<cv::Point> f{ends[a], ends[b]}, h = handsOf(f);
        if (int m = 0; below(f, h, m) > 0.3 * m && m > 1.5 * meet && ends[a].y + ends[b].y > lowest)
          lowest = ends[a].y + ends[b].y, feet = f, hands = h;
      }
  }
  if (feet[0].x < feet[1].x) std::swap(feet[0], feet[1]);
  if (hands[0].x < hands[1].x) std::swap(hands[0], hands[1]);
  return {feet, hands};
}
}  // namespace

namespace {
// What an arm reading needs of the figure read so far.
struct ArmContext {
  const Figure& drawing;
  int headStroke;
  const Raster& r;
  const InkSkeleton& sk;
  const InkPaths &paths, &fromRoot;
  const std::vector<cv::Point>& torsoPx;
  const std::vector<Vec2>& torso;
  const InkPoints& ink;
  const Figure& templ;
  double k;  // template lengths to canvas px
  Vec2 root;
  bool extraEnds;
  // Arms already fitted, by their path (the readings of other hands share most arms' paths).
  std::map<std::pair<int, std::vector<std::pair<double, double>>>, LimbRead>* fitted = nullptr;
  bool legsShared = false;  // both legs on one path (readFigure's feet one line end)
};
struct ArmsRead {
  std::array<std::optional<Vec2>, kSketchJointCount> joints;  // the arms' six
  std::array<bool, kSketchJointCount> uncertain{};
  Vec2 chest;
  bool chestOk = false;
  bool walked = false;   // the arms could be followed along their pen strokes (a crossed reading exists)
  bool crossed = false;  // the reading took each arm across the chest
  bool sideView = false;  // seen from the side: the shoulders on the body line
};
// The arm's pixel path (hand first) with a detour out to each line end in `spurs` that branches off it in
// its half nearest the chest and is shorter than a third of it, and back: a shoulder drawn as a sharp V
// thins to a short branch at its tip, which the path from the chest to the hand cuts across.
// tip: the detour's far end, the first taken (the shoulder).
std::vector<cv::Point> withSpurs(const InkPaths& fromRoot, std::vector<cv::Point> px,
                                 const std::vector<cv::Point>& spurs, std::optional<cv::Point>* tip) {
  for (cv::Point u : spurs) {
    std::unordered_map<int, size_t> at;
    for (size_t i = 0; i < px.size(); ++i) at[px[i].y * fromRoot.sk.on.cols + px[i].x] = i;
    std::vector<cv::Point> branch;
    size_t join = 0;
    bool joined = false;
    for (cv::Point p : fromRoot.chain(u)) {
      if (auto it = at.find(p.y * fromRoot.sk.on.cols + p.x); it != at.end()) {
        join = it->second, joined = true;
        break;
      }
      branch.push_back(p);
    }
    if (!joined || branch.empty() || join < px.size() / 2 || 3 * branch.size() > px.size()) continue;
    std::vector<cv::Point> detour(px.begin(), px.begin() + std::ptrdiff_t(join) + 1);
    detour.insert(detour.end(), branch.rbegin(), branch.rend());
    detour.insert(detour.end(), branch.begin(), branch.end());
    detour.insert(detour.end(), px.begin() + std::ptrdiff_t(join), px.end());
    px = detour;
    if (!*tip) *tip = u;
  }
  return px;
}
// What every reading with the same hands shares: the arms' paths over the thinned ink, the chest, the walks
// along the pen strokes.
struct ArmsBasis {
  std::vector<cv::Point> hands;
  ArmPaths arms;
  Vec2 chest;
  ArmWalks walks;
  bool together = false;  // both arms drawn a few px apart all along (seen from the side), each path on to the torso
};
// Both arms drawn a few px apart along their whole length (pushing seen from the side; parted on a finer raster,
// their paths meet out along the arms, not at the chest) are read as both on one path, each from its hand to
// where it joins the torso: the paths from where they meet to the hands over a quarter of the template's arm
// long and within a twentieth of it at each quarter of the way, and their meeting point off the torso (not two
// hands resting together at the hips).
ArmsBasis armsBasis(const ArmContext& c, const std::vector<cv::Point>& hands) {
  std::vector<cv::Point> armL;
  std::unordered_set<int> onTorso;
  for (cv::Point p : c.torsoPx) onTorso.insert(p.y * c.sk.on.cols + p.x);
  auto toTorso = [&](cv::Point hand) {  // from the hand to where it joins the torso
    std::vector<cv::Point> path;
    for (cv::Point p : c.fromRoot.chain(hand)) {
      path.push_back(p);
      if (onTorso.count(p.y * c.sk.on.cols + p.x)) break;
    }
    return path;
  };
  if (hands[0] == hands[1]) {  // both arms on one drawn path (a side view)
    const std::vector<cv::Point> path = toTorso(hands[0]);
    ArmsBasis b{hands, {path.back(), {path, path}}, {}, {}};
    b.chest = penEndNear(c.ink, c.r.toCanvas(path.back()), 4 * c.r.unit);
    return b;
  }
  {
    std::vector<cv::Point> pa, pb;
    const cv::Point m = c.fromRoot.meet(hands[0], hands[1], &pa);
    c.fromRoot.meet(hands[1], hands[0], &pb);
    const std::vector<Vec2> a = canvasPoly(c.r, pa, true), b = canvasPoly(c.r, pb, true);
    const double arm =
        c.k * (templateLength(c.templ, J::l_shoulder, J::l_elbow) + templateLength(c.templ, J::l_elbow, J::l_wrist));
    bool together = a.size() > 1 && b.size() > 1 && arm > 1e-9 && !onTorso.count(m.y * c.sk.on.cols + m.x) &&
                    std::min(polyLength(a), polyLength(b)) > 0.25 * arm;
    for (double q : {0.25, 0.5, 0.75, 1.0})
      together = together && length(along(a, q * polyLength(a)) - along(b, q * polyLength(b))) < 0.05 * arm;
    if (together) {
      const std::vector<cv::Point> l = toTorso(hands[0]), r = toTorso(hands[1]);
      ArmsBasis out{hands, {l.back(), {l, r}}, {}, {}, true};
      out.chest = penEndNear(c.ink, c.r.toCanvas(l.back()), 4 * c.r.unit);
      return out;
    }
  }
  ArmsBasis b{hands,
              armsAcrossTheBody(c.sk, c.fromRoot, c.torsoPx, hands, c.fromRoot.meet(hands[0], hands[1], &armL),
                                c.r.fine),
              {},
              {}};
  b.chest = chestJoint(c.r, c.ink, c.paths, hands, b.arms.chest);
  b.walks = crossedArms(c.drawing, c.headStroke, c.r, hands, b.chest, c.torso, c.templ, c.k);
  return b;
}
// The arm's pen stroke (from the hand) runs merged with the body's in the raster from where its thinned path starts
// (`from`, where the two part) up to where it meets the body's stroke (`meets`): every point of it from the one
// nearest `from` on within 5 px of the standard raster of the body's stroke (the ink's width and the closing's
// there), and that point within as much of `from`. (An arm drawn from the neck hanging beside the body line, as a
// side view's: the thinned ink parts it from the body far down.)
bool mergedWithTheBody(const ArmContext& c, const std::vector<Vec2>& pen, const std::vector<InkPoint>& body,
                       size_t meets, Vec2 from) {
  const double merged = 5 * c.r.unit;
  size_t near = 0;
  for (size_t i = 1; i <= meets; ++i)
    if (length(pen[i] - from) < length(pen[near] - from)) near = i;
  if (length(pen[near] - from) > merged) return false;
  for (size_t i = near; i <= meets; ++i)
    if (distanceToPolyline(body, pen[i]) > merged) return false;
  return true;
}
// An arm drawn as its own pen stroke from the hand to the body line (alone, or with the other arm in one
// stroke through the body): where it leaves the body steeply (a caret, a hanging arm), the thinned ink
// merges it with the body line, so the arm's path over the thinned ink (junction first) starts where they
// part, or runs down the body first. The pen stroke followed from the hand until it first meets the body's
// stroke is the arm as drawn; where that meeting lies near the path's start, it replaces the path. Returns
// where it meets the body (none: the path stands).
std::optional<Vec2> armFromItsStroke(const ArmContext& c, std::vector<Vec2>& poly, Vec2 chest) {
  const Vec2 t = c.root - chest;
  if (poly.size() < 2 || length(t) < 1e-9 || chest.y >= c.root.y) return std::nullopt;
  const Vec2 down = t * (1 / length(t)), from = poly.front(), hand = poly.back();
  const Stroke* own = nullptr;   // the arm's pen stroke: the one with an end at the hand
  const Stroke* body = nullptr;  // the body's: the one nearest the torso along it
  // (At each tenth of the way up, not at its middle alone: an arm hanging beside the body line merges with it in the
  // thinned ink, and the torso's path may run on the arm's stroke there.)
  auto offTorso = [&](const Stroke& st) {
    double d = 0;
    for (double q = 0.1; q < 0.95; q += 0.1)
      d += distanceToPolyline(st.points, along(c.torso, q * polyLength(c.torso)));
    return d;
  };
  // (The thinned ink ends short of the pen's end, most on a short diagonal arm.)
  double ownEnd = std::max({8 * c.r.unit, 0.5 * polyLength(poly), 0.12 * polyLength(c.torso)});
  for (const Stroke& st : c.drawing.strokes) {
    if (st.points.size() < 2) continue;
    const Vec2 a{st.points.front().x, st.points.front().y}, b{st.points.back().x, st.points.back().y};
    if (const double e = std::min(length(a - hand), length(b - hand)); e < ownEnd) ownEnd = e, own = &st;
    if (!body || offTorso(st) < offTorso(*body)) body = &st;
  }
  // (The arm's stroke runs along its path: not another limb's stroke ending near the hand.)
  if (!own || !body || own == body ||
      distanceToPolyline(own->points, along(poly, 0.5 * polyLength(poly))) > 4 * c.r.unit)
    return std::nullopt;
  std::vector<Vec2> pen;  // the stroke from its end at the hand
  for (const InkPoint& q : own->points) pen.push_back({q.x, q.y});
  if (length(pen.back() - hand) < length(pen.front() - hand)) std::reverse(pen.begin(), pen.end());
  size_t meets = pen.size();
  for (size_t i = 0; i < pen.size() && meets == pen.size(); ++i)
    if (distanceToPolyline(body->points, pen[i]) < 3) meets = i;
  // (A stroke drawn from the body line that starts a few px beside it, merged with it in the raster: it meets the
  // body at that end.)
  if (meets == pen.size() && distanceToPolyline(body->points, pen.back()) < 2 / c.r.scale + 3) meets = pen.size() - 1;
  if (meets == pen.size() || meets < 2) return std::nullopt;
  // Where it first meets the body is where it leaves it when it ends there, or runs on from there as the other
  // arm; not where it only crosses the body on its way in to the chest (a forearm across the body).
  const double rest = polyLength(std::vector<Vec2>(pen.begin() + std::ptrdiff_t(meets), pen.end()));
  if (rest > 0.15 * polyLength(poly) && distanceToPolyline(body->points, pen.back()) < 6 * c.r.unit)
    return std::nullopt;
  const Vec2 at = pen[meets];
  // Near the path's start, and the arm leaving steeply down the body from there.
  Vec2 out{0, 0};
  for (size_t k = meets; k-- > 0;)
    if (length(pen[k] - at) >= 0.25 * polyLength(poly) || k == 0) {
      out = pen[k] - at;
      break;
    }
  if ((length(at - from) > 0.2 * polyLength(c.torso) && !mergedWithTheBody(c, pen, body->points, meets, from)) ||
      length(out) < 1e-9 || dot(out, down) < 0.5 * length(out))
    return std::nullopt;
  std::vector<Vec2> arm(pen.begin(), pen.begin() + std::ptrdiff_t(meets) + 1);
  std::reverse(arm.begin(), arm.end());
  poly = arm;
  return at;
}
// An arm drawn as its own stroke from high up the body line (above the template's shoulders' height: from the neck),
// running down beside it merged with it in the raster (armFromItsStroke's `poly`, from where it leaves the body):
// the shoulder bone is seen end on (a side view), so the shoulder is on the arm's stroke where it passes the
// body line's point at the template's shoulders' height (its nearest point, within 5 px of the standard raster), not
// the template's half shoulder width down along it. Its arc length along `poly`; none: not such an arm.
std::optional<double> hangingArmShoulderArc(const ArmContext& c, const std::vector<Vec2>& poly) {
  const Figure& t = c.templ;
  const Vec2 root = t.at(J::root), up = t.at(J::neck) - root;
  const Vec2 shoulders = (t.at(J::l_shoulder) + t.at(J::r_shoulder)) * 0.5;
  if (poly.size() < 2 || dot(up, up) < 1e-9) return std::nullopt;
  const double neck = templateLength(t, J::root, J::spine) + templateLength(t, J::spine, J::neck);
  const double shoulderArc = c.k * neck * dot(shoulders - root, up) / dot(up, up);
  if (shoulderArc <= 0 || shoulderArc >= polyLength(c.torso) || arcOfNearest(c.torso, poly.front()) < shoulderArc)
    return std::nullopt;
  const Vec2 s = along(c.torso, shoulderArc);
  const double at = arcOfNearest(poly, s);
  if (length(along(poly, at) - s) > 5 * c.r.unit || at >= 0.5 * polyLength(poly)) return std::nullopt;
  // (Down beside the body line from where it leaves it, within 15 degrees of it to the shoulder or a quarter of the
  // arm's path, whichever is farther: not a front view's narrow shoulder bone out from the neck.)
  const Vec2 a = poly.front(), b = along(poly, std::max(at, 0.25 * polyLength(poly)));
  const Vec2 torsoDown = along(c.torso, arcOfNearest(c.torso, b)) - along(c.torso, arcOfNearest(c.torso, a));
  if (length(b - a) < 1e-9 || length(torsoDown) < 0.5 * length(b - a) ||
      dot(b - a, torsoDown) < std::cos(15 * M_PI / 180) * length(b - a) * length(torsoDown))
    return std::nullopt;
  return at;
}
// Both arms on one path and both legs on another, a figure seen from the side: the arms' path (junction first)
// started up the torso from where it joins it to the template's shoulders' height (a hanging upper arm merges with
// the body line in the thinned ink), where it joins below that.
void sideViewArmUpTheBody(const ArmContext& c, std::vector<Vec2>& poly) {
  const Figure& t = c.templ;
  const Vec2 root = t.at(J::root), up = t.at(J::neck) - root;
  const Vec2 shoulders = (t.at(J::l_shoulder) + t.at(J::r_shoulder)) * 0.5;
  if (poly.size() < 2 || dot(up, up) < 1e-9) return;
  const double neck = templateLength(t, J::root, J::spine) + templateLength(t, J::spine, J::neck);
  const double shoulderArc = c.k * neck * dot(shoulders - root, up) / dot(up, up);
  const double joinArc = arcOfNearest(c.torso, poly.front());
  if (joinArc >= shoulderArc - 4 * c.r.unit || length(along(c.torso, joinArc) - poly.front()) > 4 * c.r.unit) return;
  std::vector<Vec2> above;
  for (double a = shoulderArc; a > joinArc; a -= 2) above.push_back(along(c.torso, a));
  poly.insert(poly.begin(), above.begin(), above.end());
}
// Arms the thinned ink shows nothing of (a side view standing at rest: both arms hang along the body line and
// merge with it, no hand a line end): both shoulders on the body line at the template's shoulders' height up the
// torso, each arm hanging from there down the body line and on down `leg` (from the root) at the template's upper
// arm and forearm lengths. Every joint of them a guess, marked uncertain.
ArmsRead armsAlongTheBody(const ArmContext& c, const std::vector<Vec2>& leg) {
  ArmsRead out;
  const Figure& t = c.templ;
  const Vec2 root = t.at(J::root), up = t.at(J::neck) - root;
  const Vec2 shoulders = (t.at(J::l_shoulder) + t.at(J::r_shoulder)) * 0.5;
  const double neck = templateLength(t, J::root, J::spine) + templateLength(t, J::spine, J::neck);
  const double shoulderArc =
      dot(up, up) < 1e-9 ? 0
                         : std::clamp(c.k * neck * dot(shoulders - root, up) / dot(up, up), 0.0, polyLength(c.torso));
  std::vector<Vec2> down;  // from the shoulders down the body line and the leg
  for (double a = shoulderArc; a > 0; a -= 2) down.push_back(along(c.torso, a));
  down.push_back(c.root);
  down.insert(down.end(), leg.begin(), leg.end());
  out.chest = down.front();
  out.chestOk = out.chest.y < c.root.y;
  // (A hand hanging a little forward or back ends its pen stroke there, off the body line: the pen ends within
  // 0.3 of the arm's length of the hand's place down the body line and over 3 px off it, the two nearest; the
  // canvas right one the left hand, as in a front view, one alone the hand on its side.)
  const double arm = c.k * (templateLength(t, J::l_shoulder, J::l_elbow) + templateLength(t, J::l_elbow, J::l_wrist));
  const Vec2 hand = along(down, arm);
  std::vector<std::pair<double, Vec2>> near;
  auto offTheBody = [&](Vec2 e) {  // (`down` runs in steps of a px or two)
    return std::all_of(down.begin(), down.end(), [&](Vec2 q) { return length(q - e) > 3; });
  };
  // (Its stroke running up from it as a hanging arm's: over a quarter of the arm's length, its point that far in
  // within 45 degrees of straight up.)
  for (int s = 0; s < int(c.drawing.strokes.size()); ++s) {
    std::vector<Vec2> pen;
    for (const InkPoint& q : c.drawing.strokes[size_t(s)].points) pen.push_back({q.x, q.y});
    if (s == c.headStroke || pen.size() < 2 || polyLength(pen) < 0.25 * arm) continue;
    for (bool front : {true, false}) {
      if (!front) std::reverse(pen.begin(), pen.end());
      const Vec2 e = pen.front(), in = along(pen, 0.25 * arm) - e;
      if (const double d = length(e - hand);
          d < 0.3 * arm && offTheBody(e) && -in.y > 0.7 * length(in) &&
          std::none_of(near.begin(), near.end(), [&](const auto& n) { return length(n.second - e) < 3; }))
        near.push_back({d, e});
    }
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (near.size() >= 2 && std::abs(near[0].second.y - near[1].second.y) > 0.12 * arm) near.resize(1);  // (level)
  std::array<std::optional<Vec2>, 2> ends;  // the left, the right hand's
  if (near.size() >= 2) {
    const bool swap = near[0].second.x < near[1].second.x;
    ends = {near[swap].second, near[!swap].second};
  } else if (near.size() == 1) {
    const Vec2 toward = hand - down.front(), side = near[0].second - hand;
    ends[toward.x * side.y - toward.y * side.x > 0 ? 1 : 0] = near[0].second;  // (y down: the canvas left, right)
  }
  for (bool left : {true, false}) {
    const J base = left ? J::l_shoulder : J::r_shoulder, mid = left ? J::l_elbow : J::r_elbow,
            tip = left ? J::l_wrist : J::r_wrist;
    const double upper = c.k * templateLength(t, base, mid), fore = c.k * templateLength(t, mid, tip);
    out.joints[int(base)] = down.front();
    out.joints[int(mid)] = along(down, upper);
    out.joints[int(tip)] = along(down, upper + fore);
    if (const std::optional<Vec2> e = ends[left ? 0 : 1]) {  // (the elbow at its share of the straight arm)
      out.joints[int(tip)] = *e;
      out.joints[int(mid)] = down.front() + (*e - down.front()) * (upper / std::max(1e-9, upper + fore));
    }
    out.uncertain[int(base)] = out.uncertain[int(mid)] = out.uncertain[int(tip)] = true;
  }
  return out;
}
// Both arms on one path with the legs apart: seen from the side (the shoulders on the body line, where the path
// joins it) where the path from there to the hand is nearer the template's arm than the arm and the shoulders' half
// width together (a front view's arm reaching out, the other hand lost at the chest, runs on to the body line).
bool sideViewArm(const ArmContext& c, const std::vector<Vec2>& poly, J base, J mid, J tip) {
  const Figure& t = c.templ;
  const double arm = c.k * (templateLength(t, base, mid) + templateLength(t, mid, tip));
  const double half = c.k * length(t.at(base) - (t.at(J::l_shoulder) + t.at(J::r_shoulder)) * 0.5);
  const double drawn = polyLength(poly);
  return std::abs(drawn - arm) < std::abs(drawn - arm - half);
}
// The arms read with the basis's hands (canvas right first) as the wrists. crossed: -1, as crossedArms says;
// 0 or 1, each arm across the chest or not (when the strokes could be followed). spurs: line ends that are
// not hands or feet, to be taken into the arms' paths (withSpurs).
ArmsRead readArms(const ArmContext& c, const ArmsBasis& basis, int crossed, const std::vector<cv::Point>& spurs = {}) {
  const Raster& r = c.r;
  const std::vector<cv::Point>& hands = basis.hands;
  const ArmPaths& arms = basis.arms;
  const ArmWalks& walks = basis.walks;
  ArmsRead out;
  out.chest = basis.chest;
  out.chestOk = out.chest.y < c.root.y;
  out.walked = !walks.path[0].empty() && !walks.path[1].empty();
  out.crossed = crossed < 0 ? walks.crossed : out.walked && crossed > 0;
  const double snap = 2.5 * r.unit;
  std::optional<Vec2> leaves;  // where an arm drawn as its own stroke leaves the body (armFromItsStroke)
  for (int h = 0; h < 2; ++h) {
    const bool left = h == 0;  // hands[0], the canvas right one, is the character's left
    std::vector<cv::Point> px;
    if (!arms.path[0].empty())
      px = arms.path[h];
    else
      c.fromRoot.meet(hands[h], hands[1 - h], &px);
    std::optional<cv::Point> shoulderTip;
    std::vector<Vec2> poly = canvasPoly(r, spurs.empty() ? px : withSpurs(c.fromRoot, px, spurs, &shoulderTip), true);
    // (Both arms drawn a few px apart, on one path or all along: the pen's nearest ink alternates between the two
    // arms' strokes, a zigzag that lengthens the path by up to a third; their thinned ink runs midway between them.)
    if (hands[0] != hands[1] && !basis.together)
      for (Vec2& p : poly) p = nearestInk(c.ink, p, snap);
    const J base = left ? J::l_shoulder : J::r_shoulder, mid = left ? J::l_elbow : J::r_elbow,
            tip = left ? J::l_wrist : J::r_wrist;
    // (Walked along the pen, the arm's shoulder is the pen's own turn near the chest, however near: the thinned
    // ink merges a shoulder a few px off the body line with it.)
    std::optional<double> shoulderAt, hanging;  // hanging: hangingArmShoulderArc's
    const double visible = polyLength(poly);  // (of the arm's path before it is started up the body)
    // (Seen from the side, the shoulders are on the body line, not the T-pose's shoulders' width out along the arms.)
    // (Both arms drawn a few px apart all along are seen from the side whatever their length.)
    if ((hands[0] == hands[1] && (c.legsShared || sideViewArm(c, poly, base, mid, tip))) || basis.together)
      sideViewArmUpTheBody(c, poly), shoulderAt = 0.0, out.sideView = true;
    if (out.crossed) {
      poly = walks.path[1 - h];
      const Vec2 junction = (c.templ.at(J::l_shoulder) + c.templ.at(J::r_shoulder)) * 0.5;
      shoulderAt = penCornerArc(poly, 3 * r.unit, 1.2 * c.k * length(c.templ.at(base) - junction), 45);
    } else if (const std::optional<Vec2> at = out.sideView ? std::nullopt : armFromItsStroke(c, poly, out.chest)) {
      leaves = at;
      hanging = hangingArmShoulderArc(c, poly);
      if (hanging) shoulderAt = hanging;
    }
    // Across the body at the chest (the torso from the chest to the root, turned a quarter).
    std::optional<Vec2> across;
    if (const Vec2 t = c.root - out.chest; out.chestOk && !out.crossed && length(t) > 1e-9)
      across = Vec2{-t.y, t.x} * (1 / length(t));
    std::pair<int, std::vector<std::pair<double, double>>> key{h, {{out.chest.x, out.chest.y}}};
    for (const Vec2& p : poly) key.second.push_back({p.x, p.y});
    auto known = c.fitted ? c.fitted->find(key) : decltype(c.fitted->end()){};
    const LimbRead read =
        c.fitted && known != c.fitted->end()
            ? known->second
            : readLimb(poly, c.templ, base, left ? J::r_shoulder : J::l_shoulder, mid, tip, c.k, c.ink, r, across,
                       shoulderAt);
    if (c.fitted) c.fitted->emplace(key, read);
    out.joints[int(base)] = read.inner.base, out.joints[int(mid)] = read.inner.mid, out.joints[int(tip)] = read.tip;
    if (shoulderTip && !out.crossed) out.joints[int(base)] = penEndNear(c.ink, r.toCanvas(*shoulderTip), 8 * r.unit);
    // (Seen from the side, the shoulder stays where the path starts on the body line: the ends of bones drawn one by
    // one meeting beside a hanging upper arm, and the arm's own stroke meeting the body line, are lower.)
    if (out.sideView && !poly.empty()) out.joints[int(base)] = poly.front();
    // (An arm hanging from the neck beside the body line: the shoulder where it passes the template's shoulders'
    // height, whatever pen corners lie near; the elbow at its share from there where the ink marks none.)
    if (hanging) {
      out.joints[int(base)] = along(poly, *hanging);
      const double upper = templateLength(c.templ, base, mid), fore = templateLength(c.templ, mid, tip);
      if (!read.inner.midFromInk && upper + fore > 1e-9)
        out.joints[int(mid)] = along(poly, *hanging + (polyLength(poly) - *hanging) * upper / (upper + fore));
    }
    // (A hanging arm's part off the body line shorter than 0.8 of the template's forearm: the elbow is up in the
    // body line's ink, the forearm's length back from the hand.)
    if (const double fore = c.k * templateLength(c.templ, mid, tip);
        out.sideView && visible < 0.8 * fore && polyLength(poly) > fore)
      out.joints[int(mid)] = along(poly, polyLength(poly) - fore);
    if (!out.chestOk || c.extraEnds)
      out.uncertain[int(base)] = out.uncertain[int(mid)] = out.uncertain[int(tip)] = true;
    if (!read.inner.baseFromInk) out.uncertain[int(base)] = true;
  }
  if (leaves) out.chest = *leaves;
  return out;
}
// The figure's bones in raster px: the torso, the legs and head of `body`, the arms from `arms`' chest.
std::vector<Bone> readingBones(const Raster& r, const StrokeLabelling& body, const ArmsRead& arms) {
  std::vector<Bone> bones;
  auto px = [&](Vec2 c) { return cv::Point2d((c.x - r.origin.x) * r.scale - 0.5, (c.y - r.origin.y) * r.scale - 0.5); };
  auto at = [&](J j) {
    return px(j <= J::r_wrist && j >= J::l_shoulder ? *arms.joints[int(j)] : *body.joints[int(j)]);
  };
  for (auto [a, b] : {std::pair{J::root, J::spine},
                      {J::spine, J::neck},
                      {J::root, J::l_hip},
                      {J::l_hip, J::l_knee},
                      {J::l_knee, J::l_ankle},
                      {J::root, J::r_hip},
                      {J::r_hip, J::r_knee},
                      {J::r_knee, J::r_ankle},
                      {J::l_shoulder, J::l_elbow},
                      {J::l_elbow, J::l_wrist},
                      {J::r_shoulder, J::r_elbow},
                      {J::r_elbow, J::r_wrist}})
    bones.push_back({at(a), at(b)});
  bones.push_back({px(arms.chest), at(J::l_shoulder)}), bones.push_back({px(arms.chest), at(J::r_shoulder)});
  return bones;
}
// The pen's own ink, every stroke whole (the labelling's raster pulls touching ends back), the head's loop
// left out as there.
InkEvidence wholeInk(const Figure& drawing, int headStroke, const Raster& r) {
  cv::Mat whole = cv::Mat::zeros(r.ink.size(), CV_8U);
  for (size_t i = 0; i < drawing.strokes.size(); ++i) {
    if (int(i) == headStroke) continue;
    std::vector<cv::Point> pts;
    for (const InkPoint& q : drawing.strokes[i].points) pts.push_back(r.toPixel({q.x, q.y}));
    if (!pts.empty()) cv::polylines(whole, pts, false, 255, 3, cv::LINE_8);
  }
  return inkEvidence(whole, 2 * r.fine, 6 * r.fine);
}
// Shoulders, elbows, hips and knees moved onto the pen's sharp corners or meeting stroke ends near them,
// where the bones then explain the ink near the joint clearly better (sketch/reading_score.h, within a
// window about the joint) at lengths no farther from the template's: the limb fit smooths a corner that a
// shoulder drawn as a sharp V, or a hurried elbow, makes.
void jointsOntoCorners(StrokeLabelling& out, Vec2 chest, const InkEvidence& evidence, const InkPoints& ink,
                       const Raster& r, const Figure& templ, double k) {
  std::vector<Vec2> places = ink.corners;
  for (size_t i = 0; i < ink.ends.size(); ++i)
    for (size_t j = i + 1; j < ink.ends.size(); ++j)
      if (!ink.covered[i] && !ink.covered[j] && length(ink.ends[i] - ink.ends[j]) < 12)
        places.push_back((ink.ends[i] + ink.ends[j]) * 0.5);
  auto px = [&](Vec2 c) { return cv::Point2d((c.x - r.origin.x) * r.scale - 0.5, (c.y - r.origin.y) * r.scale - 0.5); };
  struct Inner {
    J joint, tip;
    std::optional<J> from;  // none: the chest
  };
  const Inner inner[] = {{J::l_shoulder, J::l_elbow, {}}, {J::l_elbow, J::l_wrist, J::l_shoulder},
                         {J::r_shoulder, J::r_elbow, {}}, {J::r_elbow, J::r_wrist, J::r_shoulder},
                         {J::l_hip, J::l_knee, J::root},  {J::l_knee, J::l_ankle, J::l_hip},
                         {J::r_hip, J::r_knee, J::root},  {J::r_knee, J::r_ankle, J::r_hip}};
  for (const Inner& in : inner) {
    const Vec2 at = *out.joints[int(in.joint)], next = *out.joints[int(in.tip)];
    const Vec2 prev = in.from ? *out.joints[int(*in.from)] : chest;
    const double reach = 0.25 * std::min(length(at - prev), length(next - at));
    const double templPrev =
        in.from ? templateLength(templ, *in.from, in.joint)
                : length(templ.at(in.joint) - (templ.at(J::l_shoulder) + templ.at(J::r_shoulder)) * 0.5);
    const double templNext = templateLength(templ, in.joint, in.tip);
    auto cost = [&](Vec2 x, const Window& w) {
      ArmsRead arms;
      StrokeLabelling moved = out;
      moved.joints[int(in.joint)] = x;
      for (int j = int(J::l_shoulder); j <= int(J::r_wrist); ++j) arms.joints[j] = moved.joints[j];
      arms.chest = chest;
      const double lengths = std::abs(length(x - prev) - templPrev * k) + std::abs(length(next - x) - templNext * k);
      return scoreReading(evidence, readingBones(r, moved, arms), &w).total() + 0.5 * lengths * r.scale;
    };
    const Window window{px(at), (reach + 6 * r.unit) * r.scale};
    const double now = cost(at, window);
    double best = now - 2 * r.fine;
    std::optional<Vec2> to;
    for (const Vec2& p : places)
      if (length(p - at) < reach && length(p - at) > 1e-9)
        if (const double c = cost(p, window); c < best) best = c, to = p;
    if (to) out.joints[int(in.joint)] = *to;
  }
}
// The pairs of hands to read besides the rules' (each canvas right first): two other line ends that are not
// feet, of the five farthest along the ink from the head; and either hand replaced by a hand the thinned ink
// lost (one resting on the other thigh merges into it): a pen stroke end away from every line end of the
// thinned ink and from the ink's top, of the four farthest along the ink.
std::vector<std::vector<cv::Point>> otherHands(const ArmContext& c, const std::vector<cv::Point>& ends,
                                               const std::vector<cv::Point>& feet,
                                               const std::vector<cv::Point>& hands) {
  auto farthestFirst = [&](std::vector<cv::Point>& v, size_t keep) {
    std::sort(v.begin(), v.end(),
              [&](cv::Point a, cv::Point b) { return c.paths.dist.at<int>(a) > c.paths.dist.at<int>(b); });
    v.resize(std::min(v.size(), keep));
  };
  std::vector<std::vector<cv::Point>> pairs;
  auto add = [&](cv::Point a, cv::Point b) {
    std::vector<cv::Point> h{a, b};
    if (h[0].x < h[1].x) std::swap(h[0], h[1]);
    if (h != hands) pairs.push_back(h);
  };
  std::vector<cv::Point> rest;
  for (cv::Point e : ends)
    if (e != feet[0] && e != feet[1]) rest.push_back(e);
  farthestFirst(rest, 5);
  for (size_t i = 0; i < rest.size(); ++i)
    for (size_t j = i + 1; j < rest.size(); ++j) add(rest[i], rest[j]);
  std::vector<cv::Point> skeleton, hidden;
  cv::findNonZero(c.sk.on, skeleton);
  for (size_t i = 0; i < c.ink.ends.size() && !skeleton.empty(); ++i) {
    const Vec2 e = c.ink.ends[i];
    if (c.ink.covered[i] ||
        std::any_of(ends.begin(), ends.end(), [&](cv::Point q) { return length(c.r.toCanvas(q) - e) < 14 * c.r.unit; }))
      continue;
    const cv::Point w = c.r.toPixel(e);
    const cv::Point px = *std::min_element(skeleton.begin(), skeleton.end(), [&](cv::Point a, cv::Point b) {
      return (a - w).dot(a - w) < (b - w).dot(b - w);
    });
    // (Not the ink's top, where the paths start: a head drawn as a line, with no loop, ends there.)
    if (c.paths.dist.at<int>(px) < 0.06 * kSide * c.r.fine || std::hypot(px.x - w.x, px.y - w.y) > 4 * c.r.fine)
      continue;
    if (std::none_of(hidden.begin(), hidden.end(),
                     [&](cv::Point q) { return std::hypot(q.x - px.x, q.y - px.y) < 6 * c.r.fine; }))
      hidden.push_back(px);
  }
  farthestFirst(hidden, 4);
  for (cv::Point e : hidden) add(e, hands[1]), add(hands[0], e);
  return pairs;
}
// The arms' bones against the template's lengths: half the sum of their differences, raster px (a reading
// whose bones are nearer the template's lengths is the likelier one).
double armLengthsOff(const ArmContext& c, const ArmsRead& a) {
  double off = 0;
  for (auto [x, y] : {std::pair{J::l_shoulder, J::l_elbow},
                      {J::l_elbow, J::l_wrist},
                      {J::r_shoulder, J::r_elbow},
                      {J::r_elbow, J::r_wrist}})
    off += std::abs(length(*a.joints[int(x)] - *a.joints[int(y)]) - templateLength(c.templ, x, y) * c.k);
  return 0.5 * off * c.r.scale;
}
// Of the readings of the arms (the rules' hands or another pair, otherHands; each arm as the thinned ink runs,
// followed across the chest along its pen strokes, or out to a sharp shoulder's tip, withSpurs), the one that
// explains the ink best (sketch/reading_score.h) at bone lengths nearest the template's: the rules' unless
// another does clearly better. Only where the rules' reading leaves ink unexplained.
ArmsRead bestArms(const ArmContext& c, const InkEvidence& evidence, const StrokeLabelling& body,
                  const std::vector<cv::Point>& ends, const std::vector<cv::Point>& feet,
                  const std::vector<cv::Point>& hands) {
  const ArmsBasis rulesBasis = armsBasis(c, hands);
  const ArmsRead rules = readArms(c, rulesBasis, -1);
  // (The ink alone cannot tell a hand from a sharp shoulder, or a crossing from an elbow: the bones' lengths too.)
  const ReadingScore rulesInk = scoreReading(evidence, readingBones(c.r, body, rules));
  // (On sets 1-5 of tests/sketch/test_sketch_labelling.cpp another reading won only where over 6% of the
  // ink was unexplained, on 22 of 340 figures; each reading costs a limb fit per arm. The ink's length, raster
  // px: its pixels over its width, 3.)
  if (rulesInk.total() < std::max(3 * c.r.fine, 0.05 * double(evidence.ink.size()) / 3)) return rules;
  const double first = rulesInk.total() + armLengthsOff(c, rules);
  ArmsRead best = rules;
  double bestScore = first;
  auto consider = [&](const ArmsRead& a) {
    // (Front view: the character's left shoulder is on the canvas right, crossed arms or not.)
    if (a.joints[int(J::l_shoulder)]->x < a.joints[int(J::r_shoulder)]->x) return;
    const double s = scoreReading(evidence, readingBones(c.r, body, a)).total() + armLengthsOff(c, a);
    if (s < bestScore) bestScore = s, best = a;
  };
  auto variants = [&](const ArmsRead& a, const ArmsBasis& b) {
    if (a.walked) consider(readArms(c, b, a.crossed ? 0 : 1));
    std::vector<cv::Point> unused;  // line ends that are neither these hands nor feet
    for (cv::Point e : ends)
      if (std::find(b.hands.begin(), b.hands.end(), e) == b.hands.end() && e != feet[0] && e != feet[1])
        unused.push_back(e);
    if (!unused.empty()) consider(readArms(c, b, 0, unused));
  };
  variants(rules, rulesBasis);
  for (const std::vector<cv::Point>& h : otherHands(c, ends, feet, hands)) {
    const ArmsBasis b = armsBasis(c, h);
    const ArmsRead a = readArms(c, b, -1);
    consider(a);
    variants(a, b);
  }
  return bestScore > first - std::max(0.03 * first, 3 * c.r.fine) ? rules : best;
}
// An arm read the wrong way round: its hand lost in the body's ink (a far arm hanging along the body in a
// three-quarter view), the short stub its upper arm leaves beside the neck is the one line end it has and was
// taken for the hand, the arm read short and upward from a shoulder in the body line. Such an arm (its bones
// together under 0.6 of the template's arm, the hand within 45 degrees of straight above the shoulder) is read
// again from that line end, followed along its pen strokes (strokeWalk): the shoulder the walk's point farthest
// off the body line in its first 0.4 of the template's arm, the hand the stroke end nearest the arm's length on
// from there (0.75 to 1.3 of it, over half the arm below the shoulder: hanging), the elbow at its share there;
// taken where the arms then explain the ink with bones nearer the template's lengths clearly better (3%), the arm
// marked uncertain.
ArmsRead armTurnedRound(const ArmContext& c, const InkEvidence& evidence, const StrokeLabelling& body, ArmsRead arms) {
  auto score = [&](const ArmsRead& a) {
    return scoreReading(evidence, readingBones(c.r, body, a)).total() + armLengthsOff(c, a);
  };
  for (bool left : {true, false}) {
    const J s = left ? J::l_shoulder : J::r_shoulder, e = left ? J::l_elbow : J::r_elbow;
    const J w = left ? J::l_wrist : J::r_wrist;
    if (!arms.joints[int(s)] || !arms.joints[int(e)] || !arms.joints[int(w)]) continue;
    const Vec2 S = *arms.joints[int(s)], E = *arms.joints[int(e)], W = *arms.joints[int(w)];
    const double upper = templateLength(c.templ, s, e) * c.k, arm = upper + templateLength(c.templ, e, w) * c.k;
    if (arm < 1e-9 || length(S - E) + length(E - W) > 0.6 * arm || S.y - W.y < 0.7 * length(S - W)) continue;
    std::vector<size_t> ends;
    const std::vector<Vec2> walk =
        strokeWalk(c.drawing, c.headStroke, W, 14 * c.r.unit, 12 * c.r.unit, 1.5 * arm, &ends);
    if (walk.size() < 2) continue;
    std::vector<double> arc(walk.size(), 0);
    for (size_t i = 1; i < walk.size(); ++i) arc[i] = arc[i - 1] + length(walk[i] - walk[i - 1]);
    auto offTorso = [&](Vec2 p) {
      double d = 1e300;
      for (size_t i = 1; i < c.torso.size(); ++i) {
        const Vec2 a = c.torso[i - 1], ab = c.torso[i] - a;
        const double t = std::clamp(dot(p - a, ab) / std::max(1e-9, dot(ab, ab)), 0.0, 1.0);
        d = std::min(d, length(p - (a + ab * t)));
      }
      return d;
    };
    size_t sh = 0;  // the shoulder: the walk's point farthest off the body line in its first 0.4 of the arm
    for (size_t i = 1; i < walk.size() && arc[i] < 0.4 * arm; ++i)
      if (offTorso(walk[i]) > offTorso(walk[sh])) sh = i;
    std::optional<size_t> hand;
    for (size_t i : ends) {
      const double a = arc[i] - arc[sh];
      if (a > 0.75 * arm && a < 1.3 * arm && walk[i].y - walk[sh].y > 0.5 * arm &&
          (!hand || std::abs(a - arm) < std::abs(arc[*hand] - arc[sh] - arm)))
        hand = i;
    }
    if (!hand) continue;
    ArmsRead turned = arms;
    const std::vector<Vec2> path(walk.begin() + long(sh), walk.begin() + long(*hand) + 1);
    turned.joints[int(s)] = walk[sh], turned.joints[int(w)] = walk[*hand];
    turned.joints[int(e)] = along(path, (arc[*hand] - arc[sh]) * upper / arm);
    const double before = score(arms), after = score(turned);
    if (after < before - std::max(0.03 * before, 3 * c.r.fine)) {
      arms = turned;
      for (J j : {s, e, w}) arms.uncertain[int(j)] = true;
    }
  }
  return arms;
}
// The figure with each limb drawn as a tube (two lines side by side, a few px apart, along their whole length: an
// arm's outline open at both ends) as the one line between them. Two strokes of about the same length (within a
// third, and 15% of the figure's height or more: not a sketchy hand's short strokes), neither the head's, every
// point of each within `width` px of the other (5% of the figure's height, 16 px at most) but clear of it by 2 px
// (not an arm folded at the elbow, its two bones meeting there) and 3 px from it on average (nearer is a line
// drawn again, withoutDoubledLines), become their midline. None: no tube.
std::optional<Figure> withTubesAsLines(const Figure& f) {
  double top = 1e300, bottom = -1e300;
  for (const Stroke& s : f.strokes)
    for (const InkPoint& p : s.points) top = std::min(top, p.y), bottom = std::max(bottom, p.y);
  const double width = std::min(16.0, 0.05 * (bottom - top));
  if (width < 5) return std::nullopt;
  std::vector<int> partner(f.strokes.size(), -1);
  auto alongside = [&](const std::vector<InkPoint>& a, const std::vector<InkPoint>& b, double& mean) {
    double sum = 0;
    int n = 0;
    for (size_t k = 0; k < a.size(); k += 3, ++n) {  // (every third point: a pen's samples are ~3 px apart)
      const double d = distanceToPolyline(b, {a[k].x, a[k].y});
      if (d > width || d < 2) return false;
      sum += d;
    }
    mean = sum / std::max(1, n);
    return true;
  };
  for (size_t i = 0; i < f.strokes.size(); ++i) {
    const auto& a = f.strokes[i].points;
    if (a.size() < 4 || partner[i] >= 0) continue;
    for (size_t j = i + 1; j < f.strokes.size() && partner[i] < 0; ++j) {
      const auto& b = f.strokes[j].points;
      if (b.size() < 4 || partner[j] >= 0) continue;
      const double la = strokeLength(a), lb = strokeLength(b);
      if (la > 1.33 * lb || lb > 1.33 * la || std::min(la, lb) < 0.15 * (bottom - top)) continue;
      auto d = [](const InkPoint& p, const InkPoint& q) { return std::hypot(p.x - q.x, p.y - q.y); };
      if (std::max(d(a.front(), b.front()), d(a.back(), b.back())) > width &&
          std::max(d(a.front(), b.back()), d(a.back(), b.front())) > width)
        continue;  // (a tube's ends side by side, either way round)
      double ab = 0, ba = 0;
      if (alongside(a, b, ab) && alongside(b, a, ba) && ab + ba >= 6) partner[i] = int(j), partner[j] = int(i);
    }
  }
  if (std::all_of(partner.begin(), partner.end(), [](int p) { return p < 0; })) return std::nullopt;
  if (const std::optional<DrawnHead> head = headFromStrokes(f))  // (looked for only once a tube is found)
    for (int h : head->strokes)
      if (partner[size_t(h)] >= 0) partner[size_t(partner[size_t(h)])] = -1, partner[size_t(h)] = -1;
  if (std::all_of(partner.begin(), partner.end(), [](int p) { return p < 0; })) return std::nullopt;
  Figure out = f;
  out.strokes.clear();
  for (size_t i = 0; i < f.strokes.size(); ++i) {
    if (partner[i] < 0) {
      out.strokes.push_back(f.strokes[i]);
      continue;
    }
    if (partner[i] < int(i)) continue;
    const auto& b = f.strokes[size_t(partner[i])].points;
    Stroke mid = f.strokes[i];
    for (InkPoint& p : mid.points) {  // halfway to the other line's nearest point
      double best = 1e300;
      Vec2 near{p.x, p.y};
      for (size_t k = 1; k < b.size(); ++k) {
        const Vec2 u{b[k - 1].x, b[k - 1].y}, v{b[k].x, b[k].y}, d = v - u;
        const double l2 = d.x * d.x + d.y * d.y;
        const double t = l2 > 0 ? std::clamp(((p.x - u.x) * d.x + (p.y - u.y) * d.y) / l2, 0.0, 1.0) : 0;
        const Vec2 q = u + d * t;
        if (const double e = length(q - Vec2{p.x, p.y}); e < best) best = e, near = q;
      }
      p.x = (p.x + near.x) / 2, p.y = (p.y + near.y) / 2;
    }
    out.strokes.push_back(mid);
  }
  return out;
}

// The drawing as the labelling reads it, and its head: strokes that only draw a line again and marks at a limb's
// end left out, a head drawn in pieces joined into its first stroke (relaxed >= 2: no drawn loop taken for the
// head where other ink rises above it), a torso drawn as an outline read as a stick figure's lines there
// (sketch/outlined_torso.h).
struct ReadDrawing {
  Figure drawing;
  std::optional<DrawnHead> head;  // its `stroke` indexes `drawing`
};
ReadDrawing readDrawing(const Figure& pen, const Figure& templ, int relaxed) {
  const std::optional<Figure> single = withoutDoubledLines(pen);
  const std::optional<Figure> lines = withTubesAsLines(single ? *single : pen);
  const Figure& drawn = lines ? *lines : single ? *single : pen;
  const std::optional<Figure> unmarked = withoutEndMarks(drawn);  // a hand's circle, a foot's stroke
  ReadDrawing out{unmarked ? *unmarked : drawn, std::nullopt};
  out.head = headFromStrokes(out.drawing);
  std::optional<DrawnHead>& head = out.head;
  if (relaxed >= 2 && head && !head->dot)
    for (size_t i = 0; i < out.drawing.strokes.size() && head; ++i)
      if (std::find(head->strokes.begin(), head->strokes.end(), int(i)) == head->strokes.end())
        for (const InkPoint& q : out.drawing.strokes[i].points)
          if (q.y < head->centre.y - 2 * head->radius) {
            head.reset();
            break;
          }
  if (head && head->strokes.size() > 1) out.drawing = withHeadJoined(out.drawing, *head);
  if (head && !head->dot) {
    DrawnHead one = *head;
    one.strokes = {one.stroke};  // (its pieces joined into its first stroke)
    if (std::optional<Figure> lines = withOutlinedTorsoAsLines(out.drawing, one, templ)) out.drawing = *lines;
  }
  return out;
}
}  // namespace

// What every reading of one drawing shares: the drawing as read, its raster, thinned ink, paths from the head, pen
// points, ink evidence, head and line ends.
struct FigureInk {
  const Figure& drawing;
  const Figure* template_;  // as given to labelStrokes
  const Figure& templ;      // the one used (the standard figure without a labelled template)
  int relaxed;
  const Raster& r;
  const InkSkeleton& sk;
  const InkPaths& paths;
  const InkPoints& ink;
  const InkEvidence& evidence;
  const Head& head;
  bool loopHead, dotHead;
  int headStroke;  // the head's loop left out of the raster, else -1
  const std::vector<cv::Point>& ends;
};

// The pen's own line of a leg from the root to the foot: the stroke that ends at the foot (within 8 px of the
// standard raster) and passes within 2.5 px of the root, from its point nearest the root on; none: no such stroke.
// above (optional): the length of that stroke's line before its point nearest the root (canvas px).
std::optional<std::vector<Vec2>> penLeg(const FigureInk& f, Vec2 root, Vec2 foot, double* above = nullptr) {
  const double unit = f.r.unit;
  for (size_t s = 0; s < f.drawing.strokes.size(); ++s) {
    std::vector<Vec2> p;
    for (const InkPoint& q : f.drawing.strokes[s].points) p.push_back({q.x, q.y});
    if (int(s) == f.headStroke || p.size() < 2) continue;
    if (length(p.front() - foot) < length(p.back() - foot)) std::reverse(p.begin(), p.end());
    if (length(p.back() - foot) > 8 * unit) continue;
    size_t from = 0;
    for (size_t i = 1; i < p.size(); ++i)
      if (length(p[i] - root) < length(p[from] - root)) from = i;
    if (length(p[from] - root) > 2.5 * unit || polyLength(p) - arcOfNearest(p, p[from]) < 20 * unit) continue;
    std::vector<Vec2> leg{root};
    leg.insert(leg.end(), p.begin() + long(from) + 1, p.end());
    if (above) *above = arcOfNearest(p, p[from]);
    return leg;
  }
  return std::nullopt;
}

// A leg drawn as its own stroke from a point on the body line (the body drawn on into the other leg in one
// stroke): the two lines part at a narrow angle, and the thinned ink runs them together below where the pen
// parted them. The index along meetChain (from where the legs' paths meet up the torso) of that stroke's start,
// where its other end is at a foot, its start is on the chain's lower third, farther from where the paths meet
// than the root snaps to a pen end, and the other foot's pen line also runs from there (penLeg); 0: none. A start
// on the chain's lower half beyond its third (a torso short for the legs: the narrow fork's merged stem is then a
// larger share of the chain) is taken only where the other leg's pen line is the body line drawn on into it (its
// stroke running on up the chain from there) and both pen lines pass within the ink's merging width of where the
// paths meet (the stem the thinning ran them into: not a line drawn elsewhere that reaches a foot).
size_t legStrokeStart(const FigureInk& f, const std::vector<cv::Point>& meetChain, const std::vector<cv::Point>& feet) {
  const Raster& r = f.r;
  size_t best = 0;
  for (size_t s = 0; s < f.drawing.strokes.size(); ++s) {
    const std::vector<InkPoint>& pts = f.drawing.strokes[s].points;
    if (int(s) == f.headStroke || pts.size() < 2) continue;
    for (bool fromFront : {true, false}) {
      const InkPoint &a = fromFront ? pts.front() : pts.back(), &b = fromFront ? pts.back() : pts.front();
      const Vec2 start{a.x, a.y}, end{b.x, b.y};
      if (std::none_of(feet.begin(), feet.end(), [&](cv::Point p) { return length(r.toCanvas(p) - end) < 8 * r.unit; }))
        continue;
      // (Beyond where the root snaps to a pen end anyway: readFigure's penEndNear.)
      if (length(r.toCanvas(meetChain[0]) - start) < 8 * r.unit) continue;
      // (The nearest chain pixel on the lower third, and on the lower half: the latter where it is farther up.)
      double nearest = 2.5 * r.unit, nearestLow = nearest;
      size_t at = 0, atLow = 0;
      for (size_t i = 1; double(i) < meetChain.size() / 2.0; ++i)
        if (const double d = length(r.toCanvas(meetChain[i]) - start); d < nearest) {
          nearest = d, at = i;
          if (double(i) < meetChain.size() / 3.0) nearestLow = d, atLow = i;
        }
      // (And the other leg's pen line from there too: the body line drawn on into it, or a stroke of its own;
      // not a leg drawn from the foot inward past the root, over the body line's end.)
      const Vec2 other = r.toCanvas(feet[length(r.toCanvas(feet[0]) - end) < length(r.toCanvas(feet[1]) - end)]);
      if (at != atLow) {  // (the ink's width and its closing, raster px: rasterize)
        double above = 0;
        const std::optional<std::vector<Vec2>> otherLeg = penLeg(f, start, other, &above);
        std::vector<InkPoint> line;
        if (otherLeg)
          for (const Vec2& q : *otherLeg) line.push_back({q.x, q.y});
        const Vec2 meet = r.toCanvas(meetChain[0]);
        const double merging = 6 / r.scale;
        if (!otherLeg || above < 8 * r.unit || distanceToPolyline(pts, meet) > merging ||
            distanceToPolyline(line, meet) > merging)
          at = atLow;
      }
      if (at && penLeg(f, start, other)) best = std::max(best, at);
    }
  }
  return best;
}

// Both feet one line end (a side view's legs drawn a few px apart merge in the thinned ink): the index up the path
// from that end where the root is, nothing in the ink marking it, at the template's share of the leg in the leg and
// torso together, the path counted up to where it nears the head (its whole length without a head found).
size_t sharedLegsRootAt(const FigureInk& f, const std::vector<cv::Point>& chain) {
  auto tl = [&](J a, J b) { return templateLength(f.templ, a, b); };
  const double leg = 0.5 * tl(J::root, J::l_hip) + tl(J::l_hip, J::l_knee) + tl(J::l_knee, J::l_ankle);
  const double torso = tl(J::root, J::spine) + tl(J::spine, J::neck);
  std::vector<double> arc{0};
  size_t top = chain.size() - 1;
  for (size_t i = 1; i < chain.size(); ++i) {
    const Vec2 c = f.r.toCanvas(chain[i]);
    arc.push_back(arc.back() + length(c - f.r.toCanvas(chain[i - 1])));
    if (f.head.centre && length(c - *f.head.centre) < 1.15 * f.head.radius + 2 * f.r.unit) {
      top = i;
      break;
    }
  }
  const double want = arc[top] * leg / std::max(1e-9, leg + torso);
  size_t at = 0;
  while (at + 1 <= top && arc[at] < want) ++at;
  return at;
}

// The template the arms are read against. Without a labelled template, nothing in the ink marks the shoulders of
// arms held out level: a person reads their width against the arms' reach and the head, so the standard figure's
// shoulders are narrowed where both the hands reach less far from the body line and the drawn head is smaller than
// its own do for the torso, by the lesser of the two (the elbow kept at its share of the arm). `torso`: the body
// line read from the root up; `neck` its neck; k the template's scale.
Figure armsTemplate(const FigureInk& f, const std::vector<cv::Point>& hands, const std::vector<Vec2>& torso, Vec2 neck,
                    double k) {
  const Figure& templ = f.templ;
  Figure armsTempl = templ;
  if (!(f.template_ && labelled(*f.template_)) && hands.size() == 2 && hands[0] != hands[1] && k > 1e-9) {
    auto tl = [&](J a, J b) { return templateLength(templ, a, b); };
    const double torsoLength = polyLength(torso);
    double reach = 0;
    bool level = true;
    for (cv::Point h : hands) {
      const Vec2 c = f.r.toCanvas(h);
      double d = 1e300;
      for (const Vec2& q : torso) d = std::min(d, length(q - c));
      reach += 0.5 * d, level = level && std::abs(c.y - neck.y) < 0.3 * torsoLength;
    }
    const double standard = 0.5 * (std::abs((templ.at(J::l_wrist) - templ.at(J::neck)).x) +
                                   std::abs((templ.at(J::r_wrist) - templ.at(J::neck)).x));
    const double headShare = f.head.centre ? f.head.radius / std::max(1e-9, k * tl(J::neck, J::head)) : 1;
    if (const double share = std::max(headShare, reach / std::max(1e-9, k * standard)); level && share < 1)
      for (bool left : {true, false}) {  // (the elbow kept at its share of the arm from the shoulder to the wrist)
        const J sh = left ? J::l_shoulder : J::r_shoulder, el = left ? J::l_elbow : J::r_elbow,
                wr = left ? J::l_wrist : J::r_wrist;
        const Vec2 in{(1 - share) * (templ.at(sh) - templ.at(J::neck)).x, 0}, to = templ.at(sh) - in;
        const double upper = tl(sh, el) / std::max(1e-9, tl(sh, el) + tl(el, wr));
        armsTempl.set(sh, to), armsTempl.set(el, to + (templ.at(wr) - to) * upper);
      }
  }
  return armsTempl;
}

// The figure read with these feet and hands (each canvas right first), its root `at` pixels up the torso's path
// from where the legs' paths meet (0: there), the legs running up to it along that path. score (optional): how
// well it explains the ink (sketch/reading_score.h) at the template's lengths, raster px. quick: the arms as the
// rules read them, no other reading of them tried (bestArms).
StrokeLabelling readFigure(const FigureInk& f, const std::vector<cv::Point>& feet, const std::vector<cv::Point>& hands,
                           size_t at, StrokeLabelling out, double* score, bool quick = false) {
  const Raster& r = f.r;
  const InkPoints& ink = f.ink;
  const Head& head = f.head;
  const Figure& templ = f.templ;
  std::vector<cv::Point> unused;
  const std::vector<cv::Point> meetChain = f.paths.chain(f.paths.meet(feet[0], feet[1], &unused));
  const bool sharedLegs = feet[0] == feet[1];
  const size_t legStroke = at == 0 && !sharedLegs ? legStrokeStart(f, meetChain, feet) : 0;
  if (legStroke) at = legStroke;
  if (sharedLegs && at == 0) at = sharedLegsRootAt(f, meetChain);
  at = std::min(at, meetChain.size() - 1);
  const cv::Point rootPx = meetChain[at];
  const std::vector<cv::Point> torsoPx(meetChain.begin() + long(at), meetChain.end());
  // The arms' paths towards the root (not the head's top: an arm touching a big head goes round it).
  const InkPaths fromRoot(f.sk, rootPx);
  const double snap = 2.5 * r.unit;  // raster pixels back onto the pen's own line
  auto onInk = [&](std::vector<Vec2> poly) {
    for (Vec2& p : poly) p = nearestInk(ink, p, snap);
    return poly;
  };
  // The torso: from the root up to the head's top.
  std::vector<Vec2> torso = onInk(canvasPoly(r, torsoPx, false));
  if (f.loopHead) torso.push_back(*head.centre);  // on up into the loop left out of the raster
  const double torsoLength = polyLength(torso);

  auto tl = [&](J a, J b) { return templateLength(templ, a, b); };
  const TorsoRead torsoRead = readTorso(torso, head, f.dotHead, ink, templ);
  const double neckAt = torsoRead.neckAt, templNeck = tl(J::root, J::spine) + tl(J::spine, J::neck);
  // Template lengths, scaled by the root-to-neck lengths.
  const double k = neckAt / std::max(templNeck, 1e-9);
  // (Legs drawn as one caret: its apex, above where the thinned legs part.)
  const Vec2 root = penEndNear(ink, r.toCanvas(rootPx), 8 * r.unit, true);
  out.joints[int(J::root)] = root;
  out.joints[int(J::neck)] = along(torso, neckAt);
  out.joints[int(J::head)] = head.centre ? *head.centre : along(torso, neckAt + tl(J::neck, J::head) * k);
  out.joints[int(J::spine)] = along(torso, torsoRead.spineAt);
  if (!head.centre) out.uncertain[int(J::head)] = out.uncertain[int(J::neck)] = true;
  std::vector<Vec2> firstLeg;  // (from the root down: the arms' way down where they hang along the body)
  for (bool left : {true, false}) {
    std::vector<cv::Point> px;
    f.paths.meet(feet[left ? 0 : 1], feet[left ? 1 : 0], &px);
    if (!legStroke) px.insert(px.end(), meetChain.begin() + 1, meetChain.begin() + long(at) + 1);
    std::vector<Vec2> leg = onInk(canvasPoly(r, px, true));
    // (A leg stroke drawn from the root: each leg along its pen line, not down the stem the thinning runs the
    // two into, which bends where they part.)
    if (legStroke) {
      if (auto pen = penLeg(f, root, leg.back()))
        leg = *pen;
      else
        leg.insert(leg.begin(), root);
    }
    // (Both legs on one path, or both arms, a side view: the hips hide each other at the template's drop below the
    // root, its hips' width not seen.)
    std::optional<double> hipAt;
    const bool sharedArms = hands.size() == 2 && hands[0] == hands[1];
    if (const Vec2 down = templ.at(J::root) - templ.at(J::neck); (sharedLegs || sharedArms) && length(down) > 1e-9)
      hipAt = std::max(0.0, k * dot((templ.at(J::l_hip) + templ.at(J::r_hip)) * 0.5 - templ.at(J::root), down) /
                                length(down));
    LimbRead read =
        readLimb(leg, templ, left ? J::l_hip : J::r_hip, left ? J::r_hip : J::l_hip, left ? J::l_knee : J::r_knee,
                 left ? J::l_ankle : J::r_ankle, k, ink, r, {}, hipAt, sharedLegs);
    if (!sharedLegs && !sharedArms)
      straightLegJoints(read.inner, withEnd(leg, read.tip), root, templ, left ? J::l_hip : J::r_hip,
                        left ? J::l_knee : J::r_knee, left ? J::l_ankle : J::r_ankle, k, 1 / r.unit);
    if (left) firstLeg = leg;
    out.joints[int(left ? J::l_hip : J::r_hip)] = read.inner.base;
    out.joints[int(left ? J::l_knee : J::r_knee)] = read.inner.mid;
    out.joints[int(left ? J::l_ankle : J::r_ankle)] = read.tip;
    if (!read.inner.baseFromInk) out.uncertain[int(left ? J::l_hip : J::r_hip)] = true;
  }
  const Figure armsTempl = armsTemplate(f, hands, torso, *out.joints[int(J::neck)], k);
  std::map<std::pair<int, std::vector<std::pair<double, double>>>, LimbRead> fitted;
  const ArmContext context{f.drawing, f.headStroke, r, f.sk, f.paths,           fromRoot, torsoPx,   torso,
                           ink,       armsTempl,    k, root, f.ends.size() > 4, &fitted,  sharedLegs};
  const ArmsRead arms =
      hands.empty() ? armsAlongTheBody(context, firstLeg)
      : quick       ? readArms(context, armsBasis(context, hands), -1)
                    : armTurnedRound(context, f.evidence, out, bestArms(context, f.evidence, out, f.ends, feet, hands));
  for (J j : {J::l_shoulder, J::l_elbow, J::l_wrist, J::r_shoulder, J::r_elbow, J::r_wrist})
    out.joints[int(j)] = arms.joints[int(j)], out.uncertain[int(j)] = arms.uncertain[int(j)];
  jointsOntoCorners(out, arms.chest, f.evidence, ink, r, armsTempl, k);
  if (hands.empty())  // (arms along the body: no corner of the body line's ink is theirs)
    for (J j : {J::l_shoulder, J::l_elbow, J::l_wrist, J::r_shoulder, J::r_elbow, J::r_wrist})
      out.joints[int(j)] = arms.joints[int(j)];
  flagAmbiguousSides(out, torsoLength);
  if (!arms.chestOk)
    out.uncertain[int(J::spine)] = true;
  else if (spineAtChest(f.template_))
    out.joints[int(J::spine)] = arms.chest;
  if (f.relaxed)
    for (J j : {J::l_wrist, J::r_wrist, J::l_elbow, J::r_elbow}) out.uncertain[int(j)] = true;
  if (score) {
    double off = 0;  // the bones' lengths against the template's (half the difference), raster px
    for (auto [x, y] : sketchBones())
      if (!isOptional(y) && y != J::head && out.joints[int(x)] && out.joints[int(y)])
        off += std::abs(length(*out.joints[int(x)] - *out.joints[int(y)]) - templateLength(armsTempl, x, y) * k);
    *score = scoreReading(f.evidence, readingBones(r, out, arms)).total() + 0.5 * off * r.scale;
  }
  out.ok = true;
  return out;
}

// The figure read with the rules' feet and hands, and where that leaves ink unexplained (as for the arms, bestArms)
// other readings, taken where they explain the ink clearly better at the template's lengths. Legs whose ink touches
// below the root (one foot at the other knee, thighs drawn over each other) meet there: the places up the torso's
// path where a pen stroke ends (the body line's end, a leg drawn from the root) or turns by over 60 degrees (the
// body drawn on into a leg: a side view's thighs drawn over each other part only at the knees), below its upper
// half and not within 12 raster px of the root read (where its pen end or corner is: a caret's apex above where
// the thinned legs part), are read as the root too. unexplained: the reading's score (the ink it leaves
// unexplained and its lengths off the template's) over the ink's length. quickArms: the arms as the rules read
// them (readFigure's quick).
StrokeLabelling readBest(const FigureInk& f, const std::vector<cv::Point>& feet, const std::vector<cv::Point>& hands,
                         const StrokeLabelling& out, double* unexplained, bool quickArms) {
  const Raster& r = f.r;
  double bestScore = 0;
  StrokeLabelling best = readFigure(f, feet, hands, 0, out, &bestScore, quickArms);
  const double inkLength = std::max(1.0, double(f.evidence.ink.size()) / 3);
  *unexplained = bestScore / inkLength;
  // (Not on the finer rasters a figure that did not read is read again on: each reading costs more there.)
  if (r.fine > 1 || bestScore < std::max(3 * r.fine, 0.05 * double(f.evidence.ink.size()) / 3)) return best;
  // (Each other reading scored with the rules' arms, quick; the best of them then read in full.)
  struct Other {
    std::vector<cv::Point> feet, hands;
    size_t at = 0;
    double score = 1e300;
  } other;
  auto consider = [&](const std::vector<cv::Point>& ft, const std::vector<cv::Point>& hs, size_t at) {
    double score = 0;
    readFigure(f, ft, hs, at, out, &score, true);
    if (score < other.score) other = {ft, hs, at, score};
  };
  std::vector<cv::Point> unused;
  const std::vector<cv::Point> meetChain = f.paths.chain(f.paths.meet(feet[0], feet[1], &unused));
  const Vec2 rulesRoot = *best.joints[int(J::root)];
  Vec2 last = rulesRoot;
  // (Both feet one line end: around where the template's proportions put the root, the chain then from the foot.)
  const size_t sharedAt = feet[0] == feet[1] ? sharedLegsRootAt(f, meetChain) : 0;
  const double from = sharedAt ? 0.6 * double(sharedAt) : 1, to = sharedAt ? 1.4 * double(sharedAt) : 0.5;
  // (Beyond the lower half too while the legs from the feet up to there are no longer than 1.2 times the template's,
  // scaled by the rules' root-to-neck: thighs drawn over each other, a side view sitting, meet at the knees.)
  double upTo = 0, arc = 0;
  if (!sharedAt) {
    auto tl = [&](J a, J b) { return templateLength(f.templ, a, b); };
    const double k = length(*best.joints[int(J::neck)] - rulesRoot) /
                     std::max(1e-9, length(f.templ.at(J::neck) - f.templ.at(J::root)));
    double feetArc = 0;
    for (int h = 0; h < 2; ++h) {
      std::vector<cv::Point> px;
      f.paths.meet(feet[h], feet[1 - h], &px);
      feetArc += 0.5 * polyLength(canvasPoly(r, px, false));
    }
    upTo = 1.2 * k * (tl(J::root, J::l_hip) + tl(J::l_hip, J::l_knee) + tl(J::l_knee, J::l_ankle)) - feetArc;
  }
  for (size_t i = size_t(from), tried = 0; i < meetChain.size() && tried < 3; ++i) {
    if (i > 0) arc += length(r.toCanvas(meetChain[i]) - r.toCanvas(meetChain[i - 1]));
    if (double(i) >= (sharedAt ? to : to * double(meetChain.size())) && arc > upTo) break;
    if (i == 0) continue;
    const Vec2 c = r.toCanvas(meetChain[i]);
    if (length(c - last) < 6 * r.unit || length(c - rulesRoot) < 12 * r.unit) continue;
    bool end = false;
    for (size_t e = 0; e < f.ink.ends.size() && !end; ++e)
      end = !f.ink.covered[e] && length(f.ink.ends[e] - c) < 2 * r.unit;
    for (size_t e = 0; e < f.ink.corners.size() && !end; ++e)  // (or turns sharply: a body drawn on into a leg)
      end = length(f.ink.corners[e] - c) < 2 * r.unit;
    // (Beyond the lower half only where the chain turns there by over 45 degrees: a level thigh up into the body.)
    if (end && double(i) >= to * double(meetChain.size()) && !sharedAt) {
      const Vec2 low = c - r.toCanvas(meetChain[0]), high = *best.joints[int(J::neck)] - c;
      end =
          length(low) > 1e-9 && length(high) > 1e-9 && dot(low, high) < std::cos(M_PI / 4) * length(low) * length(high);
    }
    if (end) last = c, ++tried, consider(feet, hands, i);
  }
  // Feet taken as two of the four lowest line ends other than the rules' (a figure lying or leaning on an arm has
  // a hand lower than a foot), the hands the two of the others farthest along the ink from the head; where the
  // reading leaves much ink unexplained (a sixth of it).
  std::vector<cv::Point> low = f.ends;
  std::sort(low.begin(), low.end(), [](cv::Point a, cv::Point b) { return a.y > b.y; });
  const bool fewEnds = f.ends.size() < 4;  // (both arms on one path: no other hands to take)
  low.resize(bestScore < 0.15 * double(f.evidence.ink.size()) / 3 || fewEnds ? 0 : std::min<size_t>(low.size(), 4));
  for (size_t a = 0; a < low.size(); ++a)
    for (size_t b = a + 1; b < low.size(); ++b) {
      std::vector<cv::Point> ft{low[a], low[b]}, hs;
      if (ft[0].x < ft[1].x) std::swap(ft[0], ft[1]);
      if (ft == feet) continue;
      for (cv::Point e : f.ends)
        if (e != ft[0] && e != ft[1]) hs.push_back(e);
      std::stable_sort(hs.begin(), hs.end(),
                       [&](cv::Point p, cv::Point q) { return f.paths.dist.at<int>(p) > f.paths.dist.at<int>(q); });
      hs.resize(2);
      if (hs[0].x < hs[1].x) std::swap(hs[0], hs[1]);
      // (Only where the feet's paths meet clearly farther from the head than the hands' do, and the feet are
      // lower than the hands on the whole.)
      const int feetMeet = f.paths.dist.at<int>(f.paths.meet(ft[0], ft[1], &unused));
      if (feetMeet - f.paths.dist.at<int>(f.paths.meet(hs[0], hs[1], &unused)) > 0.3 * feetMeet &&
          ft[0].y + ft[1].y >= hs[0].y + hs[1].y)
        consider(ft, hs, 0);
    }
  if (other.score < bestScore - std::max(0.03 * bestScore, 3 * r.fine)) {
    double score = 0;
    const StrokeLabelling read = readFigure(f, other.feet, other.hands, other.at, out, &score,
                                            quickArms || hands.empty() || hands[0] == hands[1]);
    if (score < bestScore - std::max(0.03 * bestScore, 3 * r.fine)) return *unexplained = score / inkLength, read;
  }
  return best;
}

// The labelling on a raster `fine` times the standard one's resolution (the ink as thick in raster pixels).
// relaxed: a later reading of a figure that did not read (see labelStrokes). 1: ends meeting other strokes'
// ends pulled back clear of them, hands in a head drawn with the body kept; 2: also no drawn loop taken for
// the head where other ink rises above it (arms drawn in one stroke, the hands together, make a loop, and the
// head is then drawn with the body); 3: also pen stroke ends the thinned ink lost taken as line ends
// (addLostEnds). Its hands and elbows are marked uncertain. unexplained (when read) and quickArms: as readBest says.
// shared: limbs drawn over each other, both on one path (a side view): kArmsShared, read only where there are 3 line
// ends, the two lowest the feet and both arms on the third's path; kLegsShared, 3 line ends, the lowest both feet,
// the two others the hands; kBothShared, 2 line ends, the lower both feet, the other both hands; kArmsAlong, 1 or 2
// line ends and a head found, the lowest both feet (with 2, each a foot), the arms hanging along the body line
// (armsAlongTheBody); kBothOf3Upper and kBothOf3Lower, 3 line ends, the lowest both feet, the upper or the lower
// of the others both hands (the third the end of a line drawn across the body, an inverted triangle's corner).
enum Shared { kNoneShared, kArmsShared, kLegsShared, kBothShared, kArmsAlong, kBothOf3Upper, kBothOf3Lower };
static StrokeLabelling labelStrokesAt(const Figure& pen, const Figure* template_, double fine, int relaxed,
                                      double* unexplained = nullptr, bool quickArms = false,
                                      Shared shared = kNoneShared, double* headsBelow = nullptr) {
  StrokeLabelling out;
  const Figure templ = template_ && labelled(*template_) ? *template_ : standardFigure();
  const ReadDrawing read = readDrawing(pen, templ, relaxed);
  const Figure& drawing = read.drawing;
  const std::optional<DrawnHead>& drawnHead = read.head;
  if (drawing.strokes.empty()) {
    out.why = "Draw the figure first";
    return out;
  }
  // The head: a loop or a dot among the strokes, else a hole in the ink at its top. A drawn loop is left
  // out of the raster (the body's ink is read alone, from the neck: a hand touching or crossing the head
  // keeps its line end and its own path back to the body).
  Head head;
  const bool loopHead = drawnHead && !drawnHead->dot;
  Raster r = rasterize(drawing, loopHead ? drawnHead->stroke : -1, fine, relaxed > 0);
  if (drawnHead)
    head.centre = drawnHead->centre, head.radius = drawnHead->radius;
  else
    head = findHead(r);
  if (headsBelow && head.centre && head.radius > 0) {  // (the ink's lowest point, in head radii below its centre)
    double lowest = -1e300;
    for (const Stroke& st : drawing.strokes)
      for (const InkPoint& q : st.points) lowest = std::max(lowest, q.y);
    *headsBelow = (lowest - head.centre->y) / head.radius;
  }
  const bool dotHead = drawnHead && drawnHead->dot;
  out.headCircle = head.centre.has_value() && !dotHead;
  const InkPoints ink = inkPoints(drawing, drawnHead ? drawnHead->stroke : -1);
  InkSkeleton sk;
  cv::ximgproc::thinning(r.ink, sk.on, cv::ximgproc::THINNING_ZHANGSUEN);
  sk.on = sk.on / 255;
  pruneSpurs(sk, int(std::lround(8 * r.fine)));
  // Paths from the head (its top, where a head was found; where the body leaves the loop when the loop is
  // left out: loopNeckPixel), else from the topmost ink: a hand raised above the head must not be taken for it.
  InkPaths paths(sk, !head.centre ? std::nullopt
                     : loopHead   ? loopNeckPixel(sk, r, *head.centre, head.radius)
                                  : nearestSkeletonPixel(sk, r, *head.centre - Vec2{0, head.radius}));
  if (paths.source.x < 0) {
    out.why = "The strokes are too small to read";
    return out;
  }
  out.junctions = junctionCount(sk);
  std::vector<cv::Point> ends = limbEnds(paths, r, head, loopHead, ink, relaxed > 0);
  if (relaxed >= 3 && ends.size() < 4) addLostEnds(ends, paths, r, ink);
  out.ends = int(ends.size());
  if (shared == kArmsAlong ? ends.empty() || ends.size() > 2 || !head.centre
                           : shared && ends.size() != (shared == kBothShared ? 2u : 3u)) {
    out.why = "No limbs on one drawn path";
    return out;
  }
  if (ends.size() < 4 && !shared) {
    out.why = "Could not find both hands and both feet in the strokes (" + std::to_string(ends.size()) +
              " line ends): draw arms and legs as lines that end";
    return out;
  }
  std::vector<cv::Point> low = ends;  // (shared: the feet the lowest, the hands the others)
  std::sort(low.begin(), low.end(), [](cv::Point a, cv::Point b) { return a.y > b.y; });
  if (shared == kArmsShared && low[0].x < low[1].x) std::swap(low[0], low[1]);
  if (shared == kLegsShared && low[1].x < low[2].x) std::swap(low[1], low[2]);
  // (kArmsAlong with two ends: the other a foot where it is as low as the lowest within a tenth of the head's height
  // above it, else a hand the pen ends find: armsAlongTheBody.)
  if (shared == kArmsAlong && low.size() == 2) {
    const double headY = (head.centre->y - r.origin.y) * r.scale;
    if (low[1].y < low[0].y - 0.1 * (low[0].y - headY))
      low.pop_back();
    else if (low[0].x < low[1].x)
      std::swap(low[0], low[1]);
  }
  if (shared == kBothOf3Upper) std::swap(low[1], low[2]);  // (low[1] both hands, as for kBothShared)
  const bool bothShared = shared == kBothShared || shared == kBothOf3Upper || shared == kBothOf3Lower;
  const auto feetHands = shared == kArmsShared   ? std::pair{std::vector{low[0], low[1]}, std::vector{low[2], low[2]}}
                         : shared == kLegsShared ? std::pair{std::vector{low[0], low[0]}, std::vector{low[1], low[2]}}
                         : bothShared            ? std::pair{std::vector{low[0], low[0]}, std::vector{low[1], low[1]}}
                         : shared == kArmsAlong  ? std::pair{std::vector{low[0], low.back()}, std::vector<cv::Point>{}}
                                                 : feetAndHands(ends, paths);
  const InkEvidence evidence = wholeInk(drawing, loopHead ? drawnHead->stroke : -1, r);
  const FigureInk figure{drawing,
                         template_,
                         templ,
                         relaxed,
                         r,
                         sk,
                         paths,
                         ink,
                         evidence,
                         head,
                         loopHead,
                         dotHead,
                         loopHead ? drawnHead->stroke : -1,
                         ends};
  // (Both feet one line end: each hand's path joins the body's above where the root is then, or it is a leg.)
  if (shared == kLegsShared || bothShared) {
    const std::vector<cv::Point> body = paths.chain(feetHands.first[0]);
    const size_t rootAt = sharedLegsRootAt(figure, body);
    std::unordered_map<int, size_t> onBody;
    for (size_t i = 0; i < body.size(); ++i) onBody[body[i].y * sk.on.cols + body[i].x] = i;
    for (cv::Point hand : feetHands.second)
      for (cv::Point p : paths.chain(hand))
        if (auto it = onBody.find(p.y * sk.on.cols + p.x); it != onBody.end()) {
          if (it->second <= rootAt) {
            out.why = "No legs on one drawn path";
            return out;
          }
          break;
        }
  }
  double share = 0;
  StrokeLabelling best = readBest(figure, feetHands.first, feetHands.second, out, &share, quickArms);
  if (unexplained) *unexplained = share;
  return best;
}

// The shorter of the reading's legs (hip, knee, ankle) against the template's, both scaled by their root-to-neck
// lengths: its share of the template's leg (1 where not read), its ankle and the template's leg length.
struct ShortLeg {
  double share = 1;
  Vec2 ankle;
  double templLeg = 0;
};
static ShortLeg shorterLeg(const StrokeLabelling& l, const Figure* template_) {
  const Figure templ = template_ && labelled(*template_) ? *template_ : standardFigure();
  auto at = [&](J j) { return *l.joints[int(j)]; };
  auto tl = [&](J a, J b) { return templateLength(templ, a, b); };
  ShortLeg out;
  if (!l.ok) return out;
  const double neck = length(at(J::root) - at(J::spine)) + length(at(J::spine) - at(J::neck));
  const double templNeck = tl(J::root, J::spine) + tl(J::spine, J::neck);
  for (bool left : {true, false}) {
    const J hip = left ? J::l_hip : J::r_hip, knee = left ? J::l_knee : J::r_knee,
            ankle = left ? J::l_ankle : J::r_ankle;
    const double templLeg = (tl(hip, knee) + tl(knee, ankle)) * neck / std::max(1e-9, templNeck);
    const double share = (length(at(hip) - at(knee)) + length(at(knee) - at(ankle))) / std::max(1e-9, templLeg);
    if (templLeg > 1e-9 && share < out.share) out = {share, at(ankle), templLeg};
  }
  return out;
}

StrokeLabelling labelStrokes(const Figure& drawing, const Figure* template_) {
  double unexplained = 0, headsBelow = 0;
  StrokeLabelling out = labelStrokesAt(drawing, template_, 1, 0, &unexplained, false, kNoneShared, &headsBelow);
  const int firstEnds = out.ends;
  // A reading that leaves a tenth of the ink unexplained is read again on a raster 1.5 times finer (whose thinned
  // ink keeps lines apart that run close and corners sharper), and that one taken where it leaves clearly less so
  // (under 70%). (There with the rules' arms only: each reading costs about twice as much.)
  if (out.ok && unexplained > 0.1) {
    double finerUnexplained = 0;
    StrokeLabelling finer = labelStrokesAt(drawing, template_, 1.5, 0, &finerUnexplained, true);
    if (finer.ok && finerUnexplained < 0.7 * unexplained) out = finer, unexplained = finerUnexplained;
  }
  // Strokes running closer than the raster keeps apart (a hand hanging beside the thigh) merge and lose line
  // ends: read again on a finer raster, where the same ink is thinner than the gap. (Only when some line
  // ends were found: ink without two of them, a scribble, is no figure at any resolution.)
  const bool someEnds = out.ends >= 2;
  for (double fine : {2.0, 3.0})
    if (!out.ok && someEnds)
      if (StrokeLabelling finer = labelStrokesAt(drawing, template_, fine, 0, &unexplained); finer.ok) out = finer;
  // Hands that meet other strokes' ends (clasped, a fist on the chest) or lie in a head drawn with the body
  // lose their line ends: read again with those ends freed (labelStrokesAt's relaxed).
  for (int relaxed : {1, 2, 3})
    if (!out.ok && someEnds)
      if (StrokeLabelling freed = labelStrokesAt(drawing, template_, 1, relaxed, &unexplained); freed.ok) out = freed;
  // Three line ends: a side view's arms drawn within a few px of each other merge in the thinned ink, both hands one
  // line end. Where no reading leaves under a fifth of the ink unexplained, read with both arms on that path too,
  // and taken where it explains the ink clearly better.
  if (firstEnds == 3 && (!out.ok || unexplained > 0.2)) {
    double sharedUnexplained = 0;
    StrokeLabelling one = labelStrokesAt(drawing, template_, 1, 0, &sharedUnexplained, true, kArmsShared);
    if (one.ok && (!out.ok || sharedUnexplained < 0.9 * unexplained)) out = one, unexplained = sharedUnexplained;
  }
  // Likewise the legs drawn within a few px of each other, both feet one line end: with 3 line ends the lowest
  // both feet, with 2 also both hands the other; taken where it leaves under 70% of what the reading before left.
  if ((firstEnds == 3 || firstEnds == 2) && (!out.ok || unexplained > 0.2)) {
    double sharedUnexplained = 0;
    StrokeLabelling one = labelStrokesAt(drawing, template_, 1, 0, &sharedUnexplained, true,
                                         firstEnds == 3 ? kLegsShared : kBothShared);
    if (one.ok && (!out.ok || sharedUnexplained < 0.7 * unexplained)) out = one, unexplained = sharedUnexplained;
  }
  // With 3 line ends, both legs on the lowest's path and both arms on one of the others' (the third the end of a
  // line drawn across the body: a side view's inverted-triangle torso), likewise.
  for (Shared both : {kBothOf3Upper, kBothOf3Lower})
    if (firstEnds == 3 && (!out.ok || unexplained > 0.2)) {
      double sharedUnexplained = 0;
      StrokeLabelling one = labelStrokesAt(drawing, template_, 1, 0, &sharedUnexplained, true, both);
      if (one.ok && (!out.ok || sharedUnexplained < 0.7 * unexplained)) out = one, unexplained = sharedUnexplained;
    }
  // A leg read under a quarter of the template's: a hand hanging beside the legs taken for a foot (a side view
  // standing, both feet one line end, the hands' ink run into the legs' line: the leg runs from the hip to that
  // hand's end). Read again with both feet the lowest line end and both hands the next, the end above them the end of
  // a line drawn across the body (an inverted triangle's corner), on the rasters 1, 2 and 3 times as fine, where that
  // ink thins to three line ends; the first with both legs over 0.4 of the template's, a hand where the short leg's
  // foot was (within 0.15 of the template's leg) and under twice the ink unexplained taken. (The ink's score cannot
  // tell more: the line drawn across is left unexplained there, and the stub leg explains it.)
  if (const ShortLeg stub = shorterLeg(out, template_); out.ok && stub.share < 0.25)
    for (double fine : {1.0, 2.0, 3.0}) {
      double bothUnexplained = 0;
      StrokeLabelling both = labelStrokesAt(drawing, template_, fine, 0, &bothUnexplained, true, kBothOf3Lower);
      if (!both.ok || shorterLeg(both, template_).share < 0.4) continue;
      if (std::min(length(*both.joints[int(J::l_wrist)] - stub.ankle),
                   length(*both.joints[int(J::r_wrist)] - stub.ankle)) < 0.15 * stub.templLeg &&
          bothUnexplained < 2 * unexplained)
        out = both, unexplained = bothUnexplained;
      break;
    }
  // A figure still not read whose ink thins to one or two line ends below a head (a side view standing at rest: the
  // legs drawn over each other, the arms hanging along the body line): the lowest end both feet, or each a foot, and
  // the arms along the body, guessed and marked uncertain, rather than nothing; where the ink reaches over three
  // head radii below the head's centre (not a scribble of rings).
  if (!out.ok && (firstEnds == 1 || firstEnds == 2) && headsBelow > 3)
    if (StrokeLabelling along = labelStrokesAt(drawing, template_, 1, 0, &unexplained, true, kArmsAlong); along.ok)
      out = along;
  return out;
}

}  // namespace ms
