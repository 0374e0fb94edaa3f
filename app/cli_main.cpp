#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli.h"
#include "motion/library.h"

namespace ms::cli {

std::string resolveDb(const std::string& flag) { return flag.empty() ? defaultLibraryPath() : flag; }

int run(int argc, char** argv) {
  CLI::App app{"motionsketch: pen drawings to 3D character motion. With no subcommand it opens the GUI."};
  app.require_subcommand(1);
  Registry reg;
  addLibraryCommands(app, reg);
  addBvhCommands(app, reg);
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
