#!/usr/bin/env python3
"""v_c over the whole measured window and over its second half, for every run of a manifest.

A heap poured at its angle of repose slumps when the drive starts; in a 0.3 s window the slump
can outweigh the steady drift. This prints, per run, the campaign's v_c (every period after the
transient ones) beside the mean of the last half of those periods and the last period alone,
read from the run cache (vibcon cache path). Usage:

    bench/ground_truth/late_window.py data/manifests/facts-slice.json [--cache DIR]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys


def cache_dir(given):
    if given:
        return given
    try:
        return subprocess.run(["vibcon", "cache", "path"], check=True, capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        base = os.environ.get("VIBCON_CACHE_DIR") or os.path.join(
            os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "vibcon", "dem-runs")
        return base


def state(v_mm_s):
    return 3 if v_mm_s >= 0.05 else 2 if v_mm_s <= -0.05 else 1


def point_text(overrides):
    """A campaign point's drive and inclination as a table cell."""
    o = overrides
    return f"{o.get('amplitude_mm')} mm, {o.get('frequency_hz')} Hz, {o.get('incline_deg', 5.0)} deg" + (
        ", smooth" if o.get("smooth_floor") else "")


def manifest_and_cache(description):
    """The command line every script here takes: a manifest and an optional cache folder."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("manifest")
    ap.add_argument("--cache")
    a = ap.parse_args()
    return json.load(open(a.manifest)), cache_dir(a.cache)


def main():
    manifest, cache = manifest_and_cache(__doc__.splitlines()[0])
    print("| run | point | v_c all (sd, periods) | state | v_c second half | state | last period |")
    print("|---|---|---|---|---|---|---|")
    for run in manifest["runs"]:
        path = os.path.join(cache, run["key"], "result.json")
        if not os.path.exists(path):
            print(f"| {run['id']} | {json.dumps(run['overrides'])} | not in the cache | | | | |")
            continue
        r = json.load(open(path))
        skipped = r["transient_periods_skipped"]
        measured = r["period_conveying_velocity_mm_s"][skipped:]
        if not measured:
            continue
        late = measured[len(measured) // 2:]
        point = point_text(run["overrides"])
        whole = statistics.fmean(measured)
        sd = statistics.stdev(measured) if len(measured) > 1 else 0.0
        late_mean = statistics.fmean(late)
        print(f"| {run['id']} | {point} | {whole:+.3f} ({sd:.3f}, {len(measured)}) | {state(whole)} | "
              f"{late_mean:+.3f} ({len(late)}) | {state(late_mean)} | {measured[-1]:+.3f} |")


if __name__ == "__main__":
    sys.exit(main())
