#include "retrieval/mirror_sketch.h"

namespace ms {

SketchJoint mirrorPartner(SketchJoint j) {
  switch (j) {
    case SketchJoint::l_shoulder:
      return SketchJoint::r_shoulder;
    case SketchJoint::l_elbow:
      return SketchJoint::r_elbow;
    case SketchJoint::l_wrist:
      return SketchJoint::r_wrist;
    case SketchJoint::r_shoulder:
      return SketchJoint::l_shoulder;
    case SketchJoint::r_elbow:
      return SketchJoint::l_elbow;
    case SketchJoint::r_wrist:
      return SketchJoint::l_wrist;
    case SketchJoint::l_hip:
      return SketchJoint::r_hip;
    case SketchJoint::l_knee:
      return SketchJoint::r_knee;
    case SketchJoint::l_ankle:
      return SketchJoint::r_ankle;
    case SketchJoint::r_hip:
      return SketchJoint::l_hip;
    case SketchJoint::r_knee:
      return SketchJoint::l_knee;
    case SketchJoint::r_ankle:
      return SketchJoint::l_ankle;
    case SketchJoint::l_toe:
      return SketchJoint::r_toe;
    case SketchJoint::r_toe:
      return SketchJoint::l_toe;
    default:
      return j;
  }
}

namespace {

void mirrorPoints(std::vector<InkPoint>& points, double width) {
  for (InkPoint& p : points) p.x = width - p.x, p.tiltX = -p.tiltX;
}

Figure mirrorFigure(const Figure& f, double width) {
  Figure out = f;
  for (int j = 0; j < kSketchJointCount; ++j) {
    const auto& src = f.joints[int(mirrorPartner(SketchJoint(j)))];
    out.joints[j] = src ? std::optional<Vec2>(Vec2{width - src->x, src->y}) : std::nullopt;
  }
  for (Stroke& s : out.strokes) mirrorPoints(s.points, width);
  return out;
}

}  // namespace

SketchDocument mirrorSketch(const SketchDocument& d) {
  SketchDocument out = d;
  const double w = d.canvasWidth;
  out.tpose = mirrorFigure(d.tpose, w);
  out.initial = mirrorFigure(d.initial, w);
  out.closing = mirrorFigure(d.closing, w);
  for (Trajectory& t : out.trajectories) {
    t.joint = mirrorPartner(t.joint);
    mirrorPoints(t.points, w);
  }
  return out;
}

SketchCamera mirrorCamera(const SketchCamera& c, double canvasWidth) {
  SketchCamera out = c;
  out.rotation = {c.rotation.w, c.rotation.x, -c.rotation.y, -c.rotation.z};
  out.offset = {canvasWidth - c.offset.x, c.offset.y};
  return out;
}

}  // namespace ms
