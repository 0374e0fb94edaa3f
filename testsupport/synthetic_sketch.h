// Synthetic sketches drawn from a library segment the way an artist would:
// a frontal T-pose at the skeleton's proportions, the initial and closing
// postures and the motion line of a joint under one view, with noise. Test
// and benchmark support: the evaluation harness and the tests.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "sketch/document.h"

namespace ms {

struct SketchNoise {
  double jointJitterPx = 0;       // Gaussian sigma of each drawn joint, pixels
  double boneLengthError = 0;     // each drawn bone scaled by U(1 - e, 1 + e) (0.15 = up to 15%)
  double trajectoryJitterPx = 0;  // Gaussian sigma of each trajectory point, pixels
  int trajectoryPoints = 40;      // points per motion line
  bool unevenSampling = true;     // sample times uniform random (sorted) instead of even
  double scalePxPerUnit = 2.5;    // canvas pixels per file unit (cm)
  bool randomPlacement = true;    // the figure anywhere on the canvas (else centred)
  int trajectories = 1;           // motion lines: the joints with the longest projected paths
  double canvasWidth = 1600, canvasHeight = 1000;
};

struct SyntheticSketch {
  SketchDocument doc;
  SketchCamera camera;  // the true view (world -> canvas) of the postures and lines
  std::vector<SketchJoint> trajectoryJoints;
};

// World -> view rotation of a view turned `yawDegrees` about +Y and then
// tilted `elevationDegrees` about +X (positive looks down on the figure).
Quat syntheticViewRotation(double yawDegrees, double elevationDegrees);

// The T-pose an artist draws beside the figures: facing the viewer, torso
// bones in the body's frontal plane at `frame`, arms straight out, legs
// straight down, every bone at its full 3D length times `pxPerUnit`, the
// root at `rootCanvas` (canvas pixels, y down). No noise.
Figure frontalTPose(const Clip& clip, const JointRoles& roles, int frame, double pxPerUnit, Vec2 rootCanvas);

// A hand's noise on a drawn figure, as the synthetic sketches below draw it:
// each bone redrawn from the root outward at U(1 - e, 1 + e) its length
// (e = boneLengthError; none when <= 0), then every joint moved by
// N(0, jitterPx) on each axis (none when <= 0).
void addFigureNoise(Figure& figure, std::mt19937& rng, double boneLengthError, double jitterPx);

// Frames [startFrame, endFrame] of `clip` (0 <= start < end < frames).
Expected<SyntheticSketch> syntheticSketchWithCamera(const Clip& clip, const JointRoles& roles, int startFrame,
                                                    int endFrame, double yawDegrees, double elevationDegrees,
                                                    const SketchNoise& noise, std::uint32_t seed);

inline Expected<SketchDocument> syntheticSketch(const Clip& clip, const JointRoles& roles, int startFrame, int endFrame,
                                                double yawDegrees, double elevationDegrees, const SketchNoise& noise,
                                                std::uint32_t seed) {
  auto s = syntheticSketchWithCamera(clip, roles, startFrame, endFrame, yawDegrees, elevationDegrees, noise, seed);
  if (!s) return s.error();
  return std::move(s->doc);
}

}  // namespace ms
