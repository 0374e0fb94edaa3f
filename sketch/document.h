// The sketch document (docs/CONTRACTS.md, "*.msketch.json"): canvas, the
// T-pose, initial and closing figures, trajectory strokes and settings.
//
// Canvas coordinates are pixels, x right, y down. Point time is seconds
// since the stroke began, pressure 0..1 (1 where the device has none), tilt
// in degrees (0 where the device has none).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "motion/error.h"
#include "motion/joint_roles.h"
#include "motion/math.h"

namespace ms {

struct InkPoint {
  double x = 0, y = 0;          // canvas pixels
  double t = 0;                 // seconds since the stroke began
  double pressure = 1;          // 0..1
  double tiltX = 0, tiltY = 0;  // degrees; written only when non-zero
};

struct Stroke {
  std::vector<InkPoint> points;
  std::string extras;  // unknown keys of this stroke object, as JSON text ("" = none)
};

// A labelled stick figure: canonical joint positions plus the raw strokes.
struct Figure {
  std::array<std::optional<Vec2>, kSketchJointCount> joints;  // canvas pixels
  std::vector<Stroke> strokes;
  std::string extras;       // unknown keys of the figure object
  std::string jointExtras;  // joint entries with non-canonical names, as a JSON object

  bool has(SketchJoint j) const { return joints[int(j)].has_value(); }
  Vec2 at(SketchJoint j) const { return *joints[int(j)]; }
  void set(SketchJoint j, Vec2 p) { joints[int(j)] = p; }
};

struct Trajectory {
  SketchJoint joint = SketchJoint::root;
  std::vector<InkPoint> points;
  std::string extras;
  // Timing from the pen: the motion follows the line at the pace the hand
  // drew it (points' `t`), instead of a pace from the line's shape and the
  // source motion (refine/line_timing.h). JSON `"timing": "pen"`.
  bool penTiming = false;
};

struct SketchSettings {
  std::array<double, 3> postureWeights = {1, 1, 1};  // w1 (bone angle), w2 (length ratio), w3 (position)
  double trajectoryThreshold = 0.7;                  // accept similarity >= this
  std::string extras;
};

struct SketchDocument {
  static constexpr int kVersion = 1;
  double canvasWidth = 1600, canvasHeight = 1000;  // pixels
  Figure tpose, initial, closing;
  std::vector<Trajectory> trajectories;
  SketchSettings settings;
  // How long the motion should take, initial to closing posture (seconds, > 0,
  // at most kMaxSketchDurationSeconds); absent: any. JSON top-level "duration".
  std::optional<double> durationSeconds;
  std::string extras;        // unknown top-level keys
  std::string canvasExtras;  // unknown keys of "canvas"
};

// Limits of a sketch file (docs/limits.md); beyond them parseSketch and
// loadSketch return an Error naming the limit, in bounded memory.
inline constexpr long long kMaxSketchFileBytes = 16ll << 20;  // 16 MiB of JSON text
inline constexpr int kMaxStrokePoints = 20000;                 // per stroke or line (100 s of a 200 Hz pen)
inline constexpr int kMaxSketchPoints = 200000;                // all strokes and lines together
inline constexpr int kMaxTrajectories = 64;                    // motion lines
inline constexpr int kMaxFigureStrokes = 2000;                 // strokes per figure
inline constexpr double kMaxSketchDurationSeconds = 600;       // "duration": 10 minutes

// Parses the JSON text of a sketch. Structural problems (not JSON, wrong
// types, unknown joint in a trajectory, newer version) are errors naming
// the field, e.g. "trajectories[2].joint: unknown joint 'l_foot'".
Expected<SketchDocument> parseSketch(const std::string& text, const std::string& fileName);
Expected<SketchDocument> loadSketch(const std::string& path);
std::string serializeSketch(const SketchDocument& doc);
std::optional<Error> saveSketch(const SketchDocument& doc, const std::string& path);  // atomic

// Completeness for retrieval: every required joint of tpose, initial and
// closing present. One Error per problem, field like "initial.joints.l_knee".
std::vector<Error> validateSketch(const SketchDocument& doc, const std::string& fileName = "");

// A drawing may leave its canvas (a dash drawn from its start pose's place
// ends thousands of pixels beyond it); a point more than kFarCanvases canvas
// widths or heights beyond the edges, or not finite, is a broken file, not a
// drawing. Retrieval refuses it; the GUI's view ignores it.
inline constexpr double kFarCanvases = 20;
bool farOutsideCanvas(const SketchDocument& doc, double x, double y);

}  // namespace ms
