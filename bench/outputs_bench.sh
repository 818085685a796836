#!/bin/sh
# Cost of the self-describing outputs (issue 14), as a user runs them:
#  1. --netcdf: wall time of `coning run` with and without it, REPS runs
#     each (interleaved, so machine load hits both alike), min/median/max,
#     on the AE-C Table 1 deck (a long time series: the worst case, the
#     run is mostly output) and on the gyrostat example;
#  2. report.html for a run with 6 plots (bench/report_bench.c).
# Usage: bench/outputs_bench.sh [build dir] [reps]
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}
REPS=${2:-7}
cmake --build "$B" --target coning_cli report_bench >/dev/null
T=$(mktemp -d)
stats() { sort -n | awk '{v[NR]=$1} END {printf "min %.3f s, median %.3f s, max %.3f s", v[1], v[int((NR+1)/2)], v[NR]}'; }
for deck in examples/aec/aec_table1.yaml examples/aec/gyrostat_rigid.yaml; do
  : >"$T/plain" ; : >"$T/nc"
  i=0
  while [ $i -lt "$REPS" ]; do
    for mode in plain nc; do
      rm -rf "$T/o"
      flag=""; [ $mode = nc ] && flag=--netcdf
      s=$(date +%s.%N)
      "$B/coning" run "$deck" --out "$T/o" --quiet $flag
      e=$(date +%s.%N)
      echo "$s $e" | awk '{print $2 - $1}' >>"$T/$mode"
    done
    i=$((i + 1))
  done
  n=$(ls "$T/o"/*.nc | wc -l)
  mp=$(sort -n "$T/plain" | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}')
  mn=$(sort -n "$T/nc" | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}')
  echo "$deck ($n netCDF files, $(du -ck "$T/o"/*.nc | tail -1 | cut -f1) kB):"
  echo "  without --netcdf: $(stats <"$T/plain")"
  echo "  with --netcdf:    $(stats <"$T/nc")"
  awk -v a="$mp" -v b="$mn" 'BEGIN { printf "  netCDF adds %.1f %% (medians)\n", 100 * (b / a - 1) }'
done
"$B/report_bench" examples/projectile/m107_charge8.yaml "$REPS"
rm -rf "$T"
