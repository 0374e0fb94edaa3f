// The 3D view's scene for the current frame: ground grid, onion skin of key
// poses along the shown range, ribbons of the joints bound to trajectory
// lines, and the skeleton of the current frame.
#include <algorithm>

#include "ui/keys_tab.h"
#include "ui/panels.h"
#include "ui/script_tab.h"

namespace ms::ui {

namespace {
std::vector<Vec3> poseAt(const AppState& s, int frame) {
  const Clip& c = s.clips[s.previewClip];
  int J = c.jointCount();
  std::vector<Vec3> out(J);
  const float* p = &s.previewPositions[size_t(frame) * J * 3];
  for (int j = 0; j < J; ++j) out[j] = {p[3 * j], p[3 * j + 1], p[3 * j + 2]};
  return out;
}
}  // namespace

Scene buildViewportScene(const AppState& s, bool withJointIds) {
  Scene scene;
  addGroundGrid(scene, 50, 500, s.camera.target);
  if (s.tab == SideTab::glove && !s.glove.livePositions.empty()) {  // the puppet, live
    addSkeleton(scene, s.glove.livePositions, s.glove.parents, {0.86f, 0.82f, 0.74f, 1}, {0.45f, 0.85f, 0.55f, 1},
                2.6, withJointIds);
    if (!s.glove.targetPositions.empty())  // the Learn page's target pose, beside it
      addSkeleton(scene, s.glove.targetPositions, s.glove.parents, {0.45f, 0.6f, 0.95f, 0.8f},
                  {0.45f, 0.6f, 0.95f, 0.8f}, 2.0, false);
    return scene;
  }
  if (addScriptFigures(s, scene)) return scene;
  if (addKeysFigures(s, scene))
    return scene;  // the Keys tab's motion through its keys  // the Script tab's characters instead of a clip
  if (s.previewClip < 0 || s.previewClip >= int(s.clips.size())) return scene;
  const Clip& c = s.clips[s.previewClip];
  std::vector<int> parents;
  for (const auto& j : c.skeleton->joints) parents.push_back(j.parent);
  // Joints above the one that carries the body (e.g. Bandai Namco's static
  // joint_Root at the origin) are not part of the figure: no bone to them.
  int bodyRoot = s.roles ? (*s.roles)[SketchJoint::root] : -1;
  if (bodyRoot > 0) parents[bodyRoot] = -1;
  if (s.onionSkin && s.rangeEnd > s.rangeStart) {
    // Ghosts at the figure's scale: in perspective a pose nearer the camera
    // (a walk coming closer) would look larger than the figure, so each is
    // scaled about its root by its depth over the figure's.
    const int root = bodyRoot >= 0 ? bodyRoot : 0;
    const double figureDepth = s.camera.project(poseAt(s, s.frame)[root], 1000, 1000).depth;
    const int ghosts = 3;
    for (int g = 0; g <= ghosts; ++g) {
      int f = s.rangeStart + (s.rangeEnd - s.rangeStart) * g / ghosts;
      if (std::abs(f - s.frame) < 3) continue;
      float t = float(g) / ghosts;
      Rgba col{0.45f + 0.4f * t, 0.55f, 0.95f - 0.5f * t, 0.30f};
      std::vector<Vec3> pose = poseAt(s, f);
      const double depth = s.camera.project(pose[root], 1000, 1000).depth;
      if (!s.camera.orthographic && figureDepth > 1 && depth > 1) {
        const double k = std::clamp(depth / figureDepth, 0.25, 4.0);
        const Vec3 r = pose[root];
        for (Vec3& p : pose) p = r + (p - r) * k;
      }
      addSkeleton(scene, pose, parents, col, col, 1.6, false);
    }
  }
  if (s.showRibbons && s.roles) {
    LayerColor lc = layerColor(Layer::trajectories);
    for (const auto& t : s.doc.trajectories) {
      int j = (*s.roles)[t.joint];
      if (j < 0) continue;
      std::vector<Vec3> path;
      for (int f = s.rangeStart; f <= s.rangeEnd; ++f) path.push_back(poseAt(s, f)[j]);
      addRibbon(scene, path, {lc.r / 255.f, lc.g / 255.f, lc.b / 255.f, 0.9f}, 1.5);
    }
  }
  addSkeleton(scene, poseAt(s, s.frame), parents, {0.86f, 0.82f, 0.74f, 1}, {0.95f, 0.62f, 0.25f, 1}, 2.6,
              withJointIds);
  return scene;
}

}  // namespace ms::ui
