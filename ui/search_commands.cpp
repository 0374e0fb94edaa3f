// Search-tab commands: histogram search and exact key-pose match, each run
// now (start-up flags, tests) or on a worker thread (the buttons), and the
// worker job that runs them (one at a time; a newer query of a kind
// supersedes the older one, whose answer is dropped and which is asked to
// stop through its JobProgress::cancel).
#include <algorithm>
#include <utility>

#include "ui/commands.h"
#include "ui/motion_edit.h"

namespace ms::ui {

double JobProgress::fraction() const {
  const long long t = total.load(std::memory_order_relaxed);
  if (t <= 0) return -1;
  return std::clamp(double(done.load(std::memory_order_relaxed)) / double(t), 0.0, 1.0);
}

// ---------------------------------------------------------------- the job
namespace {
void launch(AppState& s, PendingSearch p) {
  auto job = std::make_unique<SearchJob>();
  job->kind = p.kind;
  job->what = std::move(p.what);
  job->startedAt = s.now;
  SearchJob* j = job.get();
  job->worker = std::thread([j, work = std::move(p.work)] {
    j->finish = work(j->progress);
    j->done.store(true, std::memory_order_release);
  });
  s.search.job = std::move(job);
}

int clipIndexByName(const AppState& s, const std::string& name) {
  for (size_t i = 0; i < s.clips.size(); ++i)
    if (s.clips[i].name == name) return int(i);
  return -1;
}
}  // namespace

void startSearchJob(AppState& s, SearchKind kind, std::string what, SearchWork work) {
  PendingSearch p{kind, std::move(what), std::move(work)};
  if (!s.search.job) {
    launch(s, std::move(p));
    return;
  }
  auto same = std::find_if(s.search.pending.begin(), s.search.pending.end(),
                           [kind](const PendingSearch& q) { return q.kind == kind; });
  if (same != s.search.pending.end())
    *same = std::move(p);  // (the replaced query is dropped: it never ran)
  else
    s.search.pending.push_back(std::move(p));
  if (s.search.job->kind == kind) {
    s.search.job->superseded = true;
    s.search.job->progress.cancel.store(true, std::memory_order_relaxed);  // stop: its answer is not wanted
  }
}

void pollSearchJob(AppState& s) {
  if (!s.search.job || !s.search.job->done.load(std::memory_order_acquire)) return;
  std::unique_ptr<SearchJob> job = std::move(s.search.job);
  job->worker.join();
  if (!job->superseded && job->finish) job->finish(s);
  if (!s.search.pending.empty()) {
    PendingSearch next = std::move(s.search.pending.front());
    s.search.pending.erase(s.search.pending.begin());
    launch(s, std::move(next));
  }
}

void cancelSearchJob(AppState& s) {
  s.search.pending.clear();
  if (!s.search.job || s.search.job->superseded) return;
  s.search.job->superseded = true;
  s.search.job->progress.cancel.store(true, std::memory_order_relaxed);
  postMessage(s, Message::info, "Search cancelled");
}

bool searchJobRunning(const AppState& s) {
  return (s.search.job && !s.search.job->superseded) || !s.search.pending.empty();
}

// ---------------------------------------------------------------- histogram search
namespace {
// The query of the Search tab's controls, or a message and nullopt.
std::optional<HistogramQuery> histogramQuery(AppState& s) {
  if (!s.histogramSearch) {
    postMessage(s, Message::warning, "Histogram search is not available in this build");
    return std::nullopt;
  }
  HistogramQuery q = s.search.query;
  q.takePath.clear();
  if (s.search.queryFromTake) {
    if (s.search.takePath.empty()) {
      postMessage(s, Message::warning, "Type the path of a take (a BVH file) first");
      return std::nullopt;
    }
    q.takePath = s.search.takePath;
    q.resultStart.reset();
    q.resultEnd.reset();
  } else if (s.search.queryFromResult) {
    if (s.chosenResult >= 0 && s.chosenResult < int(s.results.size())) {
      const auto& r = s.results[s.chosenResult];
      q.clipIndex = r.clipIndex;
      q.resultStart = r.startFrame;
      q.resultEnd = r.endFrame;
    } else if (appliedMotionShown(s)) {
      // A sketch opened with its motion: the segment that motion was refined from.
      const MotionEditInfo applied = motionEditInfo(s);  // (its range, not the retimed motion's frames)
      q.clipIndex = s.previewClip;
      q.resultStart = applied.startFrame;
      q.resultEnd = applied.endFrame;
    } else {
      postMessage(s, Message::warning, "Choose a sketch result first (Sketch tab, step 5)");
      return std::nullopt;
    }
  } else {
    q.resultStart.reset();
    q.resultEnd.reset();
  }
  if (q.takePath.empty() && (q.clipIndex < 0 || q.clipIndex >= int(s.clips.size()))) {
    postMessage(s, Message::warning, "Pick a query clip first");
    return std::nullopt;
  }
  return q;
}

std::string queryLabel(const AppState& s, const HistogramQuery& q) {
  std::string label = q.takePath.empty() ? s.clips[q.clipIndex].name : "take " + q.takePath;
  if (q.resultStart) label += " frames " + std::to_string(*q.resultStart) + "-" + std::to_string(*q.resultEnd);
  return label;
}

void installHistogramAnswer(AppState& s, const std::string& label, Expected<HistogramSearchAnswer> answer) {
  if (!answer) {
    postMessage(s, Message::error, "Search: " + answer.error().str());
    return;
  }
  s.search.hits.clear();
  for (HistogramSearchHit& h : answer->hits) {
    h.clipIndex = clipIndexByName(s, h.clip);  // the clips may have changed while it ran (a take saved)
    if (h.clipIndex >= 0) s.search.hits.push_back(std::move(h));
  }
  s.search.queryHistograms = std::move(answer->queryHistograms);
  s.search.selected = -1;
  s.search.selectedHistograms.clear();
  s.search.queryLabel = label;
  postMessage(s, Message::info, "Search: " + std::to_string(s.search.hits.size()) + " clips ranked for " + label);
}

// The search as worker work, or nullopt (with a message) when it cannot start.
std::optional<SearchWork> histogramWork(AppState& s, std::string* label) {
  auto q = histogramQuery(s);
  if (!q) return std::nullopt;
  *label = queryLabel(s, *q);
  auto task = s.histogramSearch(*q);
  if (!task) {
    postMessage(s, Message::error, "Search: " + task.error().str());
    return std::nullopt;
  }
  return SearchWork([task = std::move(*task), label = *label](JobProgress& p) -> SearchFinish {
    auto answer = std::make_shared<Expected<HistogramSearchAnswer>>(task(p));
    return [answer, label](AppState& s) { installHistogramAnswer(s, label, std::move(*answer)); };
  });
}
}  // namespace

void runHistogramSearch(AppState& s) {
  std::string label;
  auto work = histogramWork(s, &label);
  if (!work) return;
  JobProgress progress;
  (*work)(progress)(s);
}

void startHistogramSearch(AppState& s) {
  std::string label;
  if (auto work = histogramWork(s, &label)) startSearchJob(s, SearchKind::histogram, label, std::move(*work));
}

void selectSearchHit(AppState& s, int index) {
  if (index < 0 || index >= int(s.search.hits.size())) return;
  s.search.selected = index;
  const HistogramSearchHit& h = s.search.hits[index];
  showClip(s, h.clipIndex);
  s.search.selectedHistograms = h.histograms;
  if (s.search.selectedHistograms.empty() && s.clipHistograms)
    s.search.selectedHistograms = s.clipHistograms(h.clipIndex, s.search.query.division);
}

void searchFromSelectedHit(AppState& s) {
  if (s.search.selected < 0 || s.search.selected >= int(s.search.hits.size())) return;
  s.search.query.clipIndex = s.search.hits[s.search.selected].clipIndex;
  s.search.queryFromResult = false;
  s.search.queryFromTake = false;
  startHistogramSearch(s);
}

// ---------------------------------------------------------------- key poses
void addKeyPoseFromView(AppState& s) {
  if (s.previewClip < 0 || s.previewClip >= int(s.clips.size())) {
    postMessage(s, Message::warning, "Show a clip in the 3D view first, then pick its frame as a key pose");
    return;
  }
  s.search.keyPoses.push_back({s.previewClip, s.frame});
  s.search.keyPoseSearched = false;
}

void keyPosesFromSketch(AppState& s) {
  if (s.chosenResult < 0 || s.chosenResult >= int(s.results.size())) {
    postMessage(s, Message::warning,
                "Choose a Find-motion result first (Sketch tab, step 5): its first and last "
                "frames are the 3D postures of the initial and closing figures");
    return;
  }
  const ResultRow& r = s.results[s.chosenResult];
  clearKeyPoses(s);
  s.search.keyPoses = {{r.clipIndex, r.startFrame}, {r.clipIndex, r.endFrame}};
}

void clearKeyPoses(AppState& s) {
  s.search.keyPoses.clear();
  s.search.keyPoseHits.clear();
  s.search.keyPoseSearched = false;
}

namespace {
void installKeyPoseHits(AppState& s, size_t poses, Expected<std::vector<KeyPoseHit>> hits) {
  if (!hits) {
    postMessage(s, Message::error, "Key-pose search: " + hits.error().str());
    return;
  }
  s.search.keyPoseHits.clear();
  for (KeyPoseHit& h : *hits) {
    h.clipIndex = clipIndexByName(s, h.clip);
    if (h.clipIndex >= 0) s.search.keyPoseHits.push_back(std::move(h));
  }
  s.search.keyPoseSearched = true;
  postMessage(s, Message::info,
              "Key-pose search: " + std::to_string(s.search.keyPoseHits.size()) + " clips hold the " +
                  std::to_string(poses) + " key poses in order");
}

std::optional<SearchWork> keyPoseWork(AppState& s) {
  if (!s.keyPoseSearch || s.search.keyPoses.empty()) return std::nullopt;
  auto task = s.keyPoseSearch(s.search.keyPoses, s.search.query.division);
  if (!task) {
    postMessage(s, Message::error, "Key-pose search: " + task.error().str());
    return std::nullopt;
  }
  return SearchWork([task = std::move(*task), poses = s.search.keyPoses.size()](JobProgress& p) -> SearchFinish {
    auto hits = std::make_shared<Expected<std::vector<KeyPoseHit>>>(task(p));
    return [hits, poses](AppState& s) { installKeyPoseHits(s, poses, std::move(*hits)); };
  });
}
}  // namespace

void runKeyPoseSearch(AppState& s) {
  auto work = keyPoseWork(s);
  if (!work) return;
  JobProgress progress;
  (*work)(progress)(s);
}

void startKeyPoseSearch(AppState& s) {
  if (auto work = keyPoseWork(s))
    startSearchJob(s, SearchKind::keyPose, std::to_string(s.search.keyPoses.size()) + " key poses", std::move(*work));
}

}  // namespace ms::ui
