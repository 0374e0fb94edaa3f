// Issue 22: a drawing of a run by a performer the library does not hold,
// in the artist's own proportions and with a hand's noise
// (bench/artist_sketch.h), finds a run (or dash) among the other
// performers' clips. (run_normal_001 is not drawn: under 30 frames, it holds
// no more than the first strides from a standstill.)
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "bench/artist_sketch.h"
#include "retrieval/sketch_retrieval.h"
#include "tests/retrieval/shared_library.h"
#include "tests/test_util.h"

using namespace ms;

TEST(UnseenRetrieval, ADrawnRunOfAnUnseenPerformanceFindsARun) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  const std::set<std::string> drawn = {"dataset-1_run_giant_001",   "dataset-1_run_active_001",
                                       "dataset-1_dash_normal_001", "dataset-1_run_masculinity_001",
                                       "dataset-1_dash_tired_001",  "dataset-1_run_proud_001"};
  std::vector<Clip> library, performances;
  for (const Clip& c : sh.clips) (drawn.count(c.name) ? performances : library).push_back(c);
  ASSERT_EQ(performances.size(), drawn.size());
  const SketchRetriever retriever = SketchRetriever::build(library);
  std::mt19937 rng(22);
  bench::DrawingOptions dopt;
  dopt.artistShare = 1, dopt.mirrorShare = 0;
  int first = 0, top5 = 0;
  for (const Clip& b : performances) {
    const bench::Drawing d = bench::drawPerformance(b, sh.roles, rng, dopt);
    RetrievalOptions o;
    o.top = 5;
    auto res = retriever.retrieve(d.doc, o);
    ASSERT_TRUE(res.ok()) << res.error().str();
    ASSERT_FALSE(res->empty());
    for (const RetrievalResult& r : *res) EXPECT_FALSE(drawn.count(r.clip)) << r.clip << " is not in the library";
    bool found = false;
    for (size_t k = 0; k < res->size(); ++k) {
      const bool run = bench::actionClass((*res)[k].clip) == "run";
      if (k == 0) first += run;
      found |= run;
    }
    top5 += found;
    EXPECT_TRUE(found) << b.name << " " << d.startFrame << "-" << d.endFrame << ": first " << res->front().clip;
  }
  EXPECT_GE(first, int(performances.size()) - 1);
  EXPECT_EQ(top5, int(performances.size()));
}
