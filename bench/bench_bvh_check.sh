#!/usr/bin/env bash
# How long `motionsketch bvh check` takes to refuse a bad BVH file (the cases
# of tests/e2e/cli.sh, tests/e2e/bad_bvh_files.sh: truncated, short row,
# unknown channel, non-numeric, negative frame count, NaN, cut mid-header) and
# to pass a good one: the whole process, start to exit, wall clock. Prints JSON: per case the exit code and
# the median and largest milliseconds over REPEAT runs.
# Usage: bench/bench_bvh_check.sh BUILD_DIR [REPEAT]
set -eu
BUILD=${1:-build/release}; REPEAT=${2:-21}
APP=$BUILD/app/motionsketch
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/../tests/e2e/bad_bvh_files.sh"
write_bvh_cases "$tmp"
python3 - "$APP" "$tmp" "$REPEAT" good $BVH_CASES <<'PY'
import json, os, statistics, subprocess, sys, time
app, tmp, repeat, cases = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
out = {"bench": "bvh_check", "repeat": repeat, "load_1min": os.getloadavg()[0], "cases": []}
for case in cases:
    ms, codes = [], set()
    for _ in range(repeat):
        t = time.perf_counter()
        r = subprocess.run([app, "bvh", "check", os.path.join(tmp, case + ".bvh")], capture_output=True)
        ms.append((time.perf_counter() - t) * 1000)
        codes.add(r.returncode)
    out["cases"].append({"case": case, "exit": sorted(codes), "median_ms": round(statistics.median(ms), 2),
                         "max_ms": round(max(ms), 2)})
print(json.dumps(out, indent=1))
PY
