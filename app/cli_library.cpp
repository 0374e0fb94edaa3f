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
constexpr const char* kDbHelp = "Library file or postgresql:// URI (default $MOTIONSKETCH_DB or the user data folder)";

struct LibraryArgs {
  std::vector<std::string> dirs;
  std::string db;
  bool json = false;
  bool noHistograms = false;
  bool replace = false;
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
  imp->add_option("--db", args->db, kDbHelp);
  imp->add_option("--threads", args->threads, "Parser threads (0 = all cores)");
  imp->add_flag("--no-histograms", args->noHistograms,
                "Do not compute the histogram-search data now (searches compute it on first use)");
  imp->add_flag("--replace", args->replace,
                "Replace a library clip of the same name imported from another file (refused by default)");
  imp->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(imp, [args] {
    int status = kOk;
    auto lib = openLibraryForCommand(args->db, LibraryMode::create, status);
    if (!lib) return status;
    ImportReport r;
    {
      ProgressBar bar("importing");
      ImportOptions opt;
      opt.threads = args->threads;
      opt.replace = args->replace;
      opt.progress = [&](int d, int t, const std::string& f) { bar.update(d, t, f); };
      r = (*lib)->import(args->dirs, opt);
    }
    int clashes = 0;
    for (const auto& f : r.failed) {
      std::fprintf(stderr, "%s: %s\n", f.nameClash ? "refused" : "failed", f.error.c_str());
      clashes += f.nameClash;
    }
    int histograms = args->noHistograms || r.unreachable ? 0 : computeSearchData(**lib, args->threads);
    if (auto f = (*lib)->failure(); f && !r.unreachable) std::fprintf(stderr, "motionsketch: %s\n", f->str().c_str());
    if (args->json) {
      nlohmann::json j = {{"imported", r.imported}, {"skipped", r.skipped},
                          {"frames", r.frames},     {"failed", nlohmann::json::array()},
                          {"db", (*lib)->path()},   {"histograms_computed", histograms},
                          {"replaced", r.replaced}, {"name_clashes", clashes}};
      for (const auto& f : r.failed)
        j["failed"].push_back({{"file", f.file}, {"error", f.error}, {"name_clash", f.nameClash}});
      std::cout << j.dump() << "\n";
    } else {
      std::printf("imported %d clips (%lld frames), skipped %d unchanged, %zu failed -> %s\n", r.imported, r.frames,
                  r.skipped, r.failed.size(), (*lib)->path().c_str());
    }
    // A name clash or a server gone away is an error (2); files that would not parse or store, 1.
    if (r.unreachable || (*lib)->failure()) return kBadInput;
    return r.busy ? kBusy : clashes ? kBadInput : r.failed.empty() ? kOk : kNothing;
  });

  auto* init = lib->add_subcommand("init", "Create an empty library (import also creates one)");
  init->add_option("--db", args->db, kDbHelp);
  init->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(init, [args] {
    int status = kOk;
    auto lib = openLibraryForCommand(args->db, LibraryMode::create, status);
    if (!lib) return status;
    LibraryInfo i = (*lib)->info();
    if (auto f = (*lib)->failure()) {
      std::fprintf(stderr, "motionsketch: %s\n", f->str().c_str());
      return kBadInput;
    }
    if (args->json)
      std::cout << nlohmann::json{{"db", (*lib)->path()},
                                  {"clips", i.clips},
                                  {"schema_version", (*lib)->schemaVersion()}}
                       .dump()
                << "\n";
    else
      std::printf("%s: motionsketch library (schema %d), %d clips\n", (*lib)->path().c_str(), (*lib)->schemaVersion(),
                  i.clips);
    return kOk;
  });

  auto* info = lib->add_subcommand("info", "Summarise the library");
  info->add_option("--db", args->db, kDbHelp);
  info->add_flag("--json", args->json, "Print one JSON object on stdout");
  reg.add(info, [args] {
    int status = kOk;
    auto lib = openLibraryForCommand(args->db, LibraryMode::readOnly, status);
    if (!lib) return status;
    LibraryInfo i = (*lib)->info();
    if (auto f = (*lib)->failure()) {
      std::fprintf(stderr, "motionsketch: %s\n", f->str().c_str());
      return kBadInput;
    }
    if (args->json) {
      std::cout << nlohmann::json{{"clips", i.clips},
                                  {"frames", i.frames},
                                  {"skeletons", i.skeletons},
                                  {"schema_version", (*lib)->schemaVersion()},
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
