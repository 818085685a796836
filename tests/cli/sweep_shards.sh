#!/bin/sh
# tests/cli/sweep_shards.sh CONING SRC BUILD -- a sweep split into 3 shards
# (--shard I/3, each into its own directory, as a Slurm job array runs
# them), merged with `coning merge`, gives results.csv, results.nc and the
# sweep plot byte for byte as one run (issue 14); and what must be refused
# is refused with the directory untouched: a shard index out of range, a
# malformed --shard, shards of another deck, a missing shard, a shard of
# another split, --shard on an analysis that is not a sweep. Also --set on
# an axis named by a parameter path (the quoted key) and --progress.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_sweep_shards"
rm -rf "$W"
mkdir -p "$W"
fail() { echo "sweep_shards: FAIL: $*"; exit 1; }
ok() { echo "sweep_shards: ok: $*"; }
# 11 cases of the flexible damping sweep (0.8 s whole) and a 5-case one of
# the same deck (another sweep: other cases, another hash)
D="$W/deck.yaml"
cp "$SRC/examples/flexible/sweep_damping.yaml" "$D" || exit 1
sed 's/n: 11 }/n: 5 }/' "$D" > "$W/other.yaml"
cmp -s "$D" "$W/other.yaml" && fail "could not make the other deck"

"$CONING" run "$D" --out "$W/one" --netcdf --quiet || fail "single run"
for i in 0 1 2; do
  "$CONING" run "$D" --out "$W/shard$i" --shard $i/3 --quiet ||
    fail "shard $i/3"
  [ -f "$W/shard$i/sweep_journal.shard${i}of3.jsonl" ] ||
    fail "shard $i wrote no journal"
  [ -f "$W/shard$i/results.csv" ] && fail "shard $i wrote results.csv"
done
# the shards hold 4 + 4 + 3 cases (k mod 3), 11 in all
n=$(cat "$W"/shard*/sweep_journal.shard*.jsonl | grep -c '"case"')
[ "$n" -eq 11 ] || fail "shards journaled $n cases, expected 11"
"$CONING" merge "$D" --out "$W/merged" "$W/shard0" "$W/shard1" "$W/shard2" \
  --netcdf --quiet || fail "merge"
for f in results.csv results.csv.columns.json results.nc sweep.svg; do
  cmp "$W/one/$f" "$W/merged/$f" || fail "merged $f differs from one run's"
done
ok "3 shards + merge = one run (results.csv, columns.json, results.nc, sweep.svg byte for byte)"
# the merged directory is a complete sweep: --resume computes nothing
"$CONING" run "$D" --out "$W/merged" --resume --quiet || fail "resume merged"
grep -q '"nresumed"' "$W/merged/summary.json" || fail "no nresumed"
cmp "$W/one/results.csv" "$W/merged/results.csv" || fail "resumed merge differs"

# ---- refused, with nothing written or overwritten -----------------------
snap() { (cd "$1" && find . -type f | sort | xargs md5sum) 2>/dev/null; }
before=$(snap "$W/merged")
expect() { # exit status, message part, command...
  want=$1 msg=$2
  shift 2
  "$@" >"$W/err.txt" 2>&1
  rc=$?
  [ $rc -eq "$want" ] || { cat "$W/err.txt"; fail "$*: exit $rc, expected $want"; }
  grep -q -- "$msg" "$W/err.txt" || { cat "$W/err.txt"; fail "$*: no \"$msg\""; }
}
expect 64 "shard index is out of range" \
  "$CONING" run "$D" --out "$W/merged" --shard 3/3
expect 64 "expected I/N" "$CONING" run "$D" --out "$W/merged" --shard 1of3
expect 64 "expected I/N" "$CONING" run "$D" --out "$W/merged" --shard 1/0
expect 2 "sweep of another deck" \
  "$CONING" merge "$W/other.yaml" --out "$W/merged" "$W/shard0" "$W/shard1" \
  "$W/shard2"
expect 2 "shard 1 of 3 is not among" \
  "$CONING" merge "$D" --out "$W/merged" "$W/shard0" "$W/shard2"
"$CONING" run "$D" --out "$W/half0" --shard 0/2 --quiet || fail "shard 0/2"
expect 2 "split into" \
  "$CONING" merge "$D" --out "$W/merged" "$W/shard0" "$W/half0"
expect 2 "holds no sweep journal" \
  "$CONING" merge "$D" --out "$W/merged" "$W/one/.."
expect 2 "only analysis: sweep" \
  "$CONING" run "$SRC/examples/aec/gyrostat_rigid.yaml" --out "$W/merged" \
  --shard 0/2
[ "$(snap "$W/merged")" = "$before" ] || fail "a refused command changed $W/merged"
ok "refused: index out of range, malformed, another deck, a missing shard, another split, no journal, not a sweep; the directory unchanged"

# ---- --set on an axis named by a parameter path ---------------------------
"$CONING" run "$D" --out "$W/set" --quiet \
  --set 'sweep.grid."parameters.delta".n=3' || fail "--set quoted axis key"
n=$(($(wc -l < "$W/set/results.csv") - 1))
[ "$n" -eq 3 ] || fail "--set sweep.grid.\"parameters.delta\".n=3 gave $n cases"
# its end point, and the value is the deck's (0.05): 0, 0.025, 0.05
cut -d, -f2 "$W/set/results.csv" | tr '\n' ' ' | grep -q "parameters.delta 0 0.025 0.05 " ||
  fail "grid values $(cut -d, -f2 "$W/set/results.csv" | tr '\n' ' ')"
expect 2 "closing quote" "$CONING" check "$D" \
  --set 'sweep.grid."parameters.delta.n=3'
ok "--set 'sweep.grid.\"parameters.delta\".n=3' sets the axis"

# ---- --progress json / plain: machine-readable lines on stderr ------------
"$CONING" run "$D" --out "$W/prog" --progress json 2>"$W/prog.txt" >/dev/null ||
  fail "--progress json"
/usr/bin/python3 - "$W/prog.txt" <<'PYEOF' || fail "--progress json lines"
import json, sys
lines = [l for l in open(sys.argv[1]) if l.startswith("{")]
ev = [json.loads(l) for l in lines]
assert ev, "no progress line"
assert all(e["event"] == "progress" and 0 <= e["fraction"] <= 1 for e in ev)
assert ev[-1]["fraction"] == 1.0, ev[-1]
assert all(a["fraction"] <= b["fraction"] for a, b in zip(ev, ev[1:]))
PYEOF
"$CONING" run "$D" --out "$W/prog2" --progress plain 2>"$W/prog2.txt" >/dev/null ||
  fail "--progress plain"
grep -q "^progress fraction=1.0000 elapsed_s=[0-9.]* eta_s=0.000 what=sweep" "$W/prog2.txt" ||
  { cat "$W/prog2.txt"; fail "--progress plain: no final line"; }
expect 64 "expected plain, json" "$CONING" run "$D" --out "$W/prog3" --progress xml
ok "--progress json and plain"
exit 0
