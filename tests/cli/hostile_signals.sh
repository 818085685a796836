#!/bin/sh
# tests/cli/hostile_signals.sh CONING SRC BUILD -- SIGINT and SIGTERM end a
# run cleanly (issue 16 item 8): exit 128 + signal, no temporary, stage or
# lock left behind (they used to stay, 14 MB to 4 GB each, removed by no
# later run), summary.json saying "interrupted" with the progress reached,
# the previous run's files gone (the directory is its manifest); a sweep
# stops between cases with every finished case journaled, and --resume then
# gives the uninterrupted results.csv.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_hostile_signals"
rm -rf "$W"
mkdir -p "$W"
EX="$SRC/examples"
nfail=0
fail() {
  echo "hostile_signals: FAIL: $*"
  nfail=$((nfail + 1))
}
matches_manifest() {
  (cd "$1" && ls -A | grep -v '^manifest.json$' | LC_ALL=C sort) >"$W/ls"
  sed -n 's/.*"name":[[:space:]]*"\([^"]*\)".*/\1/p' "$1/manifest.json" |
    LC_ALL=C sort >"$W/mf"
  cmp -s "$W/ls" "$W/mf" || {
    echo "  listing vs manifest: $(diff "$W/ls" "$W/mf" | tr '\n' ' ')"
    return 1
  }
}
# wait (up to 20 s) until "$1" names an existing file (a glob)
wait_for() {
  i=0
  while [ $i -lt 1000 ]; do
    for f in $1; do [ -e "$f" ] && return 0; done
    sleep 0.02
    i=$((i + 1))
  done
  return 1
}

# sh starts a background job with SIGINT ignored (no job control), and
# coning rightly leaves an ignored signal ignored: restore the default
SIGDFL="env --default-signal=INT" # $! must be the pid of coning itself
# wait for pid $1 to end, at most 30 s (then kill it: the signal was lost);
# its exit status in $rc
reap() {
  i=0
  while kill -0 "$1" 2>/dev/null && [ $i -lt 1500 ]; do
    sleep 0.02
    i=$((i + 1))
  done
  if kill -0 "$1" 2>/dev/null; then
    kill -KILL "$1"
    fail "pid $1 did not end within 30 s of the signal"
  fi
  wait "$1"
  rc=$?
}
A="$EX/aec/aec_table1.yaml"
for sig in INT TERM; do
  D="$W/sim_$sig"
  "$CONING" run "$A" --out "$D" --quiet --set run.t_end="3 min" ||
    fail "$sig: the earlier run"
  # a run far longer than the test: its temporary grows in the stage
  $SIGDFL "$CONING" run "$A" --out "$D" --quiet --set run.t_end="30000 min" \
    2>"$W/$sig.err" &
  P=$!
  wait_for "$D/.coning-run.*/.timeseries.csv.tmp" || fail "$sig: no temporary"
  sleep 0.5
  kill -$sig $P
  reap $P
  want=130
  [ $sig = TERM ] && want=143
  [ $rc -eq $want ] || fail "SIG$sig: exit $rc, want $want"
  hid=$(ls -A "$D" | grep '^\.')
  [ -z "$hid" ] || fail "SIG$sig left hidden files: $(echo $hid)"
  grep -q '"status":[[:space:]]*"interrupted"' "$D/summary.json" ||
    fail "SIG$sig: summary status"
  grep -q "interrupted by SIG$sig after .* s, at [0-9.]*% (simulate)" \
    "$D/summary.json" || fail "SIG$sig: summary without the progress reached"
  grep -q '"status":[[:space:]]*"interrupted"' "$D/manifest.json" ||
    fail "SIG$sig: manifest status"
  [ -f "$D/coning_rate.csv" ] && fail "SIG$sig: the earlier run's files stayed"
  matches_manifest "$D" || fail "SIG$sig: directory is not the manifest"
  grep -q "interrupted by SIG$sig" "$W/$sig.err" || fail "SIG$sig: no message"
done

# ---- a sweep stops between cases; --resume finishes it exactly ---------------
sed -e 's/t_end: "20 min"/t_end: "30 min"/' \
  -e 's/n: 5, scale: log/n: 12, scale: log/' \
  "$EX/aec/sweep.yaml" >"$W/sweep.yaml"
D="$W/sweep"
$SIGDFL "$CONING" run "$W/sweep.yaml" --out "$D" --quiet --threads 2 2>"$W/sw.err" &
P=$!
i=0
while [ $i -lt 1500 ]; do
  [ -f "$D/sweep_journal.jsonl" ] &&
    [ "$(wc -l <"$D/sweep_journal.jsonl")" -ge 6 ] && break
  sleep 0.02
  i=$((i + 1))
done
kill -INT $P
reap $P
[ $rc -eq 130 ] || fail "sweep SIGINT: exit $rc, want 130"
[ -f "$D/results.csv" ] && fail "an interrupted sweep wrote results.csv"
[ -f "$D/sweep_journal.jsonl" ] || fail "the journal was not kept"
grep -q '"status":[[:space:]]*"interrupted"' "$D/summary.json" ||
  fail "sweep summary status"
matches_manifest "$D" || fail "sweep: directory is not the manifest"
J=$(($(wc -l <"$D/sweep_journal.jsonl") - 1))
"$CONING" run "$W/sweep.yaml" --out "$D" --quiet --threads 2 --resume ||
  fail "resume after SIGINT"
"$CONING" run "$W/sweep.yaml" --out "$W/sweep_ref" --quiet --threads 2 ||
  fail "reference sweep"
cmp -s "$D/results.csv" "$W/sweep_ref/results.csv" ||
  fail "resumed results.csv differs from the uninterrupted run"
. "$SRC/tests/cli/lib/summary.sh"
R=$(result_of "$D/summary.json" nresumed)
[ "$R" -ge "$J" ] || fail "resumed $R cases, $J were journaled at the signal"
echo "hostile_signals: sweep stopped with $J of 36 cases journaled"

echo "hostile_signals: $nfail failed"
[ "$nfail" -eq 0 ]
