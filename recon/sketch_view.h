// From a sketch's figures to the quantities orientation recovery needs: the
// projection scale (T-pose 2D bone lengths against the skeleton's 3D ones),
// the pelvis template distances, the recovered normals of a posture figure,
// and the SketchCamera that lays a 3D pose onto the canvas.
#pragma once

#include <span>
#include <vector>

#include "motion/error.h"
#include "motion/joint_roles.h"
#include "recon/camera.h"
#include "recon/pelvis_plane.h"
#include "sketch/document.h"

namespace ms {

// Canvas pixel -> view plane (x right, y up), pixels.
inline Vec2 canvasToView(Vec2 c) { return {c.x, -c.y}; }

// Bones used by the posture comparison: the first 15 of sketchBones() (no toes).
constexpr int kPostureBones = 15;

// Canvas pixels per file unit: sum of the 15 sketched T-pose bone lengths
// over the sum of the skeleton's 3D ones (`boneLengths3D`, sketchBones()
// order, file units). The T-pose is drawn facing the viewer, so every bone
// lies in the image plane. Error naming the joint for a missing joint or a
// bone of (almost) zero length on the canvas (< 0.5 px).
Expected<double> tposeScale(const Figure& tpose, std::span<const double> boneLengths3D, const std::string& file = "");

// d_left, d_right, d_left&right measured on the T-pose figure (pixels).
PelvisTemplate pelvisTemplate(const Figure& tpose, PelvisPivot pivot);

// recoverPelvisNormals on a posture figure (its pivot, l_hip, r_hip).
Expected<PelvisRecovery> recoverFigureNormals(const Figure& figure, const PelvisTemplate& t, PelvisPivot pivot);

// The camera with this world->view rotation and scale that puts the 3D
// point `worldAnchor` on the canvas pixel `canvasAnchor`.
SketchCamera anchoredCamera(Quat worldToView, double scale, Vec3 worldAnchor, Vec2 canvasAnchor);

}  // namespace ms
