// Histogram search over the real Bandai Namco library: stored histograms,
// ranked queries, evaluation (default vs paper), exact key-pose match.
#include <gtest/gtest.h>

#include <regex>

#include "motion/library.h"
#include "retrieval/histogram_eval.h"
#include "retrieval/histogram_search.h"
#include "../test_util.h"

using namespace ms;

namespace {
// One library per test program: importing the 174 clips takes about a second.
Library& sharedLibrary() {
  static std::unique_ptr<Library> lib = [] {
    auto dir = ms::test::tempDir("histogram-search");
    auto l = Library::open((dir / "lib.sqlite").string());
    EXPECT_TRUE(l.ok());
    auto r = (*l)->import({ms::test::sharedDataDir()});
    EXPECT_EQ(r.imported, 174);
    return std::move(*l);
  }();
  return *lib;
}

std::string contentOf(const std::string& name) {
  static const std::regex re("dataset-1_([a-z-]+)_");
  std::smatch m;
  return std::regex_search(name, m, re) ? m[1].str() : "";
}

TierScores evaluate(const HistogramIndex& ix, TierEvaluation* full = nullptr) {
  std::vector<std::string> labels;
  for (const auto& n : ix.names()) labels.push_back(contentOf(n));
  auto ev = evaluateTiers(labels, [&](int q, int t) { return ix.dissimilarity(q, t); });
  if (full) *full = ev;
  return ev.all;
}
}  // namespace

TEST(HistogramSearch, HistogramsAreStoredAndReusedByTheNextBuild) {
  MS_REQUIRE_SHARED_DATA();
  HistogramSearchOptions o;
  auto first = HistogramIndex::build(sharedLibrary(), o);
  ASSERT_TRUE(first.ok()) << first.error().str();
  auto second = HistogramIndex::build(sharedLibrary(), o);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->computedCount(), 0);  // everything came from the library
  ASSERT_EQ(first->size(), 174);
  ASSERT_EQ(second->size(), 174);
  auto rec = sharedLibrary().findClip("dataset-1_bow_active_001");
  ASSERT_TRUE(rec.has_value());
  EXPECT_TRUE(sharedLibrary().getData(rec->id, "histogram32", kHistogramDataVersion).has_value());
  EXPECT_TRUE(sharedLibrary().getData(rec->id, "histogram32-default", kImprovedDataVersion).has_value());
  auto a = first->queryByIndex(3, 20), b = second->queryByIndex(3, 20);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].clip, b[i].clip);
    EXPECT_FLOAT_EQ(a[i].dissimilarity, b[i].dissimilarity);
  }
}

TEST(HistogramSearch, WalkQueryReturnsWalksFirstWithoutItself) {
  MS_REQUIRE_SHARED_DATA();
  for (auto method : {HistogramMethod::improved}) {
    HistogramSearchOptions o;
    o.method = method;
    auto ix = HistogramIndex::build(sharedLibrary(), o);
    ASSERT_TRUE(ix.ok());
    auto hits = ix->queryByName("dataset-1_walk_normal_001", 5);
    ASSERT_TRUE(hits.ok());
    ASSERT_EQ(hits->size(), 5u);
    for (const auto& h : *hits) {
      EXPECT_NE(h.clip, "dataset-1_walk_normal_001");
      EXPECT_EQ(contentOf(h.clip), "walk") << h.clip;
    }
    for (size_t i = 1; i < hits->size(); ++i) EXPECT_LE((*hits)[i - 1].dissimilarity, (*hits)[i].dissimilarity);
    // A clip object (not looked up by name) gives the same ranking.
    auto clip = sharedLibrary().loadClip("dataset-1_walk_normal_001");
    ASSERT_TRUE(clip.ok());
    auto byClip = ix->queryByClip(*clip, 5);
    ASSERT_TRUE(byClip.ok());
    for (size_t i = 0; i < 5; ++i) EXPECT_EQ((*byClip)[i].clip, (*hits)[i].clip);
  }
}

TEST(HistogramSearch, DefaultBeatsThePaperByAWideMargin) {
  MS_REQUIRE_SHARED_DATA();
  HistogramSearchOptions paper, improved;
  paper.method = HistogramMethod::paper;
  auto p = HistogramIndex::build(sharedLibrary(), paper);
  auto d = HistogramIndex::build(sharedLibrary(), improved);
  ASSERT_TRUE(p.ok() && d.ok());
  TierEvaluation ev;
  TierScores sp = evaluate(*p), sd = evaluate(*d, &ev);
  EXPECT_GE(sd.firstTier, sp.firstTier + 0.15);
  EXPECT_GE(sd.secondTier, sp.secondTier + 0.15);
  EXPECT_GE(sd.nearestNeighbor, sp.nearestNeighbor + 0.15);
  // The paper's method is far from random on this library, though (16 contents).
  EXPECT_GT(sp.nearestNeighbor, 0.3);
  EXPECT_EQ(ev.excludedClasses, (std::vector<std::string>{"dance-short", "kick", "respond"}));
  EXPECT_EQ(sd.count, 171);
}

TEST(HistogramSearch, KeyPosesOfAClipFindThatClipAtOrBeforeTheirFrames) {
  MS_REQUIRE_SHARED_DATA();
  HistogramSearchOptions o;
  o.method = HistogramMethod::paper;
  auto ix = HistogramIndex::build(sharedLibrary(), o);
  ASSERT_TRUE(ix.ok());
  auto clip = sharedLibrary().loadClip("dataset-1_guide_normal_001");
  ASSERT_TRUE(clip.ok());
  const std::vector<int> picked = {5, clip->frameCount / 2, clip->frameCount - 5};
  auto sym = keyPoseSymbols(*clip, 32, picked);
  ASSERT_TRUE(sym.ok());
  auto matches = ix->matchKeyPoses(*sym);
  const KeyPoseMatch* self = nullptr;
  for (const auto& m : matches)
    if (m.clip == clip->name) self = &m;
  ASSERT_NE(self, nullptr);
  ASSERT_EQ(self->frames.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(self->frames[k], picked[k]);  // earliest in-order match
    if (k) {
      EXPECT_GT(self->frames[k], self->frames[k - 1]);
    }
    const auto* s = &ix->data(ix->find(clip->name).value()).symbols[size_t(self->frames[k]) * 4];
    for (int i = 0; i < 4; ++i) EXPECT_EQ(s[i], (*sym)[k][i]);
  }
  EXPECT_LT(matches.size(), size_t(ix->size()));  // not everything matches
}

TEST(HistogramSearch, KeyPoseSequenceMustMatchInOrder) {
  std::vector<std::uint8_t> s = {1, 1, 1, 1,  //
                                 2, 2, 2, 2,  //
                                 3, 3, 3, 3,  //
                                 2, 2, 2, 2};
  KeyPoseSymbols a{1, 1, 1, 1}, b{2, 2, 2, 2}, c{3, 3, 3, 3};
  EXPECT_EQ(matchKeyPoseSequence(s.data(), 4, {a, c}), (std::vector<int>{0, 2}));
  EXPECT_EQ(matchKeyPoseSequence(s.data(), 4, {c, b}), (std::vector<int>{2, 3}));
  EXPECT_TRUE(matchKeyPoseSequence(s.data(), 4, {c, a}).empty());
  EXPECT_TRUE(matchKeyPoseSequence(s.data(), 4, {b, b, b}).empty());
  EXPECT_TRUE(matchKeyPoseSequence(s.data(), 4, {KeyPoseSymbols{1, 1, 1, 2}}).empty());
}

TEST(HistogramSearch, BadRequestsAreErrors) {
  MS_REQUIRE_SHARED_DATA();
  HistogramSearchOptions o;
  auto clip = sharedLibrary().loadClip("dataset-1_bow_normal_001");
  ASSERT_TRUE(clip.ok());
  auto outside = keyPoseSymbols(*clip, 32, {0, clip->frameCount});
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().str().find("frame"), std::string::npos);
  o.division = 27;
  auto bad = HistogramIndex::build(sharedLibrary(), o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().str().find("division"), std::string::npos);
  auto ix = HistogramIndex::build(sharedLibrary(), {});
  ASSERT_TRUE(ix.ok());
  auto missing = ix->queryByName("no-such-clip", 5);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().str().find("no-such-clip"), std::string::npos);
}

// The import path (storeSearchData: stored FK positions, one body-local motion
// per clip for both divisions) stores exactly what a search computes from the
// clip itself, and a second run has nothing left to do.
TEST(HistogramSearch, ImportPathStoresWhatTheSearchComputes) {
  MS_REQUIRE_SHARED_DATA();
  auto dir = ms::test::tempDir("histogram-import");
  auto lib = Library::open((dir / "lib.sqlite").string());
  ASSERT_TRUE(lib.ok());
  ASSERT_EQ((*lib)->import({ms::test::sharedDataDir()}).imported, 174);
  auto rep = storeSearchData(**lib, 2);
  EXPECT_EQ(rep.computed, 174);
  EXPECT_TRUE(rep.skipped.empty());
  EXPECT_EQ(rep.frames, (*lib)->info().frames);
  EXPECT_EQ(storeSearchData(**lib, 2).computed, 0);
  for (int division : {8, 32})
    for (auto method : {HistogramMethod::paper, HistogramMethod::improved}) {
      HistogramSearchOptions o;
      o.division = division;
      o.method = method;
      auto ix = HistogramIndex::build(**lib, o);
      ASSERT_TRUE(ix.ok());
      EXPECT_EQ(ix->computedCount(), 0) << division;  // all read back from the library
      for (const char* name : {"dataset-1_walk_normal_001", "dataset-1_punch_normal_002"}) {
        auto clip = (*lib)->loadClip(name);
        ASSERT_TRUE(clip.ok());
        auto fresh = computeClipHistograms(*clip, o);
        ASSERT_TRUE(fresh.ok());
        auto stored = ix->histograms(name);
        ASSERT_TRUE(stored.has_value());
        EXPECT_EQ(stored->symbols, fresh->symbols) << name << " " << division;
        ASSERT_EQ(stored->descriptor.size(), fresh->descriptor.size());
        for (size_t i = 0; i < fresh->descriptor.size(); ++i)
          EXPECT_NEAR(stored->descriptor[i], fresh->descriptor[i], 1e-5) << name << " " << i;
      }
    }
}
