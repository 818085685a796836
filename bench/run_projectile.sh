#!/bin/sh
# Spinning-shell 6-DOF benchmark (issue 12): the M107 at 1386 rad/s for
# 67.7 s of flight at rtol 1e-8, coning (GSL rk8pd, projectile_6dof) against
# scipy solve_ivp DOP853 on the same equations (bench/projectile_scipy.py:
# the same forces, ISA and Steffen interpolation; the two give the same
# time of flight, range and drift to the printed digits), in the same run;
# then `coning run` of the deck as a user runs it (CSV, five plots), and the
# instruction count of one integration (callgrind, repeatable where wall
# times on a shared machine are not).
# Usage: bench/run_projectile.sh [build dir] [C repeats] [scipy repeats]
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}
NC=${2:-20}
NS=${3:-5}
cmake --build "$B" --target projectile_bench coning_cli >/dev/null
c=$("$B/projectile_bench" "$NC")
s=$(/usr/bin/python3 bench/projectile_scipy.py "$NS")
echo "$c"
echo "$s"
tc=$(echo "$c" | awk '/^coning/ {print $4}')
ts=$(echo "$s" | awk '{print $4}')
awk -v a="$ts" -v b="$tc" 'BEGIN { printf "speed-up coning/scipy (min wall): %.0fx\n", a / b }'
# as a user runs it: the whole CLI, files and plots included
T=$(mktemp -d)
for i in 1 2 3 4 5; do
  /usr/bin/time -f "%e" "$B/coning" run examples/projectile/m107_charge8.yaml \
    --out "$T/o$i" --quiet 2>>"$T/times"
done
sort -n "$T/times" | awk '{ v[NR] = $1 } END {
  printf "coning run (CSV + plots): wall min %.2f median %.2f max %.2f s (%d runs)\n",
         v[1], v[int((NR + 1) / 2)], v[NR], NR }'
rm -rf "$T"
if command -v valgrind >/dev/null 2>&1; then
  valgrind --tool=callgrind --callgrind-out-file=/dev/null \
    "$B/projectile_bench" 1 2>&1 | awk '/Collected/ {
      printf "callgrind: %s instructions (one integration + one analysis run, set-up included)\n", $4 }'
fi
