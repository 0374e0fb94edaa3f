// Pelvis-plane orientation recovery (paper 001, section 4.1, Figure 4) and
// the alignment of a database pose to a sketch.
//
// View coordinates: x right, y up, z toward the viewer (the view looks
// along -Z). Sketch points enter here already in view coordinates, i.e.
// canvas (x, y) -> (x, -y); units are canvas pixels throughout.
//
// The plane is spanned by a pivot joint and the two hip joints. The paper
// uses the root (waist) as the pivot. For the Bandai Namco skeleton the root
// (Hips) lies only 2-3 cm above the line between the hips, so that triangle
// is nearly flat and its normal ill-conditioned (artists draw it the same
// way). PelvisPivot::spine uses the chest (canonical `spine`) as the pivot
// instead: the plane through the hip line and the root-to-spine direction,
// a triangle some 25 cm tall. Both are computed by the same equations.
#pragma once

#include <array>
#include <string>

#include "motion/error.h"
#include "motion/math.h"

namespace ms {

enum class PelvisPivot { root, spine };
const char* pelvisPivotName(PelvisPivot p);

// The T-pose distances of the paper: pivot-left hip, pivot-right hip and
// left hip-right hip, in T-pose sketch pixels (all > 0).
struct PelvisTemplate {
  double dLeft = 0, dRight = 0, dLeftRight = 0;
};

struct PelvisRecovery {
  // The two possible unit normals of the pelvis plane, view coordinates,
  // facing the body's front: n = (r - pivot) x (l - pivot). normals[0] has
  // the left hip nearer the viewer (z_l' >= z_r'), normals[1] is its mirror.
  std::array<Vec3, 2> normals;
  std::array<Vec3, 2> leftHipDepth;  // (x, y, z) of the left hip relative to the pivot, per solution
  bool clamped = false;  // a sketched pelvis distance exceeded its T-pose one; depth set to 0
  bool edgeOn = false;   // the plane contains the view direction (|n.z| < 0.1): both normals alike
  double distanceResidual = 0;  // | |l - r| - dLeftRight | of the chosen signs, pixels
};

// Depths z_l' = +-sqrt(d_left^2 - |l' - o'|^2), z_r' = +-sqrt(d_right^2 - |r' - o'|^2)
// (paper, section 4.1), the relative sign chosen by the constraint
// |l - r| = d_left&right, the two overall signs giving the two normals.
// Error when the three points are collinear with no depth (no plane).
Expected<PelvisRecovery> recoverPelvisNormals(Vec2 pivot, Vec2 leftHip, Vec2 rightHip, const PelvisTemplate& t);

// Normal of a 3D pelvis, (r - pivot) x (l - pivot), normalized.
Vec3 pelvisNormal(Vec3 pivot, Vec3 leftHip, Vec3 rightHip);

// Angles of a unit normal (Figure 4): beta about Y, alpha about X, such that
// R_x(-alpha) R_y(beta) n = +Z. beta = atan2(-n.x, n.z), alpha = atan2(-n.y, |n.xz|).
struct NormalAngles {
  double alpha = 0, beta = 0;  // radians
};
NormalAngles normalAngles(Vec3 unitNormal);

Quat rotationX(double radians);
Quat rotationY(double radians);
// R_x(-alpha) R_y(beta): takes the normal with these angles onto +Z.
Quat toReferenceZ(NormalAngles a);

// The paper's alignment R_y(-beta') R_x(alpha') R_x(-alpha) R_y(beta), with
// (alpha, beta) the angles of `recovered` (the sketch's normal) and
// (alpha', beta') those of `database` (a database pose's normal): it takes
// the recovered normal onto the database one. Its conjugate takes the
// database pose into the sketch's view (world -> view).
Quat alignmentRotation(Vec3 recovered, Vec3 database);

}  // namespace ms
