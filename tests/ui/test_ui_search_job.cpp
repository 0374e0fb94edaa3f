// The Search tab's worker job (ui/commands.h startSearchJob): searches run
// off the UI thread with a progress fraction, a newer query supersedes an
// older one, and answers land whole on the UI thread; and the live stroke in
// the recovery file.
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

using namespace ms;
using namespace ms::ui;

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

AppState withClips(int n) {
  AppState s;
  for (int i = 0; i < n; ++i) {
    Clip c;
    c.name = "clip" + std::to_string(i);
    s.clips.push_back(c);
  }
  return s;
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
  auto dir = ms::test::tempDir("ui-search-job");
  std::string db = (dir / "lib.sqlite").string();
  {
    auto lib = Library::open(db);
    ASSERT_TRUE(lib.ok());
    (*lib)->import({ms::test::sharedDataDir() + "/dataset-1_walk_normal_001.bvh",
                    ms::test::sharedDataDir() + "/dataset-1_walk_active_001.bvh",
                    ms::test::sharedDataDir() + "/dataset-1_bow_active_001.bvh"});
  }
  AppState s;
  openLibrary(s, db);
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
  auto dir = ms::test::tempDir("ui-search-cancel");
  std::string db = (dir / "lib.sqlite").string();
  {
    auto lib = Library::open(db);
    ASSERT_TRUE(lib.ok());
    (*lib)->import({ms::test::sharedDataDir() + "/dataset-1_walk_normal_001.bvh",
                    ms::test::sharedDataDir() + "/dataset-1_walk_active_001.bvh",
                    ms::test::sharedDataDir() + "/dataset-1_bow_active_001.bvh"});  // no histograms stored yet
  }
  AppState s;
  openLibrary(s, db);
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

TEST(LiveStrokeRecovery, AStrokeBeingDrawnIsInTheRecoveryFileAndComesBack) {
  auto dir = ms::test::tempDir("ui-live-stroke");
  AppState s;
  s.recoveryPath = (dir / "recovery.msketch.json").string();
  s.autosaveSeconds = 1;
  s.now = 10;
  s.lastAutosaveTime = 9.5;
  s.penDown = true;
  beginStroke(s, {100, 100}, 0, 0.8, 0, 0);
  for (int i = 1; i <= 40; ++i) extendStroke(s, {100.0 + 5 * i, 100.0 + 2 * i}, 0.01 * i, 0.8, 0, 0);
  EXPECT_FALSE(autosaveIfDue(s)) << "not before the interval";
  s.now = 10.6;
  ASSERT_TRUE(autosaveIfDue(s)) << "the stroke being drawn is autosaved at the interval";
  EXPECT_FALSE(std::filesystem::exists(s.recoveryPath + ".tmp"));
  s.now = 12;
  EXPECT_FALSE(autosaveIfDue(s)) << "it did not grow";
  const size_t atFirstSave = s.liveStroke->points.size();
  for (int i = 41; i <= 60; ++i) extendStroke(s, {100.0 + 5 * i, 100.0 + 2 * i}, 0.01 * i, 0.8, 0, 0);
  ASSERT_TRUE(autosaveIfDue(s));
  EXPECT_FALSE(s.dirty) << "a live stroke alone is no edit";
  // The crash: a new session finds the stroke, point for point.
  AppState t;
  t.recoveryPath = s.recoveryPath;
  checkRecovery(t);
  ASSERT_TRUE(t.recoveryOffer);
  acceptRecovery(t);
  ASSERT_EQ(t.doc.initial.strokes.size(), 1u);
  const auto& got = t.doc.initial.strokes[0].points;
  const auto& drawn = s.liveStroke->points;
  ASSERT_EQ(got.size(), drawn.size());
  EXPECT_GT(got.size(), atFirstSave);
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, drawn[i].x, 1e-3);
    EXPECT_NEAR(got[i].y, drawn[i].y, 1e-3);
    EXPECT_NEAR(got[i].t, drawn[i].t, 1e-3);
  }
  // Pen-up commits it (one stroke, saved at once); no duplicate in the file.
  s.penDown = false;
  endStroke(s);
  ASSERT_TRUE(autosaveIfDue(s));
  AppState u;
  u.recoveryPath = s.recoveryPath;
  checkRecovery(u);
  ASSERT_TRUE(u.recoveryOffer);
  EXPECT_EQ(u.recoveryOffer->initial.strokes.size(), 1u);
}

TEST(LiveStrokeRecovery, ALineBeingDrawnIsRecoveredAsALineOfTheNearestJoint) {
  AppState s;
  s.doc.initial.joints[int(SketchJoint::root)] = Vec2{300, 300};
  s.doc.initial.joints[int(SketchJoint::r_wrist)] = Vec2{100, 200};
  s.layer = Layer::trajectories;
  beginStroke(s, {105, 195}, 0, 1, 0, 0);
  for (int i = 1; i <= 10; ++i) extendStroke(s, {105.0 + 10 * i, 195.0}, 0.02 * i, 1, 0, 0);
  SketchDocument d = documentWithLiveStroke(s);
  ASSERT_EQ(d.trajectories.size(), 1u);
  EXPECT_EQ(d.trajectories[0].joint, SketchJoint::r_wrist);
  EXPECT_EQ(d.trajectories[0].points.size(), s.liveStroke->points.size());
  EXPECT_TRUE(s.doc.trajectories.empty()) << "the document itself is unchanged";
  // A stroke dropped without an edit leaves the recovery file too.
  auto dir = ms::test::tempDir("ui-live-dropped");
  s.recoveryPath = (dir / "recovery.msketch.json").string();
  s.now = 5;
  ASSERT_TRUE(autosaveIfDue(s));
  s.liveStroke.reset();
  s.now = 7;
  ASSERT_TRUE(autosaveIfDue(s));
  auto back = loadSketch(s.recoveryPath);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(back->trajectories.empty());
}

// Find motion's progress (RetrievalJob::progress): the first search counts
// the per-frame store's frames, then the posture pass over every frame of
// the clips and of their mirror images; done reaches total.
TEST(SearchJob, FindMotionReportsTheFramesOfItsPosturePass) {
  MS_REQUIRE_SHARED_DATA();
  auto dir = ms::test::tempDir("ui-retrieval-progress");
  std::string db = (dir / "lib.sqlite").string();
  {
    auto lib = Library::open(db);
    ASSERT_TRUE(lib.ok());
    (*lib)->import({ms::test::sharedDataDir() + "/dataset-1_walk_normal_001.bvh",
                    ms::test::sharedDataDir() + "/dataset-1_bow_active_001.bvh"});
  }
  AppState s;
  openLibrary(s, db);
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
