// `motionsketch search` (histogram similarity search), `search eval` (first
// tier / second tier / nearest neighbour over a labelled library) and
// `search keypose` (exact key-pose match). See docs/search.md.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "app/cli.h"
#include "app/progress.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/library.h"
#include "retrieval/histogram_eval.h"
#include "retrieval/histogram_search.h"

namespace ms::cli {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct SearchArgs {
  std::string query, db, method = "default", classRegex, poses, frames;
  int division = 32, top = 10;
  bool json = false, mirror = false;
};

// The paper's all-class rows (Tables 4.1 and 4.2), on its own 61-motion database.
struct PaperRow {
  double first, second, nearest;
};
PaperRow paperAllClasses(int division) {
  return division == 32 ? PaperRow{0.566471, 0.711770, 0.786885} : PaperRow{0.533425, 0.687945, 0.655738};
}
struct PaperClassRow {
  const char* name;
  PaperRow row;
  int count;
};
// Table 4.1 (32 divisions) and Table 4.2 (8 divisions), per class.
std::vector<PaperClassRow> paperTable(int division) {
  if (division == 32)
    return {{"walk", {0.905229, 0.996732, 1.000000}, 18},
            {"jump", {0.393939, 0.621212, 0.666667}, 12},
            {"tumble", {0.400000, 0.555556, 0.800000}, 10},
            {"rise", {0.523810, 0.666667, 1.000000}, 7},
            {"sit down a chair", {0.533333, 0.633333, 0.833333}, 6},
            {"kick by right leg", {0.416667, 0.666667, 0.250000}, 4},
            {"throw by right hand", {0.250000, 0.333333, 0.250000}, 4}};
  return {{"walk", {0.937908, 1.000000, 1.000000}, 18},
          {"jump", {0.295455, 0.575758, 0.500000}, 12},
          {"tumble", {0.377778, 0.688889, 0.700000}, 10},
          {"rise", {0.380952, 0.547619, 0.428571}, 7},
          {"sit down a chair", {0.666667, 0.666667, 0.833333}, 6},
          {"kick by right leg", {0.250000, 0.333333, 0.250000}, 4},
          {"throw by right hand", {0.166667, 0.250000, 0.000000}, 4}};
}

void addCommonOptions(CLI::App* c, SearchArgs& a) {
  c->add_option("--db", a.db, "Library file (default $MOTIONSKETCH_DB or the user data folder)");
  c->add_option("--division", a.division, "Spatial quantisation: 8 octants or 32 subspaces")
      ->check(CLI::IsMember({8, 32}));
  c->add_option("--method", a.method, "paper (section 4 as published) or default (improved)")
      ->check(CLI::IsMember({"paper", "default"}));
  c->add_flag("--mirror", a.mirror, "Default method: also compare the query mirrored left/right (best of both)");
  c->add_flag("--json", a.json, "Print one JSON object on stdout");
}

// Opens the library and builds the index, computing missing histograms (stored for next time).
Expected<HistogramIndex> openIndex(const SearchArgs& a, std::unique_ptr<Library>& lib, double& buildMs) {
  // Read-write: histograms computed now are stored for the next search.
  auto l = Library::open(resolveDb(a.db), LibraryMode::readWrite);
  if (!l) return l.error();
  lib = std::move(*l);
  HistogramSearchOptions o;
  o.division = a.division;
  o.method = a.method == "paper" ? HistogramMethod::paper : HistogramMethod::improved;
  o.settings.mirrorInvariant = a.mirror;
  auto t0 = Clock::now();
  ProgressBar bar("histograms");
  o.progress = [&](int d, int t) {
    if (d % 64 == 0 || d == t) bar.update(d, t, "");
  };
  auto ix = HistogramIndex::build(*lib, o);
  buildMs = msSince(t0);
  if (auto f = lib->failure()) return *f;  // a server library that went away mid-read
  if (const auto& f = lib->dataWriteFailure())  // the search goes on; the next one computes them again
    std::fprintf(stderr, "motionsketch: warning: %s\n", f->str().c_str());
  if (ix)
    for (const auto& e : ix->skipped())
      std::fprintf(stderr, "motionsketch: left out of the search: %s\n", e.str().c_str());
  return ix;
}

bool looksLikeFile(const std::string& q) {
  return q.size() > 4 && (q.ends_with(".bvh") || q.ends_with(".BVH") || std::filesystem::exists(q));
}

// A clip named in the library, else a BVH file.
Expected<Clip> loadQueryClip(const std::string& q, const Library& lib) {
  if (!looksLikeFile(q)) {
    if (lib.findClip(q)) return lib.loadClip(q);
    return Error{"", 0, "query", "'" + q + "' is neither a clip in " + lib.path() + " nor a BVH file"};
  }
  return loadBvhClip(q);
}

int fail(const Error& e) {
  std::fprintf(stderr, "motionsketch: %s\n", e.str().c_str());
  return kBadInput;
}

int runSearch(const SearchArgs& a) {
  if (a.query.empty()) {
    std::fprintf(stderr, "motionsketch: search needs --query CLIP_OR_BVH (or a subcommand: eval, keypose)\n");
    return kBadInput;
  }
  std::unique_ptr<Library> lib;
  double buildMs = 0;
  auto ix = openIndex(a, lib, buildMs);
  if (!ix) return ix.error().message.rfind(kLibraryBusyMessage, 0) == 0 ? (fail(ix.error()), kBusy) : fail(ix.error());
  auto t0 = Clock::now();
  Expected<std::vector<HistogramHit>> hits = Error{};
  if (!looksLikeFile(a.query) && ix->find(a.query)) {
    hits = ix->queryByName(a.query, a.top);
  } else {
    auto clip = loadQueryClip(a.query, *lib);
    if (!clip) return fail(clip.error());
    hits = ix->queryByClip(*clip, a.top);
  }
  if (!hits) return fail(hits.error());
  double queryMs = msSince(t0);
  if (a.json) {
    nlohmann::json j = {{"query", a.query},
                        {"method", a.method},
                        {"division", a.division},
                        {"results", nlohmann::json::array()},
                        {"histograms_computed", ix->computedCount()},
                        {"timing_ms", {{"index", buildMs}, {"query", queryMs}}}};
    for (const auto& h : *hits) j["results"].push_back({{"clip", h.clip}, {"dissimilarity", h.dissimilarity}});
    std::cout << j.dump() << "\n";
  } else {
    std::printf("%s (%s method, %d divisions, %d clips):\n", a.query.c_str(), a.method.c_str(), a.division, ix->size());
    for (size_t r = 0; r < hits->size(); ++r)
      std::printf("%3zu  %.4f  %s\n", r + 1, (*hits)[r].dissimilarity, (*hits)[r].clip.c_str());
  }
  return hits->empty() ? kNothing : kOk;
}

int runEval(const SearchArgs& a) {
  std::regex re;
  try {
    re = std::regex(a.classRegex);
  } catch (const std::regex_error& e) {
    return fail(Error{"", 0, "--class-regex", std::string("not a valid regular expression: ") + e.what()});
  }
  if (re.mark_count() < 1) return fail(Error{"", 0, "--class-regex", "needs a capture group (the class)"});
  std::unique_ptr<Library> lib;
  double buildMs = 0;
  auto ix = openIndex(a, lib, buildMs);
  if (!ix) return ix.error().message.rfind(kLibraryBusyMessage, 0) == 0 ? (fail(ix.error()), kBusy) : fail(ix.error());
  std::vector<std::string> labels;
  for (const auto& n : ix->names()) {
    std::smatch m;
    labels.push_back(std::regex_search(n, m, re) ? m[1].str() : "");
  }
  auto t0 = Clock::now();
  auto ev = evaluateTiers(labels, [&](int q, int t) { return ix->dissimilarity(q, t); });
  double evalMs = msSince(t0);
  PaperRow paper = paperAllClasses(a.division);
  auto scores = [](const TierScores& s) {
    return nlohmann::json{{"first_tier", s.firstTier}, {"second_tier", s.secondTier},
                          {"nearest_neighbor", s.nearestNeighbor}, {"count", s.count}};
  };
  if (a.json) {
    nlohmann::json j = {
        {"method", a.method},
        {"division", a.division},
        {"mirror", a.mirror},
        {"classes", nlohmann::json::object()},
        {"all", scores(ev.all)},
        {"excluded_classes", ev.excludedClasses},
        {"excluded_reason", "a class with a single clip cannot be queried; left out of the averages"},
        {"unlabelled_clips", nlohmann::json::array()},
        {"paper_all_classes",
         {{"first_tier", paper.first},
          {"second_tier", paper.second},
          {"nearest_neighbor", paper.nearest},
          {"count", 61},
          {"source", a.division == 32 ? "Table 4.1" : "Table 4.2"},
          {"note", "the paper's own database (61 primitive motions cut from RIKIYA, 7 classes), not this library"}}},
        {"timing_ms", {{"index", buildMs}, {"eval", evalMs}}}};
    for (const auto& [name, s] : ev.classes) j["classes"][name] = scores(s);
    for (const auto& p : paperTable(a.division))
      j["paper_all_classes"]["classes"][p.name] = {{"first_tier", p.row.first}, {"second_tier", p.row.second},
                                                   {"nearest_neighbor", p.row.nearest}, {"count", p.count}};
    for (int i : ev.unlabelled) j["unlabelled_clips"].push_back(ix->names()[i]);
    std::cout << j.dump() << "\n";
  } else {
    std::printf("%s method, %d divisions, %d clips\n", a.method.c_str(), a.division, ix->size());
    std::printf("%-22s %10s %10s %10s %6s\n", "class", "1st tier", "2nd tier", "nearest", "count");
    for (const auto& [name, s] : ev.classes)
      std::printf("%-22s %10.4f %10.4f %10.4f %6d\n", name.c_str(), s.firstTier, s.secondTier, s.nearestNeighbor,
                  s.count);
    std::printf("%-22s %10.4f %10.4f %10.4f %6d\n", "all", ev.all.firstTier, ev.all.secondTier, ev.all.nearestNeighbor,
                ev.all.count);
    std::printf("\nThe paper's %s (its own database: 61 motions cut from RIKIYA, 7 classes; not this library):\n",
                a.division == 32 ? "Table 4.1" : "Table 4.2");
    for (const auto& p : paperTable(a.division))
      std::printf("%-22s %10.4f %10.4f %10.4f %6d\n", p.name, p.row.first, p.row.second, p.row.nearest, p.count);
    std::printf("%-22s %10.4f %10.4f %10.4f %6d\n", "all motion classes", paper.first, paper.second, paper.nearest, 61);
    for (const auto& c : ev.excludedClasses) std::printf("left out (single clip): %s\n", c.c_str());
    if (!ev.unlabelled.empty())
      std::printf("%zu clips not matched by the class regex (targets only)\n", ev.unlabelled.size());
  }
  return ev.all.count > 0 ? kOk : kNothing;
}

int runKeyPose(const SearchArgs& a) {
  std::unique_ptr<Library> lib;
  double buildMs = 0;
  auto ix = openIndex(a, lib, buildMs);
  if (!ix) return ix.error().message.rfind(kLibraryBusyMessage, 0) == 0 ? (fail(ix.error()), kBusy) : fail(ix.error());
  auto clip = loadQueryClip(a.poses, *lib);
  if (!clip) return fail(clip.error());
  std::vector<int> frames;
  if (!a.frames.empty()) {
    std::stringstream ss(a.frames);
    std::string tok;
    while (std::getline(ss, tok, ',')) {
      try {
        size_t used = 0;
        int f = std::stoi(tok, &used);
        if (used != tok.size() || f < 0 || f >= clip->frameCount) throw std::out_of_range("frame");
        frames.push_back(f);
      } catch (const std::exception&) {
        return fail(
            Error{"", 0, "--frames",
                  "'" + tok + "' is not a frame of " + a.poses + " (0.." + std::to_string(clip->frameCount - 1) + ")"});
      }
    }
  }
  auto sym = keyPoseSymbols(*clip, a.division, frames);
  if (!sym) return fail(sym.error());
  auto t0 = Clock::now();
  auto matches = ix->matchKeyPoses(*sym);
  double matchMs = msSince(t0);
  if (a.json) {
    nlohmann::json j = {{"poses", nlohmann::json::array()},
                        {"division", a.division},
                        {"matches", nlohmann::json::array()},
                        {"timing_ms", {{"index", buildMs}, {"match", matchMs}}}};
    for (const auto& s : *sym) j["poses"].push_back({s[0], s[1], s[2], s[3]});
    for (const auto& m : matches) j["matches"].push_back({{"clip", m.clip}, {"frames", m.frames}});
    std::cout << j.dump() << "\n";
  } else {
    std::printf("%zu key poses, %zu matching clips\n", sym->size(), matches.size());
    for (const auto& m : matches) {
      std::printf("%s:", m.clip.c_str());
      for (int f : m.frames) std::printf(" %d", f);
      std::printf("\n");
    }
  }
  return matches.empty() ? kNothing : kOk;
}

void addSearchCommands(CLI::App& app, Registry& reg) {
  auto* search = app.add_subcommand("search", "Histogram similarity search of the library (see docs/search.md)");
  search->require_subcommand(0, 1);
  auto args = std::make_shared<SearchArgs>();

  auto* eval = search->add_subcommand("eval", "First tier, second tier, nearest neighbour over a labelled library");
  eval->add_option("--class-regex", args->classRegex, "Class = first capture group of this regex on the clip name")
      ->required();
  addCommonOptions(eval, *args);
  reg.add(eval, [args] { return runEval(*args); });

  auto* key = search->add_subcommand("keypose", "Clips whose symbol sequence contains the key poses in order");
  key->add_option("--poses", args->poses, "Clip name or BVH file holding the key poses")->required();
  key->add_option("--frames", args->frames, "Comma-separated frames of --poses to use as key poses (default: all)");
  addCommonOptions(key, *args);
  reg.add(key, [args] { return runKeyPose(*args); });

  search->add_option("--query", args->query, "Query: a clip name in the library or a BVH file");
  search->add_option("--top", args->top, "Number of results")->check(CLI::PositiveNumber);
  addCommonOptions(search, *args);
  reg.add(search, [args] { return runSearch(*args); });
}
}  // namespace

static const CommandFamily kFamily("search", &addSearchCommands);

}  // namespace ms::cli
