#!/bin/sh
# tests/cli/hostile_journal.sh CONING SRC BUILD -- sweep journals (issue 16
# items 6, 7, 10): a resumed sweep and an MPI sweep write the results.csv of
# one uninterrupted run byte for byte, with journaled values that do not
# round-trip at 15 digits (the issue's case: AE-C, t_end 60 min, a 12-point
# grid); a journal record without results, a corrupt line in the middle and
# a foreign journal are refused with their line, leaving the directory as
# it was; a torn last line is cut.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_hostile_journal"
rm -rf "$W"
mkdir -p "$W"
nfail=0
fail() {
  echo "hostile_journal: FAIL: $*"
  nfail=$((nfail + 1))
}
snapshot() {
  (cd "$1" && find . -type f | LC_ALL=C sort | xargs -r sha256sum)
}
# numbers in a journal that 15 significant digits do not give back
lossy15() {
  awk -F'[][,:{}"]+' '{ for (i = 1; i <= NF; i++)
      if ($i ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/ && $i ~ /[.eE]/) {
        x = $i + 0; if (sprintf("%.15g", x) + 0 != x) n++ } }
    END { print n + 0 }' "$1"
}
# wait (up to 30 s) until a journal holds at least $2 lines
wait_lines() {
  i=0
  while [ $i -lt 1500 ]; do
    if [ -f "$1" ] && [ "$(wc -l <"$1")" -ge "$2" ]; then return 0; fi
    sleep 0.02
    i=$((i + 1))
  done
  return 1
}

# ---- 1. the issue's sweep: killed, resumed, byte-identical ----------------
sed -e 's/t_end: "20 min"/t_end: "60 min"/' \
  -e 's/n: 5, scale: log/n: 12, scale: log/' \
  "$SRC/examples/aec/sweep.yaml" >"$W/deck.yaml" || exit 1
"$CONING" run "$W/deck.yaml" --out "$W/full" --threads 2 --quiet ||
  fail "uninterrupted sweep"
L=$(lossy15 "$W/full/sweep_journal.jsonl")
[ "$L" -gt 0 ] || fail "no journaled value needs more than 15 digits: the" \
  "test would not see a lossy journal"
echo "hostile_journal: $L journaled values need 16-17 digits"
"$CONING" run "$W/deck.yaml" --out "$W/killed" --threads 2 --quiet &
P=$!
wait_lines "$W/killed/sweep_journal.jsonl" 12
kill -KILL $P 2>/dev/null
wait $P 2>/dev/null
[ -f "$W/killed/results.csv" ] && fail "the sweep finished before the kill"
"$CONING" run "$W/deck.yaml" --out "$W/killed" --threads 2 --resume \
  --quiet || fail "resume"
cmp "$W/full/results.csv" "$W/killed/results.csv" ||
  fail "resumed results.csv differs from the uninterrupted run"
# resumed from a journal holding every case: all values read back
mkdir -p "$W/all"
cp "$W/full/sweep_journal.jsonl" "$W/all/"
"$CONING" run "$W/deck.yaml" --out "$W/all" --resume --quiet ||
  fail "resume of a complete journal"
cmp "$W/full/results.csv" "$W/all/results.csv" ||
  fail "results.csv from a complete journal differs"
grep -q '"nresumed":' "$W/all/summary.json" &&
  . "$SRC/tests/cli/lib/summary.sh" &&
  [ "$(result_of "$W/all/summary.json" nresumed)" = 36 ] ||
  fail "not every case read back from the complete journal"

# ---- 2. MPI: 3 ranks, the same file ----------------------------------------
if command -v mpirun >/dev/null 2>&1 && ldd "$CONING" | grep -q libmpi; then
  OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 \
    mpirun -n 3 --oversubscribe --allow-run-as-root \
    "$CONING" run "$W/deck.yaml" --out "$W/mpi" --quiet ||
    fail "mpirun -n 3"
  cmp "$W/full/results.csv" "$W/mpi/results.csv" ||
    fail "3-rank results.csv differs from one process"
  # only sweep and statistics split cases: a simulate under mpirun is refused
  OMP_NUM_THREADS=1 mpirun -n 2 --oversubscribe --allow-run-as-root \
    "$CONING" run "$SRC/examples/aec/gyrostat_rigid.yaml" --out "$W/mpi1" \
    --quiet 2>"$W/mpi1.err"
  grep -q 'runs in one process: under mpirun with 2 ranks' "$W/mpi1.err" ||
    fail "a simulate under mpirun -n 2 was not refused: $(cat "$W/mpi1.err")"
  [ -e "$W/mpi1" ] && fail "the refused MPI run created its directory"
else
  echo "hostile_journal: MPI part skipped (no mpirun or not an MPI build)"
fi

# ---- 3. journals that must be refused ---------------------------------------
sed -e 's/t_end: "20 min"/t_end: "2 min"/' \
  -e 's/n: 5, scale: log/n: 4, scale: log/' \
  "$SRC/examples/aec/sweep.yaml" >"$W/small.yaml"
"$CONING" run "$W/small.yaml" --out "$W/s" --quiet || fail "small sweep"
J="$W/s/sweep_journal.jsonl"
cp "$J" "$W/journal.good"
refused() { # name, awk program editing the journal, expected message
  rm -rf "$W/$1"
  cp -a "$W/s" "$W/$1"
  awk "$2" "$W/journal.good" >"$W/$1/sweep_journal.jsonl"
  snapshot "$W/$1" >"$W/$1.before"
  "$CONING" run "$W/small.yaml" --out "$W/$1" --resume --quiet \
    2>"$W/$1.err"
  rc=$?
  [ $rc -eq 2 ] || fail "$1: exit $rc, want 2: $(cat "$W/$1.err")"
  grep -qF -- "$3" "$W/$1.err" || fail "$1: message: $(cat "$W/$1.err")"
  snapshot "$W/$1" >"$W/$1.after"
  cmp -s "$W/$1.before" "$W/$1.after" ||
    fail "$1: a refused --resume changed the directory"
}
# an "ok" record without results (was a row of NaN)
refused ok_no_results 'NR == 3 { print "{\"case\":1,\"ok\":true}"; next } 1' \
  'sweep_journal.jsonl:3: corrupt journal record (a finished case without its results'
# a corrupt line in the middle (every later record was dropped)
refused corrupt_middle 'NR == 4 { print "{\"case\":2,"; next } 1' \
  'sweep_journal.jsonl:4: corrupt journal record (not valid JSON)'
# another sweep's journal
refused foreign 'NR == 1 { sub(/"hash":"[0-9a-f]*"/, "\"hash\":\"0123456789abcdef\"") } 1' \
  'this journal was written by a different sweep'
# a torn last line is cut and its case computed again
rm -rf "$W/torn"
cp -a "$W/s" "$W/torn"
rm "$W/torn/results.csv"
head -n 6 "$W/journal.good" >"$W/torn/sweep_journal.jsonl"
printf '{"case":9,"ok":tr' >>"$W/torn/sweep_journal.jsonl"
"$CONING" run "$W/small.yaml" --out "$W/torn" --resume --quiet ||
  fail "resume after a torn line"
cmp "$W/s/results.csv" "$W/torn/results.csv" ||
  fail "results.csv after a torn line differs"
[ "$(grep -c . "$W/torn/sweep_journal.jsonl")" -eq "$(grep -c . "$J")" ] ||
  fail "the torn line was not replaced"

echo "hostile_journal: $nfail failed"
[ "$nfail" -eq 0 ]
