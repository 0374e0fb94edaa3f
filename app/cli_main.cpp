#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>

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

int run(int argc, char** argv) {
  CLI::App app{"motionsketch: pen drawings to 3D character motion. With no subcommand it opens the GUI."};
  app.require_subcommand(1);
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
