// motionsketch entry point: a subcommand runs headless (app/cli_*.cpp);
// no subcommand (or only GUI flags such as --open) opens the window.
#include <cstdio>
#include <cstring>

#include "app/cli.h"
#include "app/gui.h"

int main(int argc, char** argv) {
  bool gui = argc < 2 || (argv[1][0] == '-' && std::strcmp(argv[1], "--help") != 0 && std::strcmp(argv[1], "-h") != 0);
  if (gui) return ms::app::runGui(argc, argv);
  if (argc == 2 && argv[1][0] == '-') {  // --help: the subcommands, then the window's flags (README points here)
    const int rc = ms::cli::run(argc, argv);
    std::printf("\nWith no subcommand it opens the window; the window's flags:\n\n");
    std::fflush(stdout);
    return rc != 0 ? rc : ms::app::runGui(argc, argv);
  }
  return ms::cli::run(argc, argv);
}
