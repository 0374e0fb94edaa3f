#!/usr/bin/env bash
# How long `motionsketch bvh check` takes to refuse a bad BVH file (the cases
# of tests/e2e/cli.sh: truncated, short row, unknown channel, non-numeric,
# negative frame count, NaN, cut mid-header) and to pass a good one: the whole
# process, start to exit, wall clock. Prints JSON: per case the exit code and
# the median and largest milliseconds over REPEAT runs.
# Usage: bench/bench_bvh_check.sh BUILD_DIR [REPEAT]
set -eu
BUILD=${1:-build/release}; REPEAT=${2:-21}
APP=$BUILD/app/motionsketch
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
good='HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 10 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333
0 0 0 0 0 0 0 0 0
1 1 1 1 1 1 1 1 1'
printf '%s\n' "$good" > "$tmp/good.bvh"
printf '%s\n' "${good/Frames: 2/Frames: 5}" > "$tmp/truncated.bvh"
printf '%s\n' "${good/1 1 1 1 1 1 1 1 1/1 1 1}" > "$tmp/short.bvh"
printf '%s\n' "${good/Zrotation/Qrotation}" > "$tmp/channel.bvh"
printf '%s\n' "${good/1 1 1 1 1 1 1 1 1/1 x 1 1 1 1 1 1 1}" > "$tmp/nonnumeric.bvh"
printf '%s\n' "${good/Frames: 2/Frames: -2}" > "$tmp/negative.bvh"
printf '%s\n' "${good/1 1 1 1 1 1 1 1 1/1 1 nan 1 1 1 1 1 1}" > "$tmp/nan.bvh"
head -c 100 "$tmp/good.bvh" > "$tmp/cut.bvh"
python3 - "$APP" "$tmp" "$REPEAT" <<'PY'
import json, os, statistics, subprocess, sys, time
app, tmp, repeat = sys.argv[1], sys.argv[2], int(sys.argv[3])
out = {"bench": "bvh_check", "repeat": repeat, "load_1min": os.getloadavg()[0], "cases": []}
for case in ["good", "truncated", "short", "channel", "nonnumeric", "negative", "nan", "cut"]:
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
