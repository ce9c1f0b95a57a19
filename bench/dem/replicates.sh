#!/usr/bin/env bash
# Two DEM runs of the same points from different packings (campaigns that differ in their seed):
# each point's v_c in both, the difference, whether the replicate is within the verification
# goal max(20 %, 0.5 mm/s) of the first run and whether the two agree on the flow state. The
# spread between replicates is the floor under any reduced model's error against one DEM run.
# Points are paired by their operating point (the overrides `vibcon campaign --list` prints);
# points of the first campaign that the second does not have, or not yet run, are left out.
# Usage: bench/dem/replicates.sh VIBCON FIRST_CAMPAIGN SECOND_CAMPAIGN CACHE
#   e.g. bench/dem/replicates.sh build/cli/vibcon data/campaigns/verification.toml \
#          data/campaigns/replicates.toml "$(build/cli/vibcon cache path)"
set -euo pipefail
vibcon=$1 first=$2 second=$3 cache=$4
list() {  # id, v_c [mm/s] and state of every finished run, keyed by its overrides
  "$vibcon" campaign "$1" --cache "$cache" -o /dev/null --list | while read -r id _ key overrides; do
    f=$cache/$key/result.json
    [ -f "$f" ] || continue
    v=$(grep -o '"conveying_velocity_mm_s": *[0-9.e+-]*' "$f" | sed 's/.*: *//')
    s=$(grep -o '"flow_state": *[0-9]' "$f" | sed 's/.*: *//')
    printf '%s %s %s %s\n' "$overrides" "$id" "$v" "$s"
  done
}
awk 'NR == FNR { id[$1] = $2; v[$1] = $3; s[$1] = $4; next }
  FNR == 1 { printf "%-12s %10s %10s %9s  %-4s %-6s\n", "point", "first", "replicate", "diff", "goal", "states" }
  ($1 in v) {
    d = $3 - v[$1]; a = d < 0 ? -d : d; tol = 0.2 * (v[$1] < 0 ? -v[$1] : v[$1]); if (tol < 0.5) tol = 0.5
    n++; g += (a <= tol); st += ($4 == s[$1]); e[n] = a
    printf "%-12s %+10.3f %+10.3f %+9.3f  %-4s %s>%s\n", id[$1], v[$1], $3, d, a <= tol ? "yes" : "no", s[$1], $4
  }
  END {
    if (n == 0) { print "no point run in both campaigns"; exit 1 }
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (e[j] < e[i]) { t = e[i]; e[i] = e[j]; e[j] = t }
    med = n % 2 ? e[(n + 1) / 2] : (e[n / 2] + e[n / 2 + 1]) / 2
    printf "%d points: median |diff| %.3f mm/s, worst %.3f, replicate within goal of the first %d, states agree %d\n", n, med, e[n], g, st
  }' <(list "$first") <(list "$second")
