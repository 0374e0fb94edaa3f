#!/usr/bin/env python3
"""Shares within issue 5's bars over one or more bench_refine_heldout outputs.

Usage: bench/heldout_shares.py OUT.json [OUT.json ...]
  (each the JSON bench_refine_heldout prints, e.g. one per seed)

Prints one JSON object: the case count; the share of cases within each bar
(end poses <= 3 px, lines <= 5 px, jitter <= 1.5x the source's, jitter >= 3x
below the per-frame baseline) and within all four; the mean and median of
jitter over the source's, of the lines' error and of the kept-plant skating
(with the source's); and how many cases fail the baseline bar while the
baseline itself jitters less than 3x the source (there only a result smoother
than the capture could pass).
"""
import json
import statistics
import sys


def main(paths):
    cases = []
    for path in paths:
        with open(path) as f:
            cases += [c for c in json.load(f)["cases"] if "continuity" in c]
    if not cases:
        sys.exit("heldout_shares: no refined cases in " + ", ".join(paths))
    bars = {"end": 0, "trajectory": 0, "jitter_vs_source": 0, "jitter_vs_baseline": 0, "all": 0}
    baseline_fails = baseline_under_3x_source = 0
    for c in cases:
        m = c["continuity"]
        ok = {
            "end": m["end_px"] <= 3,
            "trajectory": m["trajectory_px"] <= 5,
            "jitter_vs_source": m["jitter_vs_source"] <= 1.5,
            "jitter_vs_baseline": m["baseline_jitter_over_this"] >= 3,
        }
        for k, v in ok.items():
            bars[k] += v
        bars["all"] += all(ok.values())
        if not ok["jitter_vs_baseline"]:
            baseline_fails += 1
            baseline_under_3x_source += m["baseline_jitter_over_this"] * m["jitter_vs_source"] < 3

    def stats(key):
        v = [c["continuity"][key] for c in cases]
        return {"mean": statistics.mean(v), "median": statistics.median(v)}

    print(json.dumps({
        "cases": len(cases),
        "share": {k: v / len(cases) for k, v in bars.items()},
        "jitter_vs_source": stats("jitter_vs_source"),
        "trajectory_px": stats("trajectory_px"),
        "kept_plant_skate_cm": stats("kept_plant_skate_cm"),
        "source_kept_plant_skate_cm": stats("source_kept_plant_skate_cm"),
        "baseline_bar_failures": baseline_fails,
        "of_which_baseline_under_3x_source": baseline_under_3x_source,
    }, indent=1))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
