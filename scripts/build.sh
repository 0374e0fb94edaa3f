#!/usr/bin/env bash
# Configures and builds one configuration: build.sh release|asan
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache: paths relative to the checkout, so clones in other folders share hits.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
kind=${1:-release}
jobs=$(nproc)
case "$kind" in
  release)
    cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build/release -j "$jobs" ;;
  asan)
    cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DMS_SANITIZE=ON -DMS_BUILD_GUI=OFF \
      -DMS_BUILD_BENCH=OFF >/dev/null
    cmake --build build/asan -j "$jobs" ;;
  *) echo "usage: build.sh release|asan" >&2; exit 2 ;;
esac
