// A closing figure laid out beside the first (sketch/layout_reading.h,
// RetrievalOptions::layout): on the real Bandai Namco clips (skips without
// the shared data), a bow drawn with its closing figure beside the first and
// no root line is found as a bow, laid out; drawn over the first, or a walk
// drawn where it goes, is read as placed.
#include <gtest/gtest.h>

#include "bench/artist_sketch.h"
#include "motion/clip_ops.h"
#include "retrieval/sketch_retrieval.h"
#include "sketch/layout_reading.h"
#include "tests/retrieval/shared_library.h"
#include "tests/test_util.h"
#include "testsupport/refine_sketch.h"

using namespace ms;

namespace {
const Clip& clipNamed(const test::SharedLibrary& sh, const std::string& name) {
  for (const Clip& c : sh.clips)
    if (c.name == name) return c;
  ADD_FAILURE() << "no clip " << name;
  return sh.clips.front();
}
// Frames [start, end] of `name` drawn exactly from yaw 60 with lines on both wrists, the closing figure and
// the lines moved `beside` figure heights to the right (0: where the motion puts them).
SketchDocument drawn(const test::SharedLibrary& sh, const std::string& name, int start, int end, double beside,
                     bool lines = true) {
  const Clip seg = subClip(clipNamed(sh, name), start, end);
  const SketchCamera camera = cameraForClip(seg, 0, 60, 8, 1000.0);
  std::vector<SketchJoint> lined;
  if (lines) lined = {SketchJoint::l_wrist, SketchJoint::r_wrist};
  SketchDocument d = sketchFromClip(seg, sh.roles, camera, lined);
  moveClosingFigure(d, {beside * tposeFigureHeight(d.tpose), 0});
  return d;
}
}  // namespace

TEST(LayoutRetrieval, ABowDrawnBesideIsFoundAsABowLaidOut) {
  MS_REQUIRE_SHARED_DATA();
  const auto& sh = test::sharedLibrary();
  RetrievalOptions o;
  o.top = 5;
  auto over = sh.retriever().retrieve(drawn(sh, "dataset-1_bow_normal_001", 20, 100, 0), o);
  auto beside = sh.retriever().retrieve(drawn(sh, "dataset-1_bow_normal_001", 20, 100, 0.6), o);
  RetrievalOptions placed = o;
  placed.layout.enabled = false;
  auto asTravel = sh.retriever().retrieve(drawn(sh, "dataset-1_bow_normal_001", 20, 100, 0.6), placed);
  ASSERT_TRUE(over.ok() && beside.ok() && asTravel.ok());
  ASSERT_FALSE(over->empty() || beside->empty() || asTravel->empty());
  EXPECT_EQ(bench::actionClass(over->front().clip), "bow");
  EXPECT_FALSE(over->front().laidOutBy.has_value()) << "drawn over the first: placed";
  EXPECT_EQ(bench::actionClass(beside->front().clip), "bow") << beside->front().clip;
  ASSERT_TRUE(beside->front().laidOutBy.has_value());
  EXPECT_NEAR(beside->front().laidOutBy->x, 0.6 * 1000.0, 100.0);
  EXPECT_NE(bench::actionClass(asTravel->front().clip), "bow")
      << "read as travel, the bow is not what the figures show";
}

TEST(LayoutRetrieval, AWalkDrawnWhereItGoesIsPlaced) {
  MS_REQUIRE_SHARED_DATA();
  const auto& sh = test::sharedLibrary();
  RetrievalOptions o;
  o.top = 5;
  auto walk = sh.retriever().retrieve(drawn(sh, "dataset-1_walk_normal_001", 40, 100, 0), o);
  ASSERT_TRUE(walk.ok());
  ASSERT_FALSE(walk->empty());
  EXPECT_EQ(bench::actionClass(walk->front().clip), "walk");
  EXPECT_FALSE(walk->front().laidOutBy.has_value());
}

// Without lines only the two postures tell a motion in place drawn beside from
// a travel: the readings laid out are fitted too (LayoutReading::candidates),
// and a bow drawn so has bows among its results, read in place.
TEST(LayoutRetrieval, WithoutLinesABowDrawnBesideHasBowsLaidOutAmongItsResults) {
  MS_REQUIRE_SHARED_DATA();
  const auto& sh = test::sharedLibrary();
  RetrievalOptions o;
  o.top = 5;
  const SketchDocument d = drawn(sh, "dataset-1_bow_normal_001", 20, 100, 0.6, false);
  ASSERT_TRUE(d.trajectories.empty());
  auto res = sh.retriever().retrieve(d, o);
  ASSERT_TRUE(res.ok());
  int laidOutBows = 0;
  for (const RetrievalResult& r : *res) laidOutBows += bench::actionClass(r.clip) == "bow" && r.laidOutBy.has_value();
  EXPECT_GE(laidOutBows, 1);
  RetrievalOptions placed = o;
  placed.layout.enabled = false;
  auto asTravel = sh.retriever().retrieve(d, placed);
  ASSERT_TRUE(asTravel.ok());
  for (const RetrievalResult& r : *asTravel) EXPECT_FALSE(r.laidOutBy.has_value());
}
