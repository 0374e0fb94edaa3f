// Shared set-up of the refinement tests (one test binary): a 60-frame
// segment of clip A and a sketch drawn from the projection of clip B's
// segment, aligned to A's first frame (testsupport/refine_sketch.h).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "testsupport/refine_sketch.h"

namespace ms::test {

struct RefineCase {
  Clip source, drawnFrom;
  JointRoles roles;
  SketchCamera camera;  // the camera the sketch was drawn with (1000 px figure)
  SketchDocument sketch;
};

// Clips by file name without ".bvh". Both segments start a third into their
// clip (B's no later than 60 frames before its end), or at `start` when it
// is >= 0. The camera is turned by yaw / elevation (degrees) about A's first frame.
inline RefineCase makeRefineCase(const std::string& a, const std::string& b, const std::vector<SketchJoint>& lines,
                                 double yaw, double elevation = 5, int start = -1) {
  RefineCase c;
  auto ca = loadBvhClip(sharedDataDir() + "/" + a + ".bvh");
  auto cb = loadBvhClip(sharedDataDir() + "/" + b + ".bvh");
  EXPECT_TRUE(ca.ok() && cb.ok());
  c.roles = *mapJointRoles(*ca->skeleton);
  const int sa = start >= 0 ? start : ca->frameCount / 3;
  const int sb = start >= 0 ? start : std::min(cb->frameCount / 3, cb->frameCount - 60);
  c.source = subClip(*ca, sa, sa + 59);
  c.drawnFrom = subClip(*cb, sb, sb + 59);
  alignClipTo(c.drawnFrom, c.source, c.roles);
  c.camera = cameraForClip(c.source, 0, yaw, elevation, 1000.0);
  c.sketch = sketchFromClip(c.drawnFrom, c.roles, c.camera, lines);
  return c;
}

}  // namespace ms::test
