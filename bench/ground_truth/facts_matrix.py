#!/usr/bin/env python3
"""Every fact of the paper against every DEM set-up, in one table (the ground-truth issue's item 3).

Runs `vibcon facts --dem DATASET --json` (with --observe-s when given) for each dataset and
prints one row per fact and one column per set-up: v_c +- its standard error (the
period-to-period spread over sqrt(periods)) in mm/s, the state, and whether it is right
("yes"/"no"; R_c facts also say whether R_c is within 30 %). Usage:

    bench/ground_truth/facts_matrix.py [--observe-s 60] NAME=DATASET [NAME=DATASET ...]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile


def vibcon():
    here = os.path.dirname(os.path.abspath(__file__))
    built = os.path.join(here, "..", "..", "build", "cli", "vibcon")
    return os.environ.get("VIBCON") or (built if os.path.exists(built) else "vibcon")


def judge(dataset, observe_s):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "facts.json")
        cmd = [vibcon(), "facts", "--dem", dataset, "--json", out]
        if observe_s:
            cmd += ["--observe-s", str(observe_s)]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        return json.load(open(out))


def cell(f):
    if "v_c_mm_s" not in f:
        return "not measured"
    se = f["v_c_spread_mm_s"] / math.sqrt(f["periods"]) if f.get("periods") else 0.0
    text = f"{f['v_c_mm_s']:+.2f} +- {se:.2f} (S{f['state']})"
    verdicts = []
    if "state_right" in f:
        verdicts.append("yes" if f["state_right"] else "no")
    if "rate_within_tolerance" in f:
        verdicts.append(f"R_c {f['rate_per_s']:.3f} " + ("yes" if f["rate_within_tolerance"] else "no"))
    return text + " " + ", ".join(verdicts)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--observe-s", type=float)
    ap.add_argument("setups", nargs="+", help="NAME=DATASET")
    a = ap.parse_args()
    setups = [s.split("=", 1) for s in a.setups]
    reports = [(name, judge(path, a.observe_s)) for name, path in setups]
    facts = reports[0][1]["facts"]["judged"]
    print("| fact | paper | " + " | ".join(name for name, _ in reports) + " |")
    print("|---|---|" + "---|" * len(reports))
    for k, f in enumerate(facts):
        paper = "S" + "/".join(str(s) for s in f["expected_states"]) if f["expected_states"] else ""
        if "expected_rate_per_s" in f:
            paper += f", R_c {f['expected_rate_per_s']} /s"
        if "expected_v_c_mm_s" in f:
            paper += f", {f['expected_v_c_mm_s']:+.3f} mm/s"
        row = [cell(r["facts"]["judged"][k]) for _, r in reports]
        print(f"| {f['id']} | {paper} | " + " | ".join(row) + " |")
    tallies = []
    for _, r in reports:
        e = r["experiment_states"]
        tallies.append(f"{e['right']} of {e['total']} ({e['total'] - e['judged']} not measured)")
    print("| experiment states right | | " + " | ".join(tallies) + " |")
    print("| 0.6 mm, 50 / 70 Hz conveyed | | " + " | ".join(
        f"{r['conveyed_at_0_6_mm']['right']} of {r['conveyed_at_0_6_mm']['total']}" for _, r in reports) + " |")
    print("| R_c falls with theta | | " + " | ".join(
        {True: "yes", False: "no", None: "not measured"}[r["incline_falls"]] for _, r in reports) + " |")


if __name__ == "__main__":
    sys.exit(main())
