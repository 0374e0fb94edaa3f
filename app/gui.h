// The GUI entry (window, input, panels). Flags: --open FILE.msketch.json,
// --db FILE, --screenshot OUT.png, --quit-after-frames N.
#pragma once

namespace ms::app {
int runGui(int argc, char** argv);
}
