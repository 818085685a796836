#!/bin/sh
# Accuracy of the final states of every example deck that integrates (its
# analysis has run settings), for rk8pd (the default before dop853) and the
# default method (auto: dop853 unless the model names another), at the
# deck's own tolerances, against a reference at rtol 1e-13, atol 1e-15
# (rk8pd; dop853 at the same tolerance is shown to agree with it).
# Error: max over components of |y - y_ref| / max(|y_ref|, 1e-6 max|y_ref|)
# (the floor for components passing near zero). nfev ratio: rhs evaluations
# of the default over rk8pd's, both with the deck's output grid.
# Usage: bench/accuracy.sh [build dir] [deck...]
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}
[ $# -gt 0 ] && shift
cmake --build "$B" --target integ_bench >/dev/null
DECKS=${*:-$(ls examples/*/*.yaml)}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
printf "%-34s %-7s %10s %10s %10s %10s\n" deck method rk8pd default "ref-ref" "nfev ratio"
for d in $DECKS; do
  "$B/integ_bench" "$d" --reps 1 --final --method rk8pd \
    --set run.rtol=1e-13 --set run.atol=1e-15 >"$T/ref" 2>/dev/null || continue
  "$B/integ_bench" "$d" --reps 1 --final --method dop853 \
    --set run.rtol=1e-13 --set run.atol=1e-15 >"$T/ref2" 2>/dev/null || continue
  "$B/integ_bench" "$d" --reps 1 --final --method rk8pd >"$T/a" 2>/dev/null || continue
  "$B/integ_bench" "$d" --reps 1 --final >"$T/b" 2>/dev/null || continue
  /usr/bin/python3 - "$d" "$T" <<'EOF'
import sys
d, T = sys.argv[1], sys.argv[2]
def final(f):
    for l in open(f):
        if l.startswith("final"):
            return [float(x) for x in l.split()[1:]]
def nfev(f):
    return int(open(f).readline().split()[11])
def meth(f):
    return open(f).readline().split()[2]
r = final(T + "/ref")
floor = 1e-6 * max(abs(b) for b in r)
def err(f):
    y = final(f)
    return max(abs(a - b) / max(abs(b), floor) for a, b in zip(y, r))
print("%-34s %-7s %10.2e %10.2e %10.2e %10.2f" % (
    d.split("examples/")[-1], meth(T + "/b"), err(T + "/a"), err(T + "/b"),
    err(T + "/ref2"), nfev(T + "/b") / nfev(T + "/a")))
EOF
done
