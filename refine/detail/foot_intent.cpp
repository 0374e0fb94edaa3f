#include "refine/detail/foot_intent.h"

#include <algorithm>
#include <cmath>

#include "motion/forward_kinematics.h"
#include "refine/detail/line_noise.h"
#include "refine/metrics.h"

namespace ms::refine_detail {

namespace {

// The foot (0 left, 1 right) a skeleton joint belongs to, or -1.
int footSide(const JointRoles& roles, int joint) {
  for (SketchJoint s : {SketchJoint::l_ankle, SketchJoint::l_toe})
    if (roles.has(s) && roles[s] == joint) return 0;
  for (SketchJoint s : {SketchJoint::r_ankle, SketchJoint::r_toe})
    if (roles.has(s) && roles[s] == joint) return 1;
  return -1;
}

Vec2 meanOver(const std::vector<Vec2>& points, int first, int last) {
  Vec2 sum{0, 0};
  for (int f = first; f <= last; ++f) sum = sum + points[f];
  return sum * (1.0 / (last - first + 1));
}

}  // namespace

RunMotion drawnRunMotion(const std::vector<Vec2>& points, int first, int last) {
  RunMotion m;
  const Vec2 mean = meanOver(points, first, last);
  const double mid = 0.5 * (first + last);
  Vec2 slope{0, 0};  // least squares: sum (h - mid)(p_h - mean) / sum (h - mid)^2, px per frame
  double sumSq = 0;
  for (int h = first; h <= last; ++h) {
    m.spread = std::max(m.spread, length(points[h] - mean));
    slope = slope + (points[h] - mean) * (h - mid);
    sumSq += (h - mid) * (h - mid);
  }
  if (sumSq > 0) m.travel = length(slope * (1.0 / sumSq)) * (last - first);
  return m;
}

bool runStill(const RunMotion& motion, double noisePx, double slackPx, double pxPerCm, const RefineOptions& o) {
  if (o.drawnFootStillness == FootStillnessRule::ConstantCm)
    return motion.spread - slackPx <= o.drawnFootStationaryCm * pxPerCm;
  return std::max(motion.travel, motion.spread) - slackPx <=
         o.drawnFootFloorCm * pxPerCm + o.drawnFootNoiseFactor * noisePx;
}

FootIntent resolveFootIntent(const FootContacts& source, const Clip& sourceClip, const JointRoles& roles,
                             const std::vector<TrajectoryTarget>& targets, std::vector<std::vector<Vec2>>& matched,
                             const SketchCamera& camera, const RefineOptions& options) {
  FootIntent out;
  out.contacts = source;
  const std::vector<std::vector<Vec2>> drawn = matched;  // decisions on the unchanged points
  // Ankle to toe (file units), per foot, at the source's first frame.
  const std::vector<Vec3> P = framePositions(sourceClip, 0);
  double footLengths[2] = {0, 0};
  if (roles.has(SketchJoint::l_ankle) && roles.has(SketchJoint::l_toe))
    footLengths[0] = length(P[roles[SketchJoint::l_toe]] - P[roles[SketchJoint::l_ankle]]);
  if (roles.has(SketchJoint::r_ankle) && roles.has(SketchJoint::r_toe))
    footLengths[1] = length(P[roles[SketchJoint::r_toe]] - P[roles[SketchJoint::r_ankle]]);
  std::vector<double> noise(targets.size(), -1.0);  // pen noise per line (px), measured on first use
  // Per line, its drawn points less the source's projected path of that
  // joint: what the line asks beyond the source's own motion (a planted
  // source foot still rolls and slides a little).
  std::vector<std::vector<Vec2>> relative(targets.size());
  for (size_t k = 0; k < source.joints.size(); ++k) {
    const int joint = source.joints[k], side = footSide(roles, joint);
    std::vector<size_t> lines;  // the lines drawn on this foot
    for (size_t t = 0; t < targets.size(); ++t)
      if (side >= 0 && footSide(roles, targets[t].joint) == side) lines.push_back(t);
    if (lines.empty()) continue;
    for (size_t t : lines)
      if (noise[t] < 0) {
        noise[t] = drawnLineNoisePx(targets[t].drawn);
        const std::vector<Vec2> path = projectedPath(sourceClip, targets[t].joint, camera);
        relative[t] = drawn[t];
        for (size_t h = 0; h < path.size() && h < relative[t].size(); ++h) relative[t][h] = drawn[t][h] - path[h];
      }
    const double footLength = footLengths[side];
    std::vector<char>& planted = out.contacts.planted[k];
    const int n = int(planted.size());
    for (int f = 0; f < n;) {
      if (!planted[f]) {
        ++f;
        continue;
      }
      int g = f;
      while (g + 1 < n && planted[g + 1]) ++g;
      // Every line of the foot must be still over the run. A line on the
      // foot's other joint gets the pivot slack: the foot can pivot on a
      // planted toe (heel rising), so the ankle's line may move half a foot
      // length while the toe stays.
      bool keep = true;
      for (size_t t : lines) {
        // The constant rule measures the drawn points themselves, as it always did.
        const bool constant = options.drawnFootStillness == FootStillnessRule::ConstantCm;
        const RunMotion motion = drawnRunMotion(constant ? drawn[t] : relative[t], f, g);
        const double slack = targets[t].joint == joint ? 0.0 : 0.5 * footLength * camera.scale;
        const bool still = runStill(motion, noise[t], slack, camera.scale, options);
        out.judgements.push_back(
            {joint, f, g, targets[t].joint, !constant, motion.travel, motion.spread, slack, noise[t], still});
        keep = keep && still;
      }
      if (keep) {
        ++out.keptRuns;
        for (size_t t : lines)
          if (targets[t].joint == joint) {
            const Vec2 mean = meanOver(drawn[t], f, g);
            for (int h = f; h <= g; ++h) matched[t][h] = mean;
          }
      } else {
        ++out.droppedRuns;
        std::fill(planted.begin() + f, planted.begin() + g + 1, char(0));
      }
      f = g + 1;
    }
  }
  return out;
}

FootContacts releaseContradictedPlants(const FootContacts& contacts, const Clip& ends, double maxGapCm) {
  FootContacts out = contacts;
  const int n = ends.frameCount;
  if (n < 3) return out;
  const std::vector<Vec3> first = framePositions(ends, 0), last = framePositions(ends, n - 1);
  for (size_t k = 0; k < out.joints.size(); ++k) {
    std::vector<char>& planted = out.planted[k];
    if (int(planted.size()) != n || !std::all_of(planted.begin(), planted.end(), [](char p) { return p != 0; }))
      continue;  // only a run over every frame touches both ends
    const Vec3 a = first[out.joints[k]], b = last[out.joints[k]];
    if (std::hypot(b.x - a.x, b.z - a.z) <= maxGapCm) continue;
    std::fill(planted.begin() + n / 3, planted.begin() + (2 * n) / 3, char(0));
  }
  return out;
}

}  // namespace ms::refine_detail
