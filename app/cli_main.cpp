#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <string>

#include "app/cli.h"
#include "motion/library.h"

namespace ms::cli {

namespace {
std::vector<std::pair<std::string, AddCommands>>& families() {
  static std::vector<std::pair<std::string, AddCommands>> f;
  return f;
}
}  // namespace

CommandFamily::CommandFamily(const char* name, AddCommands add) { families().emplace_back(name, add); }

std::string resolveDb(const std::string& flag) { return flag.empty() ? defaultLibraryPath() : flag; }

std::optional<Error> applyDurationOption(const std::optional<double>& seconds, SketchDocument& doc) {
  if (!seconds) return std::nullopt;
  if (!(*seconds > 0) || !(*seconds <= kMaxSketchDurationSeconds))
    return Error{"", 0, "--duration",
                 "expected seconds above 0 and at most " + std::to_string(int(kMaxSketchDurationSeconds))};
  doc.durationSeconds = *seconds;
  return std::nullopt;
}

Expected<std::unique_ptr<Library>> openLibraryForCommand(const std::string& flag, LibraryMode mode, int& status) {
  auto lib = Library::open(resolveDb(flag), mode);
  if (!lib) {
    std::fprintf(stderr, "motionsketch: %s\n", lib.error().str().c_str());
    status = lib.error().message.rfind(kLibraryBusyMessage, 0) == 0 ? kBusy : kBadInput;
  }
  return lib;
}

namespace {
// `--db ""` (or `--db=`) would silently mean the default library.
bool emptyDbFlag(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--") break;
    if (a == "--db=" || (a == "--db" && i + 1 < argc && argv[i + 1][0] == 0)) return true;
  }
  return false;
}
}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"motionsketch: pen drawings to 3D character motion. With no subcommand it opens the GUI."};
  app.require_subcommand(1);
  if (emptyDbFlag(argc, argv)) {
    std::fprintf(stderr, "motionsketch: --db: empty library path (leave --db out for the default library)\n");
    return kBadInput;
  }
  Registry reg;
  // Registration order depends on link order: sort for a stable --help.
  auto fams = families();
  std::sort(fams.begin(), fams.end());
  for (auto& [name, add] : fams) add(app, reg);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  for (auto& [sub, runner] : reg.commands)
    if (sub->parsed()) return runner();
  std::fprintf(stderr, "motionsketch: no command given (see --help)\n");
  return kBadInput;
}

}  // namespace ms::cli
