#!/usr/bin/env bash
# Builds motionsketch and opens it on its default library (as root on a fresh
# Debian 12 machine): installs what is missing, builds, imports the Bandai
# Namco clips from ../shared/data when the library is empty, starts the GUI.
# Extra arguments go to the program (e.g. --open FILE.msketch.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh release
exe=build/release/app/motionsketch
data="$(cd .. && pwd)/shared/data/bandai-namco-1"
# No library yet (info exits 2) counts as empty.
clips=$("$exe" library info --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["clips"])' 2>/dev/null || echo 0)
if [ "$clips" = "0" ]; then
  if [ -d "$data" ]; then
    "$exe" library import "$data"
  else
    echo "motionsketch: the library is empty. Import a folder of BVH files with:" >&2
    echo "  $exe library import DIR" >&2
  fi
fi
exec "$exe" "$@"
