// Test and benchmark support: a sketch made by projecting a 3D motion, so
// refinement has a known answer.
#pragma once

#include <vector>

#include "motion/clip.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "sketch/document.h"

namespace ms {

// A camera turned by yawDegrees about world Y and then tilted by
// elevationDegrees about the view X axis, scaled so the body at `frame` of
// `clip` is figureHeightPx high, and centred on a canvasWidth x canvasHeight
// canvas (pixels).
SketchCamera cameraForClip(const Clip& clip, int frame, double yawDegrees, double elevationDegrees,
                           double figureHeightPx, double canvasWidth = 1600, double canvasHeight = 1200);

// The sketch a perfect artist would draw of `clip` through `camera`: T-pose
// upright and frontal at the camera's scale (retrieval's frontalTPose), initial = frame 0, closing = last frame, one
// trajectory per joint in `trajectoryJoints` (one point per frame, t = frame
// time). Canvas size from the camera helper's defaults unless given.
SketchDocument sketchFromClip(const Clip& clip, const JointRoles& roles, const SketchCamera& camera,
                              const std::vector<SketchJoint>& trajectoryJoints, double canvasWidth = 1600,
                              double canvasHeight = 1200);

// Moves and turns `clip` about Y so that its root at frame 0 and its heading
// there coincide with `reference`'s at frame 0, horizontally (both clips
// need the roles; heights are kept so each stays on its floor).
void alignClipTo(Clip& clip, const Clip& reference, const JointRoles& roles);

// Adds a smooth sinusoidal rotation offset (amplitudeDegrees, about the
// joints' local X and Z axes, period = the clip's length) to the joints above
// `joints`: "A's segment with perturbed joints".
Clip perturbJoints(const Clip& clip, const JointRoles& roles, const std::vector<SketchJoint>& joints,
                   double amplitudeDegrees);

// The closing figure of `sketch` moved `by` canvas px, as when it is drawn
// beside the first instead of where the motion ends. With linesFollow each
// trajectory point moves by its share of the way along its line (the line is
// drawn on to the moved figure); otherwise the lines stay.
void moveClosingFigure(SketchDocument& sketch, Vec2 by, bool linesFollow = true);

// The root's horizontal travel over `clip` (file units, world X and Z): its
// position at the last frame less its position at the first.
Vec2 rootTravel(const Clip& clip, int rootJoint);

}  // namespace ms
