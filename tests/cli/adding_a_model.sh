#!/bin/sh
# tests/cli/adding_a_model.sh CONING SRC BUILD -- docs/dev/adding-a-model.md
# stays true: the model file it prints is src/models/symmetric_top.c to the
# byte, the model is registered (coning models), and the page's deck runs
# and ends at the closed form of the model's header: tan(cone) falls by
# |g| per sample after the first, with
#   g = e^{i a} - (k/(i lambda A)) (e^{i a} - 1),  a = lambda T_s,
# so over t_end = 120 s = 2400 samples tan(cone_final) = tan(2 deg)
# |g|^2399. The run's tolerances (rtol 1e-11) leave ~1e-8 relative; 1e-6
# is allowed.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_adding_a_model"
rm -rf "$W"
mkdir -p "$W"
DOC="$SRC/docs/dev/adding-a-model.md"
fail() { echo "adding_a_model: FAIL: $*"; exit 1; }

awk '/^<!-- file: src\/models\/symmetric_top.c -->$/ { f = 1; next }
     f && /^```c$/ { c = 1; next }
     c && /^```$/ { exit }
     c { print }' "$DOC" >"$W/from_doc.c"
cmp -s "$W/from_doc.c" "$SRC/src/models/symmetric_top.c" ||
  fail "the page's copy of src/models/symmetric_top.c differs from the file"

"$CONING" models | grep -q '^ *symmetric_top' ||
  fail "symmetric_top is not in 'coning models'"

awk '/^## A deck$/ { d = 1 } d && /^```yaml$/ { y = 1; next }
     y && /^```$/ { exit } y { print }' "$DOC" >"$W/top.yaml"
[ -s "$W/top.yaml" ] || fail "no deck on the page"
"$CONING" run "$W/top.yaml" --out "$W/out" --quiet >"$W/log" 2>&1 ||
  fail "the page's deck does not run: $(cat "$W/log")"
. "$SRC/tests/cli/lib/summary.sh"
v=$(result_of "$W/out/summary.json" cone_final)
[ -n "$v" ] || fail "no cone_final"
awk -v v="$v" 'BEGIN {
  pi = atan2(0, -1); A = 100; k = 5; lam = 1; h = 0.05; a = lam * h
  q = k / (lam * A)  # g = (cos a - q sin a) + i (sin a + q (cos a - 1))
  gr = cos(a) - q * sin(a); gi = sin(a) + q * (cos(a) - 1)
  g = sqrt(gr * gr + gi * gi)
  t0 = sin(2 * pi / 180) / cos(2 * pi / 180)
  want = atan2(t0 * exp(2399 * log(g)), 1) * 180 / pi
  d = v - want; if (d < 0) d = -d
  if (d > 1e-6 * want) { printf "cone_final %s deg, closed form %.12g\n", v, want; exit 1 }
}' || fail "the deck's final cone angle is not the closed form"
echo "adding_a_model: ok"
