#!/usr/bin/env bash
# Mean velocity relative to the trough of the whole bed and of its bottom, middle and top
# thirds (the DEM's v_p, v_p_bottom/middle/top columns) over the measured window of every
# finished run of a campaign: how the bed moves at depth, which v_c alone does not say.
# Usage: bench/dem/layer_means.sh VIBCON CAMPAIGN CACHE
#   e.g. bench/dem/layer_means.sh build/cli/vibcon data/campaigns/reference.toml "$(build/cli/vibcon cache path)"
set -euo pipefail
vibcon=$1 campaign=$2 cache=$3
printf '%-14s %8s %8s %8s %8s  (mm/s)\n' point bed bottom middle top
"$vibcon" campaign "$campaign" --cache "$cache" -o /dev/null --list | while read -r id _ key _; do
  dir=$cache/$key
  [ -f "$dir/result.json" ] || { printf '%-14s not run\n' "$id"; continue; }
  f=$(grep -o '"frequency_hz": *[0-9.e+-]*' "$dir/result.json" | head -1 | sed 's/.*: *//')
  skip=$(grep -o '"transient_periods_skipped": *[0-9]*' "$dir/result.json" | sed 's/.*: *//')
  awk -F, -v t0="$(awk -v f="$f" -v n="$skip" 'BEGIN { print n / f }')" -v id="$id" '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    $col["t_s"] >= t0 {
      n++; v += $col["v_p_m_s"]; b += $col["v_p_bottom_m_s"]
      m += $col["v_p_middle_m_s"]; t += $col["v_p_top_m_s"]
    }
    END { printf "%-14s %+8.2f %+8.2f %+8.2f %+8.2f\n", id, 1e3 * v / n, 1e3 * b / n, 1e3 * m / n, 1e3 * t / n }
  ' "$dir/timeseries.csv"
done
