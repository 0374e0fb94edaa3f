// Fits the scaled orthographic sketch camera (recon/camera.h) that best maps
// a segment's first and last frames onto the sketch's initial and closing
// figures: least squares over the joints drawn in both, with the rotation
// restricted to a yaw about world Y followed by an elevation about the view
// X axis (the paper's upright viewer; no roll), and scale and offset solved
// in closed form for each rotation. The rotation is searched on a 5 degree
// grid (yaw all round, elevation -45..75) and then refined on a 0.25 degree
// grid around the best cell.
#pragma once

#include "motion/clip.h"
#include "motion/error.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "sketch/document.h"

namespace ms {

struct CameraFit {
  SketchCamera camera;
  double rmsPx = 0;  // RMS joint distance at the fit
  double yawDegrees = 0, elevationDegrees = 0;
  int joints = 0;    // correspondences used
};

// Error (field "initial.joints") when fewer than 3 joints are drawn and mapped.
Expected<CameraFit> fitSketchCamera(const Clip& segment, const JointRoles& roles, const SketchDocument& sketch);

}  // namespace ms
