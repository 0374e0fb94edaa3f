// The Search tab's worker job (ui/commands.h startSearchJob): searches run
// off the UI thread with a progress fraction, a newer query supersedes an
// older one (which stops), and answers land whole on the UI thread.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <thread>

#include "../test_util.h"
#include "app/gui_retrieval.h"
#include "app/gui_search.h"
#include "motion/library.h"
#include "ui/commands.h"
#include "ui_fixtures.h"

using namespace ms;
using namespace ms::ui;
using ms::test::withClips;

namespace {
// A fake histogram search: each task reports progress 1 of 4, then waits
// for `release` before answering with one hit, the clip after the query's.
struct GatedSearch {
  std::atomic<bool> release{false};
  std::atomic<int> started{0}, finished{0};
  std::atomic<std::thread::id> workerThread{};
};

void wireGatedSearch(AppState& s, std::shared_ptr<GatedSearch> g) {
  s.histogramSearch = [&s, g](const HistogramQuery& q) -> Expected<HistogramSearchTask> {
    std::string next = s.clips[(q.clipIndex + 1) % s.clips.size()].name;
    return HistogramSearchTask([g, next](JobProgress& p) -> Expected<HistogramSearchAnswer> {
      g->workerThread = std::this_thread::get_id();
      ++g->started;
      p.set(1, 4);
      while (!g->release.load()) std::this_thread::yield();
      ++g->finished;
      HistogramSearchAnswer a;
      a.hits.push_back({-1, 0.25, next, std::vector<float>(4 * 32, 1.f)});
      return a;
    });
  };
}

void waitUntil(AppState& s, const std::function<bool()>& f) {
  for (int i = 0; i < 2000000 && !f(); ++i) pollSearchJob(s), std::this_thread::yield();
}
}  // namespace

TEST(SearchJob, RunsOffTheUiThreadWithProgressAndANewerQuerySupersedesAnOlder) {
  AppState s = withClips(4);
  auto g = std::make_shared<GatedSearch>();
  wireGatedSearch(s, g);
  s.search.query.clipIndex = 0;
  startHistogramSearch(s);  // returns at once while the worker waits at the gate
  ASSERT_TRUE(s.search.job);
  EXPECT_TRUE(searchJobRunning(s));
  waitUntil(s, [&] { return g->started.load() == 1; });
  EXPECT_NE(g->workerThread.load(), std::this_thread::get_id()) << "the search runs on a worker";
  EXPECT_DOUBLE_EQ(s.search.job->progress.fraction(), 0.25);
  for (int i = 0; i < 100; ++i) pollSearchJob(s);  // frames go on; nothing lands yet
  EXPECT_TRUE(s.search.hits.empty());

  // Two newer queries while it runs: the first is superseded, only the newest waits.
  s.search.query.clipIndex = 1;
  startHistogramSearch(s);
  s.search.query.clipIndex = 2;
  startHistogramSearch(s);
  EXPECT_TRUE(s.search.job->superseded);
  ASSERT_EQ(s.search.pending.size(), 1u);
  EXPECT_EQ(s.search.pending[0].what, "clip2");
  g->release = true;
  waitUntil(s, [&] { return !s.search.job && s.search.pending.empty(); });
  EXPECT_EQ(g->started.load(), 2) << "the superseded query clip1 never ran";
  EXPECT_EQ(g->finished.load(), 2);
  ASSERT_EQ(s.search.hits.size(), 1u) << "only the newest answer landed";
  EXPECT_EQ(s.search.hits[0].clip, "clip3");
  EXPECT_EQ(s.search.hits[0].clipIndex, 3) << "the name is resolved to the clip's index on the UI thread";
  EXPECT_EQ(s.search.queryLabel, "clip2");
  EXPECT_FALSE(searchJobRunning(s));
  selectSearchHit(s, 0);
  EXPECT_EQ(s.search.selectedHistograms.size(), 4u * 32) << "the hit carries its histograms";

  // Cancel: the running answer is dropped, nothing queued runs.
  g->release = false;
  s.search.hits.clear();
  s.search.query.clipIndex = 0;
  startHistogramSearch(s);
  s.search.query.clipIndex = 1;
  startHistogramSearch(s);
  cancelSearchJob(s);
  EXPECT_FALSE(searchJobRunning(s));
  g->release = true;
  waitUntil(s, [&] { return !s.search.job; });
  EXPECT_TRUE(s.search.hits.empty());
  EXPECT_EQ(g->started.load(), 3);
}

TEST(SearchJob, AKeyPoseMatchDoesNotSupersedeAHistogramSearch) {
  AppState s = withClips(3);
  auto g = std::make_shared<GatedSearch>();
  wireGatedSearch(s, g);
  s.keyPoseSearch = [](const std::vector<KeyPoseRef>& refs, int) -> Expected<KeyPoseSearchTask> {
    return KeyPoseSearchTask([n = refs.size()](JobProgress&) -> Expected<std::vector<KeyPoseHit>> {
      return std::vector<KeyPoseHit>{{-1, std::vector<int>(n, 7), "clip1"}, {-1, {1}, "not in the library"}};
    });
  };
  s.search.query.clipIndex = 0;
  startHistogramSearch(s);
  s.search.keyPoses = {{0, 7}};
  startKeyPoseSearch(s);
  EXPECT_FALSE(s.search.job->superseded);
  g->release = true;
  waitUntil(s, [&] { return !s.search.job && s.search.pending.empty(); });
  ASSERT_EQ(s.search.hits.size(), 1u);
  ASSERT_EQ(s.search.keyPoseHits.size(), 1u) << "a hit of a clip the window does not have is left out";
  EXPECT_EQ(s.search.keyPoseHits[0].clipIndex, 1);
  EXPECT_TRUE(s.search.keyPoseSearched);
}

TEST(SearchJob, ARealLibrarySearchRunsOnTheWorkerWithItsOwnConnection) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  ms::test::openSharedClipLibrary(
      s, "ui-search-job", {"dataset-1_walk_normal_001", "dataset-1_walk_active_001", "dataset-1_bow_active_001"});
  ASSERT_EQ(s.clips.size(), 3u);
  ms::app::wireHistogramSearch(s);
  int walk = -1;
  for (int i = 0; i < 3; ++i)
    if (s.clips[i].name == "dataset-1_walk_normal_001") walk = i;
  ASSERT_GE(walk, 0);
  s.search.query.clipIndex = walk;
  startHistogramSearch(s);
  ASSERT_TRUE(s.search.job);
  waitUntil(s, [&] { return !s.search.job; });
  ASSERT_EQ(s.search.hits.size(), 2u) << (s.messages.empty() ? "" : s.messages.back().text);
  EXPECT_EQ(s.clips[s.search.hits[0].clipIndex].name, "dataset-1_walk_active_001") << "the other walk ranks first";
  EXPECT_EQ(s.search.queryHistograms.size(), 4u * 32);
  // The same answer as a search run now, on the UI thread.
  auto async = s.search.hits;
  runHistogramSearch(s);
  ASSERT_EQ(s.search.hits.size(), async.size());
  for (size_t i = 0; i < async.size(); ++i) {
    EXPECT_EQ(s.search.hits[i].clip, async[i].clip);
    EXPECT_EQ(s.search.hits[i].dissimilarity, async[i].dissimilarity);
  }
  selectSearchHit(s, 0);
  EXPECT_EQ(s.search.selectedHistograms, s.clipHistograms(s.search.hits[0].clipIndex, 32));
  EXPECT_EQ(s.search.selectedHistograms.size(), 4u * 32);
}

// A newer query stops the older one at its next check (JobProgress::cancel):
// the newer one starts while the older one's gate is still shut.
TEST(SearchJob, ANewerQueryStopsTheOlderOneItDoesNotRunToItsEnd) {
  AppState s = withClips(4);
  std::atomic<int> started{0}, stoppedOnCancel{0};
  std::atomic<bool> release{false};
  s.histogramSearch = [&](const HistogramQuery& q) -> Expected<HistogramSearchTask> {
    std::string clip = s.clips[q.clipIndex].name;
    return HistogramSearchTask([&, clip](JobProgress& p) -> Expected<HistogramSearchAnswer> {
      ++started;
      for (int done = 0; !release.load(); done = (done + 1) % 100) {  // the search loop: checks cancel per clip
        p.set(done, 100);
        if (p.cancelled()) {
          ++stoppedOnCancel;
          return Error{"", 0, "", "search cancelled"};
        }
        std::this_thread::yield();
      }
      HistogramSearchAnswer a;
      a.hits.push_back({-1, 0.5, clip, {}});
      return a;
    });
  };
  s.search.query.clipIndex = 0;
  startHistogramSearch(s);
  waitUntil(s, [&] { return started.load() == 1; });
  s.search.query.clipIndex = 1;
  startHistogramSearch(s);
  EXPECT_TRUE(s.search.job->progress.cancelled()) << "the superseded search is asked to stop";
  waitUntil(s, [&] { return started.load() == 2; });
  EXPECT_EQ(started.load(), 2) << "the newer query started without the older one running to its end";
  EXPECT_EQ(stoppedOnCancel.load(), 1);
  ASSERT_TRUE(s.search.job);
  EXPECT_FALSE(s.search.job->progress.cancelled()) << "the newer one runs on";
  release = true;
  waitUntil(s, [&] { return !s.search.job; });
  ASSERT_EQ(s.search.hits.size(), 1u);
  EXPECT_EQ(s.search.hits[0].clip, "clip1");
  // Cancel stops the running one too.
  release = false;
  startHistogramSearch(s);
  waitUntil(s, [&] { return started.load() == 3; });
  cancelSearchJob(s);
  waitUntil(s, [&] { return !s.search.job; });
  EXPECT_FALSE(s.search.job) << "Cancel stopped the search without its gate opening";
  EXPECT_EQ(stoppedOnCancel.load(), 2);
}

// The real search (app/gui_search.cpp): an index build stops on cancel at
// its next clip, unless a newer prepared search needs that same index: then
// it finishes it (the newer one reuses it) and only the older answer is dropped.
TEST(SearchJob, ARealIndexBuildStopsOnCancelUnlessANewerSearchNeedsItsIndex) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;  // (no histograms stored yet: the index build computes them)
  ms::test::openSharedClipLibrary(
      s, "ui-search-cancel", {"dataset-1_walk_normal_001", "dataset-1_walk_active_001", "dataset-1_bow_active_001"});
  ASSERT_EQ(s.clips.size(), 3u);
  ms::app::wireHistogramSearch(s);
  HistogramQuery q;
  q.clipIndex = 0;
  {  // Cancelled, nobody else wants the index: it stops after its first clip.
    auto task = s.histogramSearch(q);
    ASSERT_TRUE(task.ok());
    JobProgress p;
    p.cancel = true;
    auto answer = (*task)(p);
    ASSERT_FALSE(answer.ok());
    EXPECT_NE(answer.error().str().find("cancelled"), std::string::npos) << answer.error().str();
    EXPECT_EQ(p.done.load(), 1) << "the build stopped at its first clip";
    EXPECT_EQ(p.total.load(), 3);
    EXPECT_TRUE(s.clipHistograms(0, 32).empty()) << "no index was kept";
  }
  {  // Cancelled while a newer search of the same index waits: the build finishes for it.
    auto older = s.histogramSearch(q);
    q.clipIndex = 1;
    auto newer = s.histogramSearch(q);
    ASSERT_TRUE(older.ok() && newer.ok());
    JobProgress p;
    p.cancel = true;
    EXPECT_FALSE((*older)(p).ok()) << "the older answer is not given";
    EXPECT_EQ(p.done.load(), 3) << "the index was built whole";
    EXPECT_EQ(s.clipHistograms(0, 32).size(), 4u * 32) << "and kept";
    JobProgress p2;
    auto answer = (*newer)(p2);
    ASSERT_TRUE(answer.ok()) << answer.error().str();
    EXPECT_EQ(answer->hits.size(), 2u);
    EXPECT_EQ(p2.total.load(), 0) << "the newer search built nothing: the index was there";
  }
}

// Find motion's progress (RetrievalJob::progress): the first search counts
// the per-frame store's frames, then the posture pass over every frame of
// the clips and of their mirror images; done reaches total.
TEST(SearchJob, FindMotionReportsTheFramesOfItsPosturePass) {
  MS_REQUIRE_SHARED_DATA();
  AppState s;
  ms::test::openSharedClipLibrary(s, "ui-retrieval-progress",
                                  {"dataset-1_walk_normal_001", "dataset-1_bow_active_001"});
  ASSERT_EQ(s.clips.size(), 2u);
  ms::app::wireRetrieval(s);
  ASSERT_TRUE(openDocument(s, std::string(MS_UI_TEST_DATA) + "/wave.msketch.json"));
  long long frames = 0;
  for (const Clip& c : s.clips) frames += c.frameCount;
  for (int search = 0; search < 2; ++search) {  // with the store built, then with it cached
    JobProgress p;
    auto r = s.retrieve(s.doc, p);
    ASSERT_TRUE(r.ok()) << r.error().str();
    EXPECT_EQ(p.total.load(), 2 * frames) << "every frame, of the clips and of their mirror images";
    EXPECT_EQ(p.done.load(), p.total.load());
    EXPECT_DOUBLE_EQ(p.fraction(), 1.0);
  }
  // On the worker: the job carries the same progress while it runs.
  startRetrieval(s);
  ASSERT_TRUE(s.retrievalJob);
  while (!s.retrievalJob->done.load()) std::this_thread::yield();
  EXPECT_EQ(s.retrievalJob->progress.done.load(), 2 * frames);
  pollRetrieval(s);
  EXPECT_FALSE(s.results.empty());
}
