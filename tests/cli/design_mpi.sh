#!/bin/sh
# tests/cli/design_mpi.sh CONING SRC BUILD -- the statistics analysis on 2
# MPI ranks (localhost, oversubscribed) must write the statistics.csv,
# cases.csv and summary results of the single-process run, stopping after
# the same batch (the stopping rule decided on rank 0 from every rank's
# cases), also when resumed from a cut journal. Built without MPI, coning
# must refuse instead. Skipped when mpirun is missing.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_design_mpi"
if ! command -v mpirun >/dev/null 2>&1; then
  echo "design_mpi: SKIP: mpirun not found"
  exit 0
fi
rm -rf "$W"
mkdir -p "$W"
fail() { echo "design_mpi: FAIL: $*"; exit 1; }
. "$SRC/tests/cli/lib/summary.sh"
# the AE-C Monte Carlo deck made cheap: a Wilson width of 0.2
# for P(cone_final > 0.318 deg) checked every 16 cases: it stops after a
# few batches (about 100 cases for p near 1/2), well before samples = 400,
# so the stop is a decision, not the end of the sample
sed -e 's/cone_final.exceed: 0.08/cone_final.exceed: 0.2/' \
  -e 's/batch: 50/batch: 16/' -e 's/samples: 2000/samples: 400/' \
  "$SRC/examples/design/aec_mc_statistics.yaml" >"$W/deck.yaml" || exit 1
run2() { # mpirun -n 2 coning run ARGS...
  OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
    mpirun -n 2 --oversubscribe --allow-run-as-root "$CONING" run "$@"
}
if [ ! -f "$BUILD/libconing_mpi.so.0" ]; then
  # built without MPI: every rank would run every case into one directory
  run2 "$W/deck.yaml" --out "$W/nompi" --quiet 2>"$W/nompi.err"
  grep -q "built without MPI" "$W/nompi.err" ||
    fail "a build without MPI ran statistics under mpirun -n 2: $(cat "$W/nompi.err")"
  [ -f "$W/nompi/statistics.csv" ] && fail "the refused run wrote statistics.csv"
  echo "design_mpi: built without MPI: mpirun -n 2 refused (ok);" \
    "rank split not tested"
  exit 0
fi
"$CONING" run "$W/deck.yaml" --out "$W/one" --threads 2 --quiet ||
  fail "single-process run"
run2 "$W/deck.yaml" --out "$W/two" --quiet 2>"$W/two.err" ||
  fail "mpirun -n 2: $(cat "$W/two.err")"
n=$(result_of "$W/one/summary.json" ncases)
[ "$(result_of "$W/one/summary.json" width_reached)" = 1 ] ||
  fail "the single-process run did not reach the width"
[ "$n" -lt 400 ] && [ $((n % 16)) -eq 0 ] ||
  fail "the single-process run did not stop at a batch end before 400: $n"
[ "$(result_of "$W/two/summary.json" ranks)" = 2 ] ||
  fail "no ranks = 2 in the 2-rank summary"
same() { # DIR: its files and summary results are those of one process
  for f in statistics.csv cases.csv; do
    cmp "$W/one/$f" "$1/$f" || fail "$1/$f differs from the single-process one"
  done
  # every result but the run's own timing, threads and ranks
  for d in one "${1##*/}"; do
    awk '/^\t"results":/ { r = 1 } r { print } r && /^\t}/ { exit }' \
      "$W/$d/summary.json" |
      awk '/^\t\t"(wall|wall_statistics|threads|ranks|nresumed)":/ { s = 1 }
           s { if (/^\t\t}/) s = 0; next } { print }' >"$W/$d.results"
  done
  cmp "$W/one.results" "$W/${1##*/}.results" ||
    fail "$1/summary.json results differ from the single-process ones"
}
same "$W/two"
# every case was run once, by one rank (rank 0 journals them all)
[ "$(wc -l <"$W/two/statistics_journal.jsonl")" -eq $((n + 1)) ] ||
  fail "the 2-rank journal has not $n cases"
# a 2-rank run killed after 21 cases (the 22nd torn), resumed on 2 ranks
mkdir -p "$W/cut"
head -22 "$W/one/statistics_journal.jsonl" >"$W/cut/statistics_journal.jsonl"
sed -n 23p "$W/one/statistics_journal.jsonl" | cut -c1-20 | tr -d '\n' \
  >>"$W/cut/statistics_journal.jsonl"
run2 "$W/deck.yaml" --out "$W/cut" --resume --quiet 2>"$W/cut.err" ||
  fail "mpirun -n 2 --resume: $(cat "$W/cut.err")"
[ "$(result_of "$W/cut/summary.json" nresumed)" = 21 ] ||
  fail "the resumed 2-rank run did not read back 21 cases"
same "$W/cut"
echo "design_mpi: ok ($n of 400 cases on 2 ranks identical to 1 process," \
  "stopped at the same batch; resumed too)"
exit 0
