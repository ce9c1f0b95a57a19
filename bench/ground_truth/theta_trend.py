#!/usr/bin/env python3
"""The layered model's held-out residual (DEM minus model) against the trough's inclination,
over the runs whose bed is thrown (Gamma tan(beta) above an onset lift): the slope of a straight
line, the correlation and the median absolute residual. A model that misses how the slope pulls a
flying bed downhill leaves a negative slope here.

Usage: bench/ground_truth/theta_trend.py VERIFY_JSON [--onset-lift 2.05] [--model layered]
VERIFY_JSON is written by `vibcon verify --json`; its datasets must be readable from here.
"""
import argparse
import json
import statistics


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("verify_json")
    ap.add_argument("--onset-lift", type=float, default=2.05)
    ap.add_argument("--model", default="layered")
    a = ap.parse_args()
    record = json.load(open(a.verify_json))
    inputs = {}
    for ds in record["datasets"]:
        for p in json.load(open(ds["path"]))["points"]:
            inputs[(p["id"], round(p["v_c_mm_s"], 9))] = p["overrides"]
    model = next(m for m in record["models"] if m["model"] == a.model)
    theta, residual = [], []
    for r in model["rows"]:
        o = inputs[(r["id"], round(r["dem_v_c_mm_s"], 9))]
        if r["gamma"] * o.get("tan_beta", 0.5) > a.onset_lift:
            theta.append(o.get("incline_deg", 5.0))
            residual.append(r["dem_v_c_mm_s"] - r["model_v_c_mm_s"])
    if len(theta) < 3:
        raise SystemExit(f"only {len(theta)} thrown runs in {a.verify_json}: need 3 or more")
    fit = statistics.linear_regression(theta, residual)
    print(f"{a.model} ({model['calibration']}): {len(theta)} runs above lift {a.onset_lift}, "
          f"theta {min(theta):.1f}-{max(theta):.1f} deg")
    print(f"  residual slope {fit.slope:+.3f} mm/s per deg, correlation "
          f"{statistics.correlation(theta, residual):+.3f}, median |residual| "
          f"{statistics.median(abs(x) for x in residual):.2f} mm/s")


if __name__ == "__main__":
    main()
