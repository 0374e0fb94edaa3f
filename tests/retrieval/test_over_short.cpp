// The over-short segment costs of the default method (segment_prior.h,
// RetrievalOptions::durationPriorWeight / speedWeight): the costs
// themselves, and on the real Bandai Namco clips (skips without the shared
// data) that a long wave whose two figures look alike no longer gets a
// 0.2 s answer while genuinely quick motions still get short ones.
#include <gtest/gtest.h>

#include <cmath>

#include "retrieval/segment_prior.h"
#include "retrieval/sketch_retrieval.h"
#include "testsupport/synthetic_sketch.h"
#include "tests/retrieval/shared_library.h"
#include "tests/test_util.h"

using namespace ms;

namespace {

int clipIndex(const test::SharedLibrary& sh, const std::string& suffix) {
  for (size_t c = 0; c < sh.clips.size(); ++c) {
    const std::string& n = sh.clips[c].name;
    if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) return int(c);
  }
  return -1;
}

// A clean sketch (no hand noise) of frames [start, end]: the two motion
// lines of the joints that travel farthest, the figure centred, 2.5 px per cm.
SketchDocument cleanSketch(const Clip& clip, const JointRoles& roles, int start, int end, double yaw,
                           double elevation) {
  SketchNoise noise;
  noise.randomPlacement = false;
  noise.trajectories = 2;
  auto doc = syntheticSketch(clip, roles, start, end, yaw, elevation, noise, 1);
  EXPECT_TRUE(doc.ok());
  return *doc;
}

RetrievalOptions costsOff() {
  RetrievalOptions o;
  o.top = 1;
  o.prior.durationWeight = 0, o.prior.speedWeight = 0;
  return o;
}

RetrievalOptions costsOn() {  // the defaults
  RetrievalOptions o;
  o.top = 1;
  return o;
}

int frames(const RetrievalResult& r) { return r.endFrame - r.startFrame; }

}  // namespace

TEST(OverShort, CostsAreZeroWhereTheyClaim) {
  EXPECT_EQ(durationPriorCost(0.2, 0, 1), 0);
  EXPECT_EQ(durationPriorCost(1.5, 6, 1), 0);
  EXPECT_NEAR(durationPriorCost(0.5, 6, 1), 6 * std::log(2.0), 1e-12);
  EXPECT_GT(durationPriorCost(0.2, 6, 1), durationPriorCost(0.4, 6, 1));
  // Lines on still joints (both far below the floor) cost next to nothing;
  // a line 8 times its path costs; a line shorter than its path is free.
  EXPECT_LT(lineSpeedCost(10, 0.1, 50, 5), 5 * 0.2);
  EXPECT_GT(lineSpeedCost(400, 50, 50, 5), 5 * 1.3);
  EXPECT_EQ(lineSpeedCost(50, 400, 50, 5), 0);
  EXPECT_EQ(lineSpeedCost(400, 50, 50, 0), 0);
}

// bench_refine_heldout seed 404 case 58: a 42-frame (1.4 s) guide gesture
// of guide_chimpira_001 whose two figures look alike, drawn with wrist
// lines, retrieved over the library without that clip. Without the costs
// the answer is a 6-frame segment of guide_old_001 between two similar
// frames (refinement then has to push the lines through 0.2 s); with them
// a segment of at least half the drawn length.
TEST(OverShort, LongSketchWithAlikeFiguresGetsAComparableSegment) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  const int b = clipIndex(sh, "guide_chimpira_001");
  ASSERT_GE(b, 0);
  std::vector<Clip> others;
  for (size_t k = 0; k < sh.clips.size(); ++k)
    if (int(k) != b) others.push_back(sh.clips[k]);
  const SketchRetriever r = SketchRetriever::build(others);
  const int start = 80, end = 122;
  const SketchDocument doc = cleanSketch(sh.clips[b], sh.roles, start, end, 17.8, 4.6);
  auto off = r.retrieve(doc, costsOff());
  auto on = r.retrieve(doc, costsOn());
  ASSERT_TRUE(off.ok() && !off->empty());
  ASSERT_TRUE(on.ok() && !on->empty());
  EXPECT_LT(frames(off->front()), (end - start) / 3) << off->front().clip << " " << off->front().startFrame;
  EXPECT_GE(frames(on->front()), (end - start) / 2) << on->front().clip << " " << on->front().startFrame;
}

// Quick motions (0.3 s: a punch's extension, a kick) drawn from the
// library: with the costs on the answer is still the drawn segment itself,
// not a longer one around it.
TEST(OverShort, QuickMotionsStillGetShortSegments) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  const SketchRetriever& r = sh.retriever();
  struct Case {
    const char* clip;
    int start, end;  // the 9-frame window in which a limb end travels farthest
  };
  for (const Case& c : {Case{"punch_normal_002", 195, 204}, Case{"kick_normal_001", 59, 68}}) {
    const int b = clipIndex(sh, c.clip);
    ASSERT_GE(b, 0) << c.clip;
    const SketchDocument doc = cleanSketch(sh.clips[b], sh.roles, c.start, c.end, 60, 5);
    auto on = r.retrieve(doc, costsOn());
    ASSERT_TRUE(on.ok() && !on->empty());
    const RetrievalResult& top = on->front();
    EXPECT_EQ(top.clip, sh.clips[b].name);
    EXPECT_LE(std::abs(top.startFrame - c.start), 2) << c.clip;
    EXPECT_LE(std::abs(top.endFrame - c.end), 2) << c.clip;
  }
}

// The travel costs (which joints move): nothing within the margin or at
// weight 0; beyond it, w * (ln r - ln margin), growing with the overrun;
// the floor makes still joints (both lengths short) free.
TEST(OverShort, TravelOverrunCostIsZeroWithinTheMarginAndGrowsBeyondIt) {
  EXPECT_EQ(travelOverrunCost(100, 140, 10, 1.5, 40), 0);
  EXPECT_EQ(travelOverrunCost(100, 400, 10, 1.5, 0), 0);
  EXPECT_EQ(travelOverrunCost(400, 100, 10, 1.5, 40), 0);  // a path shorter than the reference is free
  EXPECT_NEAR(travelOverrunCost(90, 390, 10, 1.5, 40), 40 * (std::log(4.0) - std::log(1.5)), 1e-9);
  EXPECT_GT(travelOverrunCost(100, 800, 10, 1.5, 40), travelOverrunCost(100, 400, 10, 1.5, 40));
  EXPECT_LT(travelOverrunCost(1, 8, 50, 1.5, 40), 1e-9);  // both within the floor
}
