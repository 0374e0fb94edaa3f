#!/usr/bin/env bash
# GUI frame benchmark: median CPU time per frame of the UI thread with a
# 10,000-point drawing and the Bandai Namco library loaded, under Xvfb with
# Mesa's software renderer (llvmpipe). Prints the program's JSON.
# Usage: bench/bench_gui_frame.sh BUILD_DIR [FRAMES]
set -eu
BUILD=${1:-build}; FRAMES=${2:-300}
APP=$BUILD/app/motionsketch
DATA=$(dirname "$0")/../../shared/data/bandai-namco-1/data
DB=$(mktemp -d)/library.sqlite
"$APP" library import "$DATA" --db "$DB" >/dev/null 2>&1
LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe xvfb-run -a -s "-screen 0 1600x900x24" \
  "$APP" --db "$DB" --bench-frames "$FRAMES" --width 1600 --height 900 --recovery-file "$(dirname "$DB")/rec.json" 2>/dev/null
rm -rf "$(dirname "$DB")"
