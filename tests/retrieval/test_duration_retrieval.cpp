// A drawing that says how long the motion takes (SketchDocument::durationSeconds), on the real library.
// run_not-confident_001, left out of the library, drawn in the artist's proportions: without a duration its
// drawings are often answered by the same performer's walk over the same ground (walk_not-confident_001,
// bench/RESULTS.md session 20); with the drawn segment's duration they are found as runs, and every result
// lasts within the duration's window (SegmentPriorSettings::targetWindow).
#include <gtest/gtest.h>

#include <random>

#include "bench/artist_sketch.h"
#include "retrieval/sketch_retrieval.h"
#include "tests/retrieval/shared_library.h"
#include "tests/test_util.h"

using namespace ms;

TEST(DurationRetrieval, ADrawnRunWithItsDurationIsFoundAsARunWhereWithoutItTheSamePerformersWalkComesFirst) {
  MS_REQUIRE_SHARED_DATA();
  const test::SharedLibrary& sh = test::sharedLibrary();
  const std::string drawn = "dataset-1_run_not-confident_001";
  std::vector<Clip> library;
  const Clip* run = nullptr;
  for (const Clip& c : sh.clips) {
    if (c.name == drawn)
      run = &c;
    else
      library.push_back(c);
  }
  ASSERT_TRUE(run);
  const SketchRetriever retriever = SketchRetriever::build(library);
  int runsWithout = 0, runsWith = 0, walkToRun = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    bench::DrawingOptions dopt;
    dopt.artistShare = 1, dopt.mirrorShare = 0;
    bench::Drawing d = bench::drawPerformance(*run, sh.roles, rng, dopt);
    const double seconds = (d.endFrame - d.startFrame) * run->frameTime;
    RetrievalOptions o;
    o.top = 5;
    auto without = retriever.retrieve(d.doc, o);
    d.doc.durationSeconds = seconds;
    auto with = retriever.retrieve(d.doc, o);
    ASSERT_TRUE(without.ok() && with.ok());
    ASSERT_FALSE(without->empty() || with->empty());
    for (const RetrievalResult& r : *with) {
      const double s = (r.endFrame - r.startFrame) * run->frameTime;
      EXPECT_GE(s, seconds / o.prior.targetWindow - run->frameTime)
          << r.clip << " " << r.startFrame << "-" << r.endFrame;
      EXPECT_LE(s, seconds * o.prior.targetWindow + run->frameTime)
          << r.clip << " " << r.startFrame << "-" << r.endFrame;
    }
    const std::string a = bench::actionClass(without->front().clip), b = bench::actionClass(with->front().clip);
    runsWithout += a == "run", runsWith += b == "run";
    walkToRun += without->front().clip == "dataset-1_walk_not-confident_001" && b == "run";
    std::printf("%s %d-%d (%.2f s): first %s without its duration, %s with it\n", drawn.c_str(), d.startFrame,
                d.endFrame, seconds, without->front().clip.c_str(), with->front().clip.c_str());
  }
  EXPECT_GE(walkToRun, 2) << "drawings answered by the performer's walk are found as runs with their duration";
  EXPECT_GE(runsWith, runsWithout + 2);
  EXPECT_GE(runsWith, 7) << "of 10";
}
