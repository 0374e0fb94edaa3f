#include "sketch/facing.h"

#include <string>
#include <utility>

namespace ms {

SketchJoint mirrorJoint(SketchJoint joint) {
  const std::string name = sketchJointName(int(joint));
  if (name.size() < 2 || name[1] != '_' || (name[0] != 'l' && name[0] != 'r')) return joint;
  const std::string other = std::string(name[0] == 'l' ? "r" : "l") + name.substr(1);
  const std::optional<SketchJoint> m = sketchJointFromName(other);
  return m ? *m : joint;
}

Facing figureFacing(const Figure& figure) {
  int toward = 0, away = 0;
  for (int j = 0; j < kSketchJointCount; ++j) {
    const SketchJoint l = SketchJoint(j), r = mirrorJoint(l);
    if (r == l || sketchJointName(j)[0] != 'l' || !figure.has(l) || !figure.has(r)) continue;
    const double dx = figure.at(l).x - figure.at(r).x;
    toward += dx > 0, away += dx < 0;
  }
  return toward > away ? Facing::towardViewer : away > toward ? Facing::awayFromViewer : Facing::unknown;
}

const char* facingWords(Facing facing) {
  switch (facing) {
    case Facing::towardViewer:
      return "towards you";
    case Facing::awayFromViewer:
      return "away from you";
    case Facing::unknown:
      break;
  }
  return "not known yet";
}

void flipSides(Figure& figure) {
  for (int j = 0; j < kSketchJointCount; ++j) {
    const SketchJoint l = SketchJoint(j), r = mirrorJoint(l);
    if (r != l && sketchJointName(j)[0] == 'l') std::swap(figure.joints[int(l)], figure.joints[int(r)]);
  }
}

}  // namespace ms
