// Fits the scaled orthographic sketch camera (recon/camera.h) that best maps
// a segment's first and last frames onto the sketch's initial and closing
// figures: least squares over the joints drawn in both, with the rotation
// restricted to a yaw about world Y followed by an elevation about the view
// X axis (the paper's upright viewer; no roll), and scale and offset solved
// in closed form for each rotation (the scale kept near the T-pose's, see
// CameraFitOptions). The rotation is searched on a 5 degree
// grid (yaw all round, elevation -45..75) and then refined on a 0.25 degree
// grid around the best cell.
#pragma once

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "sketch/document.h"
#include "sketch/figure_reading.h"

namespace ms {

struct CameraFitOptions {
  // false (default): one offset for both figures, so where the closing
  // figure stands relative to the initial one is part of the fit. true:
  // rotation and scale fitted to the two figures' shapes, each about its own
  // joint centroid, the offset placing the initial figure (the travel left
  // to refinement's root translation). Measured with `bench_refine
  // --fit-camera 1 --place-each-figure 0|1` (with the T-pose's scale): true
  // put punch's closing pose 14 px and walk's initial pose 5 px off, so it
  // is off.
  bool placeEachFigure = false;
  // true (default): the fitted scale is kept within +-tposeScaleTolerance
  // of the T-pose figure's (its drawn bone lengths over the rest pose's, as
  // retrieval takes it) when at least 3 of its bones are drawn. The end
  // figures are drawn from another motion than the segment's: where the
  // sketch travels much farther than the segment (a run drawn from a faster
  // run), the scale that best spreads the segment over both figures was
  // 3.5x the true one, and no end pose could be reached. growCameraToReach
  // (refine.h) later grows the scale where a drawn bone is out of reach.
  // Measured with `bench_refine --extra-cases 1 --fit-camera 1
  // --tpose-scale 0|1`.
  bool scaleFromTPose = true;
  double tposeScaleTolerance = 0.15;  // a drawn bone's length is off by up to about this much
};

struct CameraFit {
  SketchCamera camera;
  double rmsPx = 0;  // RMS joint distance at the fit (placeEachFigure: of each figure at its best placement)
  double yawDegrees = 0, elevationDegrees = 0;
  int joints = 0;    // correspondences used
};

// Error (field "initial.joints") when fewer than 3 joints are drawn and mapped.
Expected<CameraFit> fitSketchCamera(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch,
                                    const CameraFitOptions& options = {});

// The camera grown, if need be, so that every bone drawn on the initial and
// closing figures can be reached by the segment's bones: a bone of 3D
// length L seen through a scaled orthographic camera is at most L * scale
// long on the canvas, so a drawn bone longer than that cannot be matched by
// any pose and posture adjustment stops some pixels short. The scale taken
// from the T-pose figure (retrieval's camera) comes out a few percent small
// whenever the drawn T-pose is foreshortened or loosely drawn. Returns
// `camera` with scale * min(g * 1.01, maxGrowth), g the largest ratio of a
// drawn bone to its reach (bones spanning several skeleton links, such as
// chest to shoulder, reach the sum of the links), when g > 1; the offset is
// moved so the segment's first-frame joint centroid stays where it was on
// the canvas. A camera the sketch does not outgrow comes back unchanged.
SketchCamera cameraReachingSketch(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch,
                                  const SketchCamera& camera, double maxGrowth = 1.5);

// The view's elevation as the drawing shows it (FigureReading::Proportions):
// `camera` turned about its view X axis (no yaw, no roll) by the angle, within
// +-maxDegrees on a 0.25 degree grid, under which the segment's first and last
// frames best agree with the initial and closing figures' bones (their
// direction and foreshortening against the T-pose, sketch/figure_reading.h),
// each beyond its tolerance (refine/metrics.h boneTolerance) under a robust
// loss (a bone the retrieved pose holds otherwise, a limb in another phase of
// its swing, does not pull the view), ties going to the smallest turn. One
// view for both figures: a tilt the two share is the view's, not the body's.
// Offset and scale are kept. `turnDegrees` (when given): the turn applied.
SketchCamera elevationFromDrawnBones(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch,
                                     const SketchCamera& camera, const DrawingImprecision& imprecision,
                                     double maxDegrees = 20, double* turnDegrees = nullptr);

}  // namespace ms
