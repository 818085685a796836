#!/bin/sh
# Spinner benchmark (issue 10): coning against scipy solve_ivp DOP853 on the
# same equations (bench/spinner_proto.py, the theory note's independent
# prototype), a dual-spin vehicle with two dampers, 1 h, rtol 1e-10, the
# deck's 1-s output grid held in memory on both sides; wall time
# min/median/max over repeated runs, the final cone of both (agreement).
# Usage: bench/run_spinner.sh [build dir] [coning runs] [scipy runs]
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}
NC=${2:-10}
NS=${3:-3}
cmake --build "$B" --target spinner_bench >/dev/null
c=$("$B/spinner_bench" "$NC")
s=$(cd bench && /usr/bin/python3 spinner_scipy.py "$NS")
echo "$c"
echo "$s"
# wall min/median/max are fields 4, 6, 8 of both first lines
echo "$c" | head -1 >/tmp/spinner_bench_c.$$
echo "$s" | head -1 >/tmp/spinner_bench_s.$$
awk 'NR == FNR { cmin = $4; cmed = $6; cmax = $8; next }
     { printf "speed-up coning/scipy: min %.0fx median %.0fx max %.0fx\n",
         $4 / cmin, $6 / cmed, $8 / cmax }' \
  /tmp/spinner_bench_c.$$ /tmp/spinner_bench_s.$$
rm -f /tmp/spinner_bench_c.$$ /tmp/spinner_bench_s.$$
