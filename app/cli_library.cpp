// `motionsketch library import|info`.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli.h"
#include "app/progress.h"
#include "motion/library.h"
#include "retrieval/histogram_search.h"

namespace ms::cli {

namespace {
struct LibraryArgs {
  std::vector<std::string> dirs;
  std::string db;
  bool json = false;
  bool noHistograms = false;
  int threads = 0;
};

// Histogram search data (paper 000, section 4) for both divisions and
// methods, computed once at import so searches only read it. Returns the
// number of clips whose data was computed now.
int computeSearchData(Library& lib, int threads) {
  auto r = storeSearchData(lib, threads);
  for (const auto& e : r.skipped) std::fprintf(stderr, "motionsketch: search histograms: %s\n", e.str().c_str());
  return r.computed;
}
}  // namespace

namespace {
void addLibraryCommands(CLI::App& app, Registry& reg) {
  auto* lib = app.add_subcommand("library", "Manage the motion library (import BVH files, summary)");
  lib->require_subcommand(1);
  auto args = std::make_shared<LibraryArgs>();

  auto* imp = lib->add_subcommand("import", "Import every BVH file under the given folders (incremental)");
  imp->add_option("paths", args->dirs, "Folders or BVH files")->required();
  imp->add_option("--db", args->db, "Library file (default $MOTIONSKETCH_DB or the user data folder)");
  imp->add_option("--threads", args->threads, "Parser threads (0 = all cores)");
  imp->add_flag("--no-histograms", args->noHistograms,
                "Do not compute the histogram-search data now (searches compute it on first use)");
  imp->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(imp, [args] {
    auto lib = Library::open(resolveDb(args->db));
    if (!lib) {
      std::fprintf(stderr, "motionsketch: %s\n", lib.error().str().c_str());
      return kBadInput;
    }
    ImportReport r;
    {
      ProgressBar bar("importing");
      ImportOptions opt;
      opt.threads = args->threads;
      opt.progress = [&](int d, int t, const std::string& f) { bar.update(d, t, f); };
      r = (*lib)->import(args->dirs, opt);
    }
    for (const auto& f : r.failed) std::fprintf(stderr, "failed: %s\n", f.error.c_str());
    int histograms = args->noHistograms ? 0 : computeSearchData(**lib, args->threads);
    if (args->json) {
      nlohmann::json j = {{"imported", r.imported}, {"skipped", r.skipped},
                          {"frames", r.frames},     {"failed", nlohmann::json::array()},
                          {"db", (*lib)->path()},   {"histograms_computed", histograms}};
      for (const auto& f : r.failed) j["failed"].push_back({{"file", f.file}, {"error", f.error}});
      std::cout << j.dump() << "\n";
    } else {
      std::printf("imported %d clips (%lld frames), skipped %d unchanged, %zu failed -> %s\n", r.imported, r.frames,
                  r.skipped, r.failed.size(), (*lib)->path().c_str());
    }
    return r.failed.empty() ? kOk : kNothing;
  });

  auto* info = lib->add_subcommand("info", "Summarise the library");
  info->add_option("--db", args->db, "Library file");
  info->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(info, [args] {
    auto lib = Library::open(resolveDb(args->db));
    if (!lib) {
      std::fprintf(stderr, "motionsketch: %s\n", lib.error().str().c_str());
      return kBadInput;
    }
    LibraryInfo i = (*lib)->info();
    if (args->json) {
      std::cout << nlohmann::json{{"clips", i.clips},
                                  {"frames", i.frames},
                                  {"skeletons", i.skeletons},
                                  {"db", (*lib)->path()}}
                       .dump()
                << "\n";
    } else {
      std::printf("%s: %d clips, %lld frames, %d skeletons\n", (*lib)->path().c_str(), i.clips, i.frames, i.skeletons);
      if (i.clips == 0)
        std::printf("The library is empty: import a folder of BVH files with\n  motionsketch library import DIR\n");
    }
    return kOk;
  });
}

}  // namespace

static const CommandFamily kFamily("library", &addLibraryCommands);

}  // namespace ms::cli
