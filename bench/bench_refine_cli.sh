#!/usr/bin/env bash
# The refinement bars through the command line, as issue 5's check runs them:
# bench_refine_heldout dumps random held-out sketches (each drawn from one
# clip's projection); for each, a library without that clip is built, and
# `motionsketch refine S --db LIB --out X.bvh --json` runs with the default
# method and with the per-frame baseline (--method paper-perframe). Prints
# JSON: per case the four bars and whether `bvh check` passes the output,
# then the share of cases within each bar. A refine error counts as a case
# outside every bar.
# Usage: bench/bench_refine_cli.sh BUILD_DIR [SEED] [CASES] [WORK_DIR]
#   REFINE_ARGS (environment) is added to both refine runs, e.g.
#   REFINE_ARGS="--blend local" for the previous blend.
#   WORK_DIR keeps the sketches and the libraries (one per left-out clip)
#   between runs; default a temporary folder, removed afterwards.
set -eu
BUILD=${1:-build}; SEED=${2:-505}; CASES=${3:-20}
DATA=$(cd "$(dirname "$0")/../../shared/data/bandai-namco-1/data" && pwd)
if [ -n "${4:-}" ]; then WORK=$4; mkdir -p "$WORK"; else WORK=$(mktemp -d); trap 'rm -rf "$WORK"' EXIT; fi
APP=$BUILD/app/motionsketch
SKETCHES=$WORK/seed_$SEED
mkdir -p "$SKETCHES" "$WORK/libs"
"$BUILD/bench/bench_refine_heldout" --cases "$CASES" --seed "$SEED" --dump-dir "$SKETCHES" >"$SKETCHES/bench.json" 2>/dev/null
python3 - "$APP" "$DATA" "$SKETCHES" "$WORK/libs" "$SEED" <<'PY'
import json, os, subprocess, sys
app, data, sketches, libs, seed = sys.argv[1:]
cases = json.load(open(os.path.join(sketches, "bench.json")))["cases"]

def library_without(clip):
    db = os.path.join(libs, "without_%s.sqlite" % clip)
    if not os.path.exists(db):
        folder = os.path.join(libs, "clips_without_%s" % clip)
        os.makedirs(folder, exist_ok=True)
        for f in os.listdir(data):
            if f.endswith(".bvh") and f != clip + ".bvh" and not os.path.exists(os.path.join(folder, f)):
                os.symlink(os.path.join(data, f), os.path.join(folder, f))
        subprocess.run([app, "library", "import", folder, "--db", db], capture_output=True, check=True)
    return db

def refine(sketch, db, method, out):
    r = subprocess.run([app, "refine", sketch, "--db", db, "--out", out, "--method", method, "--json"] +
                       os.environ.get("REFINE_ARGS", "").split(),
                       capture_output=True, text=True)
    return (json.loads(r.stdout) if r.returncode == 0 else None), r.stderr.strip()

rows, bars = [], ("end", "trajectory", "jitter_vs_source", "jitter_vs_baseline")
for i, c in enumerate(cases):
    sketch = os.path.join(sketches, "case_%02d.msketch.json" % i)
    db = library_without(c["sketch_from"])
    out = os.path.join(sketches, "case_%02d.bvh" % i)
    ours, err = refine(sketch, db, "continuity", out)
    base, _ = refine(sketch, db, "paper-perframe", os.path.join(sketches, "case_%02d_perframe.bvh" % i))
    row = {"case": i, "sketch_from": c["sketch_from"]}
    if ours is None or base is None:
        row.update({"error": err, **{b: False for b in bars}, "all": False})
    else:
        m, p = ours["metrics"], base["metrics"]
        check = subprocess.run([app, "bvh", "check", out, "--json"], capture_output=True, text=True)
        row.update({
            "clip": ours["clip"], "start_frame": ours["start_frame"], "end_frame": ours["end_frame"],
            "end": max(m["initial_error_px"], m["closing_error_px"]) <= 3,
            "trajectory": m["trajectory_error_px"] <= 5,
            "jitter_vs_source": m["jitter"] <= 1.5 * m["source_jitter"],
            "jitter_vs_baseline": p["jitter"] >= 3 * m["jitter"],
            "bvh_check_ok": check.returncode == 0 and json.loads(check.stdout)["files"][0]["ok"],
            "jitter": m["jitter"], "source_jitter": m["source_jitter"], "baseline_jitter": p["jitter"],
        })
        row["all"] = all(row[b] for b in bars)
    rows.append(row)
n = max(len(rows), 1)
share = {b: round(sum(r[b] for r in rows) / n, 3) for b in bars + ("all",)}
share["errors"] = sum("error" in r for r in rows)
share["bvh_check_failed"] = sum(r.get("bvh_check_ok") is False for r in rows)
ratios = sorted(r["baseline_jitter"] / r["jitter"] for r in rows if r.get("jitter"))
if ratios:  # how far below the baseline's jitter ours is, over the cases
    share["baseline_over_ours_median"] = round(ratios[len(ratios) // 2], 2)
    share["baseline_over_ours_of_means"] = round(
        sum(r["baseline_jitter"] for r in rows if r.get("jitter")) / sum(r["jitter"] for r in rows if r.get("jitter")), 2)
print(json.dumps({"benchmark": "refine_cli", "seed": int(seed), "cases": rows,
                  "share": share}, indent=1))
PY
