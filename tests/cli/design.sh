#!/bin/sh
# tests/cli/design.sh CONING SRC BUILD -- the design analyses from the
# command line (issue 17): exit statuses and what is kept, and the example
# decks' recorded results against the built-in searches they replace.
#   - a target out of reach within the bounds, a path not in the deck: exit
#     2, the output directory byte for byte as it was (an old file kept, no
#     solve.csv), the message naming file:line:col and the key;
#   - a search that runs out of iterations: exit 3, solve.csv with every
#     run and summary.json with the last iterate kept;
#   - a statistics run whose CI width is not reached: exit 3, cases.csv
#     with every case's drawn values kept; a killed one (its journal cut
#     mid-line) resumed gives the uninterrupted run's files byte for byte,
#     a foreign journal is refused;
#   - the golden record (checked against this build by golden_summaries.sh)
#     has the generic solve's (c, rho-bar) of examples/design/aec_cr_fit.yaml
#     within 1e-3 of cone_sweep's built-in fit (its targets are met to 2e-4
#     in ln theta, and d ln theta/d ln c ~ 2, so c and rho-bar to ~1e-4),
#     and the despin threshold factor below 1 (Eq. 45 suffices).
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_design"
rm -rf "$W"
mkdir -p "$W"
fail() {
  echo "design: FAIL: $*"
  exit 1
}
MOM='model: coning_moments
parameters: { mu: 0.4, p: "7.853981634 rad/s", kappa: "0.02 1/s^2", sigma: 10 }
initial: { mode: fast, theta: "0.1 deg" }'

# out of reach: tau1 in kappa [0.01, 0.05] is 60..310 s
cat >"$W/far.yaml" <<EOF
$MOM
analysis: solve
solve:
  analysis: derive
  vary:
    parameters.kappa: { min: 0.01, max: 0.05 }
  target:
    tau1_eq19: "2 h"
EOF
mkdir -p "$W/far" && echo keep >"$W/far/old.txt"
"$CONING" run "$W/far.yaml" --out "$W/far" --quiet 2>"$W/far.err"
rc=$?
[ $rc -eq 2 ] || fail "unreachable target: exit $rc, want 2"
grep -q "far.yaml:8:5: solve.vary.parameters.kappa: tau1_eq19 does not reach" \
  "$W/far.err" || fail "unreachable target message: $(cat "$W/far.err")"
[ "$(cat "$W/far/old.txt")" = keep ] || fail "old file changed"
[ -e "$W/far/solve.csv" ] && fail "a refused run wrote solve.csv"

# not in the deck, found by check too
sed 's/parameters.kappa:/parameters.kapa:/' "$W/far.yaml" >"$W/kapa.yaml"
"$CONING" check "$W/kapa.yaml" >/dev/null 2>"$W/kapa.err"
rc=$?
[ $rc -eq 2 ] || fail "unknown path: check exit $rc, want 2"
grep -q "kapa.yaml:8:5: parameters.kapa: not a parameter of model coning_moments (did you mean \"kappa\"?)" \
  "$W/kapa.err" || fail "unknown path message: $(cat "$W/kapa.err")"

# no convergence: exit 3, every run kept
sed -e 's/tau1_eq19: "2 h"/tau1_eq19: 100/' "$W/far.yaml" >"$W/slow.yaml"
printf '  xtol: 1e-12\n  max_iter: 2\n' >>"$W/slow.yaml"
"$CONING" run "$W/slow.yaml" --out "$W/slow" --quiet 2>"$W/slow.err"
rc=$?
[ $rc -eq 3 ] || fail "no convergence: exit $rc, want 3"
[ "$(grep -c ',ok,' "$W/slow/solve.csv")" -eq 4 ] ||
  fail "solve.csv should keep 2 bracket + 2 Brent runs: $(cat "$W/slow/solve.csv")"
grep -q '"status":	"numeric"' "$W/slow/summary.json" ||
  fail "summary status not numeric"
grep -q '"parameters.kappa"' "$W/slow/summary.json" ||
  fail "the last iterate is not in the summary"

# statistics whose width is not reached: exit 3, the cases kept
cat >"$W/mc.yaml" <<EOF
$MOM
analysis: statistics
sweep:
  analysis: derive
  random: { parameters.p: { dist: normal, mean: 7.85, sd: 0.5 } }
  samples: 120
  seed: 3
statistics:
  results: [mu_p]
  stop: { mu_p.mean: 1e-9 }
  batch: 40
EOF
"$CONING" run "$W/mc.yaml" --out "$W/mc" --quiet 2>"$W/mc.err"
rc=$?
[ $rc -eq 3 ] || fail "width not reached: exit $rc, want 3"
grep -q "widths were not reached in sweep.samples = 120" "$W/mc.err" ||
  fail "width message: $(cat "$W/mc.err")"
[ "$(wc -l <"$W/mc/cases.csv")" -eq 121 ] || fail "cases.csv: not 120 cases"
head -1 "$W/mc/cases.csv" | grep -q '^case,parameters.p_rad_per_s,status,mu_p_rad_per_s,error$' ||
  fail "cases.csv header: $(head -1 "$W/mc/cases.csv")"
[ -f "$W/mc/stats_mu_p.png" ] || fail "no histogram/ECDF plot"

# resume: a journal cut after 50 cases and a torn line gives, resumed,
# the uninterrupted run's cases.csv and statistics.csv byte for byte
sed -e 's/  stop: { mu_p.mean: 1e-9 }//' -e 's/  batch: 40//' "$W/mc.yaml" \
  >"$W/mcfull.yaml"
"$CONING" run "$W/mcfull.yaml" --out "$W/full" --quiet 2>"$W/full.err" ||
  fail "statistics run: $(cat "$W/full.err")"
[ "$(wc -l <"$W/full/statistics_journal.jsonl")" -eq 121 ] ||
  fail "journal: not a header and 120 cases"
mkdir -p "$W/cut"
cp "$W/full/manifest.json" "$W/cut/" 2>/dev/null
head -51 "$W/full/statistics_journal.jsonl" >"$W/cut/statistics_journal.jsonl"
sed -n 52p "$W/full/statistics_journal.jsonl" | cut -c1-20 | tr -d '\n' \
  >>"$W/cut/statistics_journal.jsonl"
"$CONING" run "$W/mcfull.yaml" --out "$W/cut" --resume --quiet \
  2>"$W/cut.err" || fail "resume: $(cat "$W/cut.err")"
grep -A1 '"nresumed"' "$W/cut/summary.json" | grep -q '"value":	50' ||
  fail "resume: not 50 cases read back"
cmp "$W/full/cases.csv" "$W/cut/cases.csv" || fail "resume: cases.csv differs"
cmp "$W/full/statistics.csv" "$W/cut/statistics.csv" ||
  fail "resume: statistics.csv differs"
# a journal of another deck is refused
sed 's/seed: 3/seed: 4/' "$W/mcfull.yaml" >"$W/other.yaml"
"$CONING" run "$W/other.yaml" --out "$W/cut" --resume --quiet 2>"$W/other.err"
[ $? -eq 2 ] || fail "foreign journal: not refused with exit 2"

# the recorded solve against the recorded built-in fit
G="$SRC/tests/golden/summaries.tsv"
val() { awk -F'\t' -v e="$1" -v k="$2" '$1 == e && $2 == k { print $3 }' "$G"; }
for pair in "parameters.c fit_sim_c" "parameters.rho_bar fit_sim_rho_bar"; do
  set -- $pair
  a=$(val design__aec_cr_fit "results.$1.value")
  b=$(val aec__cone_sweep "results.$2.value")
  [ -n "$a" ] && [ -n "$b" ] || fail "golden record lacks $1 / $2"
  awk -v a="$a" -v b="$b" 'BEGIN { d = (a - b) / b; exit !(d < 1e-3 && d > -1e-3) }' ||
    fail "solve's $1 = $a vs cone_sweep fit's $b"
done
f=$(val design__despin_trap_threshold "results.run.f_trap.value")
awk -v f="$f" 'BEGIN { exit !(f > 0.15 && f < 1) }' ||
  fail "despin threshold factor $f not in (0.15, 1)"
echo "design: ok"
