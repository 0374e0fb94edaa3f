#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine (as root): installs what
# is missing, builds the release and the sanitizer configurations, runs every
# test of the first and the unit tests of the second.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh release
bash scripts/build.sh asan
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
echo "== sanitizer build (AddressSanitizer + UndefinedBehaviorSanitizer): unit tests" >&2
(cd build/asan && ctest -L unit --output-on-failure -j 2 --timeout 900)
echo "== fuzzing the file parsers (libFuzzer, 15 s each)" >&2
bash scripts/fuzz.sh 15
echo "== release build: all tests" >&2
(cd build/release && ctest --output-on-failure -j 2 --timeout 900)
