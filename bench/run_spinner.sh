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
# min/median/max are fields 4, 6, 8 of both sides' wall and cpu lines
echo "$c" | grep -E '^coning (wall|cpu)' >/tmp/spinner_bench_c.$$
echo "$s" | grep -E '^scipy +(wall|cpu)' >/tmp/spinner_bench_s.$$
awk 'NR == FNR { cmin[FNR] = $4; cmed[FNR] = $6; cmax[FNR] = $8; next }
     { printf "speed-up coning/scipy (%s): min %.0fx median %.0fx max %.0fx\n",
         $2, $4 / cmin[FNR], $6 / cmed[FNR], $8 / cmax[FNR] }' \
  /tmp/spinner_bench_c.$$ /tmp/spinner_bench_s.$$
rm -f /tmp/spinner_bench_c.$$ /tmp/spinner_bench_s.$$
