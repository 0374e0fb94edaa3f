// The label tool's "Suggest missing joints" snaps to stroke crossings
// (sketch/joint_snap.h; its own tests are in tests/sketch/test_sketch_joint_snap.cpp).
#include <gtest/gtest.h>

#include "../sketch_strokes.h"
#include "ui/commands.h"

using namespace ms;
using namespace ms::ui;

TEST(UiJointSnap, SuggestMissingJointsPutsTheSpineWhereTheArmsCrossTheBody) {
  AppState s;
  s.doc.tpose = ms::test::stickTemplate();
  s.doc.initial = ms::test::crossedStickFigure();
  acceptJointSuggestions(s, Layer::initial);
  ASSERT_TRUE(s.doc.initial.has(SketchJoint::spine));
  EXPECT_LE(length(s.doc.initial.at(SketchJoint::spine) - Vec2{500, 230}), 1e-6);
  undo(s);
  EXPECT_FALSE(s.doc.initial.has(SketchJoint::spine));
}
