#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for
# SECONDS (default 20) from the seed corpus in tests/data/fuzz. A crash
# leaves its input in build/fuzz/crash-* and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache: paths relative to the checkout, so clones in other folders share hits.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
seconds=${1:-20}
CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=Debug -DMS_FUZZ=ON -DMS_BUILD_GUI=OFF \
  -DMS_BUILD_TESTS=OFF -DMS_BUILD_BENCH=OFF >/dev/null
cmake --build build/fuzz --target fuzz_bvh fuzz_sketch fuzz_library_blob fuzz_library_location fuzz_scene fuzz_glove_report fuzz_tracker_record \
  fuzz_replay fuzz_mapping -j "$(nproc)"
for t in bvh sketch library_blob library_location scene glove_report tracker_record replay mapping; do
  corpus=build/fuzz/corpus-$t
  mkdir -p "$corpus"
  cp -n tests/data/fuzz/$t/* "$corpus"/ 2>/dev/null || true
  echo "== fuzzing the $t parser for ${seconds}s" >&2
  (cd build/fuzz && ASAN_OPTIONS=detect_leaks=1 ./tests/fuzz/fuzz_$t -max_total_time="$seconds" -max_len=65536 \
     -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "corpus-$t" 2>&1 | tail -n 3 >&2)
done
