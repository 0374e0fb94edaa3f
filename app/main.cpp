// motionsketch entry point: a subcommand runs headless (app/cli_*.cpp);
// no subcommand (or only GUI flags such as --open) opens the window.
#include <cstring>

#include "app/cli.h"
#include "app/gui.h"

int main(int argc, char** argv) {
  bool gui = argc < 2 || (argv[1][0] == '-' && std::strcmp(argv[1], "--help") != 0 && std::strcmp(argv[1], "-h") != 0);
  if (gui) return ms::app::runGui(argc, argv);
  return ms::cli::run(argc, argv);
}
