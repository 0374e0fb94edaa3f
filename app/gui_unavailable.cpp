// Built when MS_BUILD_GUI is off (the sanitizer test build): the command line
// works, the window does not.
#include <cstdio>

#include "app/gui.h"

namespace ms::app {
int runGui(int, char**) {
  std::fprintf(stderr,
               "motionsketch: this build has no GUI (configured with MS_BUILD_GUI=OFF); "
               "use a subcommand, see --help\n");
  return 2;
}
}  // namespace ms::app
