#!/usr/bin/env bash
# Remakes the shipped calibration and its verification from the DEM: both campaigns (resumed
# from data/dem-cache, so nothing reruns when the cache is complete), the layered model's fit to
# the reference DEM runs, and every model's verification on the held-out DEM runs.
# Usage: scripts/calibrate.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
vibcon=${1:-build}/cli/vibcon
"$vibcon" campaign data/campaigns/reference.toml --cache data/dem-cache \
  -o data/datasets/reference-dem.json
"$vibcon" campaign data/campaigns/verification.toml --cache data/dem-cache \
  -o data/datasets/verification-dem.json
mkdir -p data/calibrations
"$vibcon" calibrate -m layered -d data/datasets/reference-dem.json \
  --free tip_shear_friction,wall_friction_factor,bulk_friction,floor_drag_hz,film_fluidity,film_onset_lift,film_span_lift \
  --bounds tip_shear_friction=0.5:10 --bounds floor_drag_hz=0:3000 --bounds film_fluidity=0:20 \
  --bounds film_onset_lift=0:4 --bounds film_span_lift=0.1:5 \
  --starts 6 --global-evaluations 1000 --max-periods 100 -o data/calibrations/layered.json
"$vibcon" verify -d data/datasets/verification-dem.json --gamma-bands 4 --plot data/calibrations/verify-parity \
  --json data/calibrations/verify.json | tee data/calibrations/verify.txt
