#include "recon/sketch_view.h"

namespace ms {

Expected<double> tposeScale(const Figure& tpose, std::span<const double> boneLengths3D, const std::string& file) {
  const auto& bones = sketchBones();
  double sum2 = 0, sum3 = 0;
  for (int b = 0; b < kPostureBones; ++b) {
    auto [p, c] = bones[b];
    for (SketchJoint j : {p, c})
      if (!tpose.has(j)) return Error{file, 0, std::string("tpose.joints.") + sketchJointName(j), "missing"};
    double l2 = length(tpose.at(c) - tpose.at(p));
    if (l2 < 0.5)
      return Error{file, 0, std::string("tpose.joints.") + sketchJointName(c),
                   std::string("T-pose bone ") + sketchJointName(p) + "-" + sketchJointName(c) +
                       " has zero length on the canvas"};
    if (b >= int(boneLengths3D.size()) || !(boneLengths3D[b] > 0))
      return Error{file, 0, std::string("skeleton.") + sketchJointName(c),
                   std::string("the skeleton's bone ") + sketchJointName(p) + "-" + sketchJointName(c) +
                       " has zero length"};
    sum2 += l2;
    sum3 += boneLengths3D[b];
  }
  return sum2 / sum3;
}

namespace {
SketchJoint pivotJoint(PelvisPivot p) { return p == PelvisPivot::root ? SketchJoint::root : SketchJoint::spine; }
}  // namespace

PelvisTemplate pelvisTemplate(const Figure& t, PelvisPivot pivot) {
  Vec2 o = t.at(pivotJoint(pivot)), l = t.at(SketchJoint::l_hip), r = t.at(SketchJoint::r_hip);
  return {length(l - o), length(r - o), length(l - r)};
}

Expected<PelvisRecovery> recoverFigureNormals(const Figure& f, const PelvisTemplate& t, PelvisPivot pivot) {
  return recoverPelvisNormals(canvasToView(f.at(pivotJoint(pivot))), canvasToView(f.at(SketchJoint::l_hip)),
                              canvasToView(f.at(SketchJoint::r_hip)), t);
}

SketchCamera anchoredCamera(Quat worldToView, double scale, Vec3 worldAnchor, Vec2 canvasAnchor) {
  SketchCamera cam{worldToView, scale, {0, 0}};
  Vec2 p = cam.project(worldAnchor);
  cam.offset = canvasAnchor - p;
  return cam;
}

}  // namespace ms
