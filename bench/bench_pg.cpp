// The two library stores side by side: an SQLite file and a PostgreSQL
// server (issue 26). For each: import of the Bandai Namco folder (clips, then
// the histogram-search data, as `library import` does), and the start of a
// retrieve and a search: open + read every clip (+ build the features + one
// query), cold (the server store with no local copy) and warm (a second run:
// the local copy is current). Prints one JSON object.
// Usage: bench_pg --db postgresql://... [--data DIR] [--sketch F] [--repeat N]
//   e.g. bash tests/e2e/pg_cluster.sh start /tmp/pgb && bench_pg --db "$(cat /tmp/pgb/uri)"
//   (the database is emptied first: use a throwaway one).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "bench/bench_stats.h"
#include "motion/library.h"
#include "retrieval/histogram_search.h"
#include "retrieval/sketch_retrieval.h"
#include "sketch/document.h"

using namespace ms;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

using bench::median;

// Empties a server library: drops motionsketch's tables (the database itself stays).
bool emptyServer(const std::string& uri) {
  std::string cmd = "psql -X -q -v ON_ERROR_STOP=1 '" + uri +
                    "' -c 'DROP TABLE IF EXISTS clip_data, clips, skeletons, library_state, meta CASCADE' >/dev/null";
  return std::system(cmd.c_str()) == 0;
}

struct Start {
  double openLoadMs = 0, buildMs = 0, queryMs = 0, searchMs = 0;
  long long frames = 0;
  std::string firstClip;
};

// One retrieve start and one search start, as the CLI does them.
Start startOnce(const std::string& location, const SketchDocument& sketch) {
  Start s;
  auto t0 = Clock::now();
  auto lib = Library::open(location, LibraryMode::readOnly);
  if (!lib) {
    std::fprintf(stderr, "bench_pg: %s\n", lib.error().str().c_str());
    std::exit(2);
  }
  std::vector<Clip> clips = (*lib)->loadAllClips();
  s.openLoadMs = msSince(t0);
  auto t1 = Clock::now();
  SketchRetriever r = SketchRetriever::build(clips, {PelvisPivot::spine, 2});
  s.buildMs = msSince(t1);
  s.frames = r.store().frames;
  RetrievalOptions o;
  RetrievalStats st;
  auto res = r.retrieve(sketch, o, &st, "sketch");
  s.queryMs = st.totalMs;
  if (res && !res->empty()) s.firstClip = res->front().clip;
  auto t2 = Clock::now();
  auto lib2 = Library::open(location, LibraryMode::readOnly);
  auto ix = HistogramIndex::build(**lib2, {});
  if (ix) ix->queryByName("dataset-1_walk_normal_001", 10);
  s.searchMs = msSince(t2);
  return s;
}

nlohmann::json startJson(const Start& s) {
  return {{"open_and_read_clips_ms", s.openLoadMs},
          {"build_features_ms", s.buildMs},
          {"query_ms", s.queryMs},
          {"search_start_ms", s.searchMs},
          {"frames", s.frames},
          {"top_clip", s.firstClip}};
}
}  // namespace

int main(int argc, char** argv) {
  std::string data = std::string(MS_SHARED_DIR) + "/data/bandai-namco-1/data", uri;
  // Default sketch: the checkout's, from build/<config>/bench/bench_pg.
  std::error_code ec;
  std::string sketchPath = (fs::canonical(argv[0], ec).parent_path() / "../../../tests/ui/data/wave.msketch.json")
                               .lexically_normal()
                               .string();
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--db" && i + 1 < argc)
      uri = argv[++i];
    else if (a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if (a == "--sketch" && i + 1 < argc)
      sketchPath = argv[++i];
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: bench_pg --db postgresql://... [--data DIR] [--sketch F] [--repeat N]\n");
      return 2;
    }
  }
  if (!isServerLocation(uri)) {
    std::fprintf(stderr, "bench_pg: --db postgresql://... (a throwaway database: it is emptied) is needed\n");
    return 2;
  }
  auto sketch = loadSketch(sketchPath);
  if (!fs::is_directory(data) || !sketch) {
    std::fprintf(stderr, "bench_pg: no data at %s or no sketch at %s\n", data.c_str(), sketchPath.c_str());
    return 2;
  }
  const fs::path tmp = fs::temp_directory_path() / ("motionsketch-bench-pg-" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  setenv("MOTIONSKETCH_CACHE_DIR", (tmp / "cache").c_str(), 1);
  const std::string file = (tmp / "lib.sqlite").string();

  nlohmann::json out = {{"benchmark", "library stores"},
                        {"machine", {{"cores", std::thread::hardware_concurrency()}}},
                        {"data", data},
                        {"server", printableLocation(uri)},
                        {"repeat", repeat}};
  for (const std::string store : {"sqlite", "postgresql"}) {
    const std::string location = store == "sqlite" ? file : uri;
    std::vector<double> importMs, histogramMs;
    ImportReport rep;
    for (int r = 0; r < repeat; ++r) {
      fs::remove(file);
      if (store == "postgresql" && !emptyServer(uri)) return 2;
      fs::remove_all(tmp / "cache");
      auto t0 = Clock::now();
      auto lib = Library::open(location, LibraryMode::create);
      if (!lib) {
        std::fprintf(stderr, "bench_pg: %s\n", lib.error().str().c_str());
        return 2;
      }
      rep = (*lib)->import({data});
      importMs.push_back(msSince(t0));
      auto t1 = Clock::now();
      storeSearchData(**lib, 0);
      histogramMs.push_back(msSince(t1));
    }
    std::vector<Start> cold, warm;
    for (int r = 0; r < repeat; ++r) {
      fs::remove_all(tmp / "cache");  // no local copy: the server store pulls the whole library
      cold.push_back(startOnce(location, *sketch));
      warm.push_back(startOnce(location, *sketch));
    }
    auto pick = [](const std::vector<Start>& v) {
      std::vector<double> load;
      for (auto& s : v) load.push_back(s.openLoadMs);
      const double m = median(load);
      for (auto& s : v)
        if (s.openLoadMs == m) return s;
      return v.front();
    };
    std::uintmax_t copyBytes = 0;
    std::error_code ec;
    if (fs::is_directory(tmp / "cache"))
      for (auto& e : fs::directory_iterator(tmp / "cache", ec))
        if (e.path().extension() == ".sqlite") copyBytes += e.file_size(ec);
    out[store] = {{"clips_imported", rep.imported},
                  {"frames_imported", rep.frames},
                  {"import_ms_median", median(importMs)},
                  {"import_ms_all", importMs},
                  {"search_data_ms_median", median(histogramMs)},
                  {"cold_start", startJson(pick(cold))},
                  {"warm_start", startJson(pick(warm))},
                  {"local_copy_bytes", copyBytes}};
  }
  fs::remove_all(tmp);
  std::cout << out.dump(2) << "\n";
  return 0;
}
