#!/bin/sh
# tests/cli/sweep_mpi.sh CONING SRC BUILD -- the same sweep on 3 MPI ranks
# (localhost, oversubscribed) must write a results.csv identical to the
# single-process one (issue 3). Built without MPI, coning must refuse to run
# a sweep under mpirun instead. Skipped when mpirun is missing.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_sweep_mpi"
if ! command -v mpirun >/dev/null 2>&1; then
  echo "sweep_mpi: SKIP: mpirun not found"
  exit 0
fi
rm -rf "$W"
mkdir -p "$W"
fail() { echo "sweep_mpi: FAIL: $*"; exit 1; }
sed -e 's/t_end: "20 min"/t_end: "4 min"/' \
    -e 's/n: 5, scale: log/n: 7, scale: log/' \
    "$SRC/examples/aec/sweep.yaml" > "$W/deck.yaml" || exit 1
# MPI lives in libconing_mpi, beside libconing, which the CLI opens only
# under mpirun (issues 13, 15): neither the command nor the core library
# links libmpi (or PLplot, opened on the first plot)
if ldd "$CONING" "$BUILD"/libconing.so.0 2>/dev/null | grep -q 'libmpi\|libplplot'; then
  fail "coning or libconing links libmpi or libplplot"
fi
if [ ! -f "$BUILD/libconing_mpi.so.0" ]; then
  # built without MPI: under mpirun every rank would run the whole sweep
  # into one directory, so the sweep must refuse (exit 2, input error)
  OMP_NUM_THREADS=1 mpirun -n 2 --oversubscribe --allow-run-as-root \
    "$CONING" run "$W/deck.yaml" --out "$W/nompi" --quiet 2> "$W/nompi.err"
  grep -q "built without MPI" "$W/nompi.err" ||
    fail "a build without MPI ran under mpirun -n 2 without refusing"
  [ -f "$W/nompi/results.csv" ] && fail "the refused run wrote results.csv"
  echo "sweep_mpi: $CONING built without MPI: mpirun -n 2 refused (ok);" \
    "rank split not tested"
  exit 0
fi
"$CONING" run "$W/deck.yaml" --out "$W/one" --threads 2 --quiet ||
  fail "single-process run"
OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
  mpirun -n 3 --oversubscribe --allow-run-as-root \
  "$CONING" run "$W/deck.yaml" --out "$W/three" --quiet ||
  fail "mpirun -n 3"
[ -f "$W/three/sweep_journal.2.jsonl" ] || fail "rank 2 wrote no journal"
cmp "$W/one/results.csv" "$W/three/results.csv" ||
  fail "3-rank results.csv differs from the single-process one"
grep -q '"ranks"' "$W/three/summary.json" || fail "no ranks in the summary"
echo "sweep_mpi: ok (21 cases on 3 ranks identical to 1 process)"
exit 0
