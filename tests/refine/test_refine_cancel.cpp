// Cooperative cancel of a refinement (RefineCall::cancelRequested): once
// asked to stop, refineSegment stops at its next check and returns the
// cancelled Error, without a result.
#include <gtest/gtest.h>

#include <atomic>

#include "../test_util.h"
#include "refine/refine.h"
#include "refine_case.h"

using namespace ms;

namespace {
test::RefineCase waveCase() {
  return test::makeRefineCase("dataset-1_bye_normal_001", "dataset-1_bye_happy_001",
                              {SketchJoint::r_wrist, SketchJoint::l_wrist}, -20);
}
}  // namespace

TEST(RefineCancel, ACancelAfterTheFirstIterationStopsAtTheNextCheckWithoutAResult) {
  MS_REQUIRE_SHARED_DATA();
  const test::RefineCase c = waveCase();
  // Uncancelled, the refinement asks many times (once per stage and per spline iteration) and succeeds.
  std::atomic<int> asked{0};
  RefineCall counting;
  counting.cancelRequested = [&] { return ++asked, false; };
  auto whole = refineSegment(c.source, c.roles, c.sketch, c.camera, {}, counting);
  ASSERT_TRUE(whole.ok()) << whole.error().str();
  const int askedWhole = asked.load();
  ASSERT_GT(whole->trajectorySolve.iterations, 1);
  ASSERT_GT(askedWhole, 3 + whole->trajectorySolve.iterations - 1);
  // Asked 1: before the work, 2: after the end postures, 3: before the lines' solve, 4: its first
  // iteration; the fifth question comes after that iteration and is answered "cancel".
  asked = 0;
  RefineCall cancelling;
  cancelling.cancelRequested = [&] { return ++asked >= 5; };
  auto r = refineSegment(c.source, c.roles, c.sketch, c.camera, {}, cancelling);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(isRefineCancelled(r.error())) << r.error().str();
  EXPECT_EQ(r.error().field, "cancel");
  // It stopped at once: one more question (after the lines' solve returned), none later.
  EXPECT_EQ(asked.load(), 6);
  EXPECT_LT(asked.load(), askedWhole);
}

TEST(RefineCancel, CancelledBeforeItStartsDoesNoWork) {
  MS_REQUIRE_SHARED_DATA();
  const test::RefineCase c = waveCase();
  std::atomic<bool> stop{true};
  int asked = 0;
  RefineCall call;
  call.cancelRequested = [&] { return ++asked, stop.load(); };
  auto r = refineSegment(c.source, c.roles, c.sketch, c.camera, {}, call);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(isRefineCancelled(r.error()));
  EXPECT_EQ(asked, 1);
  // An invalid option is still reported as such, not as a cancel.
  RefineOptions o;
  o.splineSpacingFrames = 0;
  auto bad = refineSegment(c.source, c.roles, c.sketch, c.camera, o, call);
  ASSERT_FALSE(bad.ok());
  EXPECT_FALSE(isRefineCancelled(bad.error())) << bad.error().str();
}
