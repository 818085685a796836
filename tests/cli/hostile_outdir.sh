#!/bin/sh
# tests/cli/hostile_outdir.sh CONING SRC BUILD -- an output directory holds
# one run (issue 16 item 7): what the previous run wrote and this one does
# not is removed (plots: false after plots: true; exit 3 after a good run),
# DIR/manifest.json lists exactly the files there; an input error found by
# the analysis itself, and an input file kept inside --out under an output's
# name, leave the directory byte-identical; what killed runs left behind is
# removed by the next run; files coning did not write are never touched; two
# runs into one directory at once: the second is refused.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_hostile_outdir"
rm -rf "$W"
mkdir -p "$W"
EX="$SRC/examples"
nfail=0
fail() {
  echo "hostile_outdir: FAIL: $*"
  nfail=$((nfail + 1))
}
snapshot() {
  (cd "$1" && find . | LC_ALL=C sort | while read -r f; do
    if [ -f "$f" ]; then
      printf '%s %s\n' "$f" "$(sha256sum <"$f" | cut -c1-64)"
    else
      printf '%s dir\n' "$f"
    fi
  done)
}
# the directory's files against its manifest (plus the manifest, and the
# files named in $2 that coning did not write)
matches_manifest() {
  (cd "$1" && ls -A | grep -v '^manifest.json$' | LC_ALL=C sort) >"$W/ls"
  sed -n 's/.*"name":[[:space:]]*"\([^"]*\)".*/\1/p' "$1/manifest.json" |
    { cat; [ -n "${2:-}" ] && printf '%s\n' $2; } | LC_ALL=C sort >"$W/mf"
  cmp -s "$W/ls" "$W/mf" || {
    echo "  listing vs manifest: $(diff "$W/ls" "$W/mf" | tr '\n' ' ')"
    return 1
  }
}

# ---- plots: false after plots: true ------------------------------------------
D="$W/plots"
G="$EX/aec/gyrostat_rigid.yaml"
"$CONING" run "$G" --out "$D" --quiet --set run.t_end="6 s" || fail "run 1"
ls "$D"/*.png >/dev/null 2>&1 || fail "run 1 wrote no plots"
echo "my notes" >"$D/notes.txt" # not coning's: must survive
"$CONING" run "$G" --out "$D" --quiet --set run.t_end="6 s" \
  --set run.plots=false || fail "run 2"
ls "$D"/*.png >/dev/null 2>&1 && fail "the first run's plots are still there"
matches_manifest "$D" notes.txt || fail "plots: directory is not the manifest"
[ "$(cat "$D/notes.txt")" = "my notes" ] || fail "a user's file was touched"

# ---- exit 3 after a good run -------------------------------------------------
D="$W/numeric"
A="$EX/aec/aec_table1.yaml"
"$CONING" run "$A" --out "$D" --quiet --set run.t_end="3 min" || fail "good"
[ -f "$D/coning_rate.csv" ] || fail "good run wrote no coning_rate.csv"
"$CONING" run "$A" --out "$D" --quiet --set parameters.c=0.05 \
  --set parameters.rho_bar=0.02 --set initial.cone="0.3 deg" 2>/dev/null
rc=$?
[ $rc -eq 3 ] || fail "blow-up exit $rc, want 3"
[ -f "$D/coning_rate.csv" ] && fail "exit 3 kept the previous run's coning_rate.csv"
grep -q '"status":[[:space:]]*"numeric"' "$D/manifest.json" ||
  fail "manifest status"
matches_manifest "$D" || fail "numeric: directory is not the manifest"

# ---- an input error found by the analysis (late): byte-identical ------------
D="$W/late"
N="$EX/despin/near_resonance.yaml"
"$CONING" run "$N" --out "$D" --quiet --set run.plots=false || fail "near"
snapshot "$D" >"$W/late.before"
"$CONING" run "$N" --out "$D" --quiet --set initial.y2=3.0 2>"$W/late.err"
rc=$?
[ $rc -eq 2 ] || fail "initial.y2=3.0: exit $rc, want 2"
snapshot "$D" >"$W/late.after"
cmp -s "$W/late.before" "$W/late.after" ||
  fail "a late input error changed the directory: $(diff "$W/late.before" \
    "$W/late.after" | head -4 | tr '\n' ' ')"
# ... and a directory it had to create is removed again
"$CONING" run "$N" --out "$W/new/sub" --quiet --set initial.y2=3.0 \
  2>/dev/null
[ -e "$W/new" ] && fail "a late input error left the new directory behind"

# ---- an input inside --out under an output's name ----------------------------
D="$W/inside"
"$CONING" run "$G" --out "$D" --quiet --set run.t_end="6 s" || fail "inside 1"
cp "$G" "$D/timeseries.csv" # the deck, named like an output
snapshot "$D" >"$W/inside.before"
"$CONING" run "$D/timeseries.csv" --out "$D" --quiet 2>"$W/inside.err"
rc=$?
[ $rc -eq 2 ] || fail "deck inside --out: exit $rc, want 2"
grep -q 'this run would overwrite its input' "$W/inside.err" ||
  fail "deck inside --out: message $(cat "$W/inside.err")"
snapshot "$D" >"$W/inside.after"
cmp -s "$W/inside.before" "$W/inside.after" ||
  fail "the deck inside --out was overwritten"

# ... and an appendage file there named like the appendage_modes output
D="$W/inside_app"
mkdir -p "$D"
cp "$EX/flexible/appendage_baseline_modal.yaml" "$D/appendage_modal.yaml"
printf 'model: flex_appendage\nparameters:\n  appendage: "%s"\nanalysis: %s\n' \
  "inside_app/appendage_modal.yaml" appendage_modes >"$W/app_deck.yaml"
snapshot "$D" >"$W/app.before"
"$CONING" run "$W/app_deck.yaml" --out "$D" --quiet 2>"$W/app.err"
rc=$?
[ $rc -eq 2 ] || fail "appendage inside --out: exit $rc, want 2"
grep -q 'this run would overwrite its input' "$W/app.err" ||
  fail "appendage inside --out: message $(cat "$W/app.err")"
snapshot "$D" >"$W/app.after"
cmp -s "$W/app.before" "$W/app.after" ||
  fail "the appendage file inside --out was overwritten"

# ---- what killed runs left is removed --------------------------------------
D="$W/leftovers"
mkdir -p "$D/.coning-run.999999"
head -c 100000 /dev/zero >"$D/.timeseries.csv.tmp.12345" # an older version's
echo x >"$D/.coning-run.999999/timeseries.csv"
"$CONING" run "$G" --out "$D" --quiet --set run.t_end="6 s" || fail "leftover run"
[ -e "$D/.timeseries.csv.tmp.12345" ] && fail "an old temporary survived"
[ -e "$D/.coning-run.999999" ] && fail "a killed run's stage survived"
matches_manifest "$D" || fail "leftovers: directory is not the manifest"
# SIGKILL mid-run: its stage stays until the next run
"$CONING" run "$A" --out "$D" --quiet --set run.t_end="3000 min" &
P=$!
i=0
while [ $i -lt 500 ] && ! ls -a "$D" | grep -q '^\.coning-run\.'; do
  sleep 0.02
  i=$((i + 1))
done
sleep 0.3
kill -KILL $P
wait $P 2>/dev/null
"$CONING" run "$G" --out "$D" --quiet --set run.t_end="6 s" || fail "after kill"
ls -a "$D" | grep -q '^\.coning' && fail "after SIGKILL: $(ls -a "$D" | grep '^\.coning')"
matches_manifest "$D" || fail "after SIGKILL: directory is not the manifest"

# ---- two runs into one directory at once --------------------------------------
D="$W/two"
"$CONING" run "$A" --out "$D" --quiet --set run.t_end="300 min" \
  >"$W/two1.log" 2>&1 &
P=$!
i=0
while [ $i -lt 500 ] && [ ! -f "$D/.coning.lock" ]; do
  sleep 0.02
  i=$((i + 1))
done
"$CONING" run "$N" --out "$D" --quiet --set run.plots=false 2>"$W/two2.err"
rc=$?
wait $P
rc1=$?
[ $rc -eq 2 ] || fail "second run into a busy directory: exit $rc, want 2"
grep -q 'the directory is in use by another coning run (pid' "$W/two2.err" ||
  fail "busy message: $(cat "$W/two2.err")"
[ $rc1 -eq 0 ] || fail "the first run: exit $rc1: $(cat "$W/two1.log")"
grep -q '"deck":[[:space:]]*".*aec_table1.yaml"' "$D/summary.json" ||
  fail "summary.json is not the first run's"
[ -f "$D/surfaces.csv" ] && fail "the refused run wrote surfaces.csv"
matches_manifest "$D" || fail "two runs: directory is not the manifest"
# two sweeps at once: the second is refused, and --resume then completes
sed -e 's/t_end: "20 min"/t_end: "6 min"/' \
  -e 's/n: 5, scale: log/n: 12, scale: log/' \
  "$EX/aec/sweep.yaml" >"$W/sweep.yaml"
D="$W/sweeps"
"$CONING" run "$W/sweep.yaml" --out "$D" --quiet --threads 1 &
P=$!
i=0
while [ $i -lt 500 ] && [ ! -f "$D/.coning.lock" ]; do
  sleep 0.02
  i=$((i + 1))
done
"$CONING" run "$W/sweep.yaml" --out "$D" --quiet --threads 1 \
  --set sweep.run.t_end="5 min" 2>"$W/sw2.err"
rc=$?
"$CONING" run "$W/sweep.yaml" --out "$D" --quiet --resume 2>>"$W/sw2.err"
rc3=$?
wait $P
[ $rc -eq 2 ] && [ $rc3 -eq 2 ] ||
  fail "a second sweep (exit $rc) or --resume (exit $rc3) ran beside the first"
"$CONING" run "$W/sweep.yaml" --out "$W/sweep_ref" --quiet || fail "reference"
cmp -s "$D/results.csv" "$W/sweep_ref/results.csv" ||
  fail "the first sweep's results.csv was mixed with the second's"

echo "hostile_outdir: $nfail failed"
[ "$nfail" -eq 0 ]
