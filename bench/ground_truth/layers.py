#!/usr/bin/env python3
"""v_c of the bed's three layers (thirds of the particles by height), for every run of a manifest.

A deep bed can split: the grains in the fins' valleys convey uphill while the grains above them
flow down. v_c (the mean of all particles, the paper's eq. 12) then says "down" while an
experiment that counts what reaches the discharge hole sees the bottom layer arrive. This
prints, per run, v_c beside the mean of v_p over the same whole periods for the bottom, middle
and top thirds (the time series' v_p_bottom/middle/top columns, as the paper's Fig. 18), read
from the run cache. Usage:

    bench/ground_truth/layers.py data/manifests/facts-slice.json [--cache DIR]
"""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from late_window import manifest_and_cache, point_text, state  # noqa: E402


def layer_means(rows, period_s, transient_periods):
    """Means of v_p per layer over the whole periods after the transient ones, in mm/s."""
    t_end = float(rows[-1]["t_s"])
    t0 = transient_periods * period_s
    periods = int((t_end - t0) / period_s + 1e-9)
    t1 = t0 + periods * period_s
    window = [r for r in rows if t0 - 1e-12 <= float(r["t_s"]) <= t1 + 1e-12]
    if periods < 1 or len(window) < 2:
        return None, 0
    means = []
    for column in ("v_p_bottom_m_s", "v_p_middle_m_s", "v_p_top_m_s"):
        # Trapezoidal time mean, as core's conveying_velocity.
        total = 0.0
        for a, b in zip(window, window[1:]):
            total += 0.5 * (float(a[column]) + float(b[column])) * (float(b["t_s"]) - float(a["t_s"]))
        means.append(1e3 * total / (float(window[-1]["t_s"]) - float(window[0]["t_s"])))
    return means, periods


def main():
    manifest, cache = manifest_and_cache(__doc__.splitlines()[0])
    print("| run | point | v_c (state) | bottom | middle | top |")
    print("|---|---|---|---|---|---|")
    for run in manifest["runs"]:
        if run.get("status") != "measured":
            continue
        folder = os.path.join(cache, run["key"])
        if not os.path.exists(os.path.join(folder, "timeseries.csv")):
            print(f"| {run['id']} | {json.dumps(run['overrides'])} | not in the cache | | | |")
            continue
        result = json.load(open(os.path.join(folder, "result.json")))
        rows = list(csv.DictReader(open(os.path.join(folder, "timeseries.csv"))))
        means, periods = layer_means(rows, 1.0 / run["overrides"]["frequency_hz"], result["transient_periods_skipped"])
        if means is None:
            continue
        point = point_text(run["overrides"])
        v = run["v_c_mm_s"]
        print(f"| {run['id']} | {point} | {v:+.2f} ({state(v)}) | " + " | ".join(f"{m:+.2f}" for m in means) + " |")


if __name__ == "__main__":
    main()
