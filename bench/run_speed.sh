#!/bin/sh
# coning against scipy's solve_ivp(DOP853), side by side in one run, on the
# gyrostat, despin_exact, flexible_dualspin, missile_6dof and AE-C example
# decks with their own output grids (issue 15). Both sides keep every
# sample's state in memory; coning's file writing is timed on its own, and
# the whole CLI run (CSV, plots, summary) against the same scipy time.
#
#   bench/run_speed.sh [build dir]
#   env: REPS (coning repetitions, 9), SCIPY_REPS (3), CLI_REPS (5),
#        CALLGRIND (1: count instructions of the coning side; 0: skip),
#        CALLGRIND_SCIPY (1: also of the scipy side, by difference of a run
#        and a set-up-only run of the Python process; slow: minutes; the
#        AE-C hour is skipped)
#
# Per deck: wall time min/median/max of each side, the speed-up of the
# medians (and its range, scipy min / coning max .. scipy max / coning min),
# rhs evaluations per step and per sample, samples/no-samples cost of the
# coning run, the CSV writing (rows, flush, commit) and its share of the
# CLI run, the CLI run and its speed-up, callgrind's instruction count of
# coning_integ_run, and the largest relative difference of the final states
# (the same equations on both sides).
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}
REPS=${REPS:-9}
SCIPY_REPS=${SCIPY_REPS:-3}
CLI_REPS=${CLI_REPS:-5}
CALLGRIND=${CALLGRIND:-1}
CALLGRIND_SCIPY=${CALLGRIND_SCIPY:-0}
PY=/usr/bin/python3
cmake --build "$B" --target integ_bench coning_cli >/dev/null
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

# flexible_dualspin as a simulation: the unbalance deck's vehicle and
# forcing, 60 s sampled every 0.02 s
sed -e 's/^analysis: flex_response/analysis: simulate/' -e '/^run:/,$d' \
  examples/flexible/unbalance.yaml >"$T/flexible_unbalance_sim.yaml"
printf 'run:\n  t_end: "60 s"\n  dt_out: "0.02 s"\n' >>"$T/flexible_unbalance_sim.yaml"
# (the deck names builtin:baseline: no path relative to the deck)

DECKS="examples/aec/gyrostat_rigid.yaml examples/despin/exact_simulate.yaml
$T/flexible_unbalance_sim.yaml examples/coning/missile_6dof_lockin.yaml
examples/aec/aec_table1.yaml"

now() { date +%s.%N; }
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); $(date -u)"
for d in $DECKS; do
  n=$(basename "$d" .yaml)
  "$B/integ_bench" "$d" --reps "$REPS" --final --csv "$T/csv_$n" >"$T/$n.coning"
  "$B/integ_bench" "$d" --export "$T/$n.json"
  $PY bench/speed_scipy.py "$T/$n.json" "$SCIPY_REPS" >"$T/$n.scipy"
  : >"$T/$n.cli"
  r=0
  while [ $r -lt "$CLI_REPS" ]; do
    t0=$(now)
    "$B/coning" run "$d" --out "$T/out_$n" --quiet >/dev/null
    t1=$(now)
    echo "$t0 $t1" | awk '{printf "%.6f\n", $2 - $1}' >>"$T/$n.cli"
    r=$((r + 1))
  done
  ir=-
  if [ "$CALLGRIND" = 1 ] && command -v valgrind >/dev/null; then
    ir=$(valgrind --tool=callgrind --callgrind-out-file="$T/cg.$n" \
      --toggle-collect=coning_integ_run "$B/integ_bench" "$d" --reps 1 \
      --only samples 2>&1 | awk '/Collected/ {print $4}')
  fi
  echo "$ir" >"$T/$n.ir"
  irs=-
  if [ "$CALLGRIND_SCIPY" = 1 ] && [ "$n" != aec_table1 ]; then
    a=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null $PY \
      bench/speed_scipy.py "$T/$n.json" 1 2>&1 | awk '/Collected/ {print $4}')
    z=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null $PY \
      bench/speed_scipy.py "$T/$n.json" 0 2>&1 | awk '/Collected/ {print $4}')
    irs=$((a - z))
  fi
  echo "$irs" >"$T/$n.irs"
done

$PY - "$T" $DECKS <<'EOF'
import sys
T, decks = sys.argv[1], sys.argv[2:]
def fields(line):
    w = line.split()
    return {w[i]: w[i + 1] for i in range(len(w) - 1)}
def final(lines):
    for l in lines:
        if l.startswith("final"):
            return [float(x) for x in l.split()[1:]]
hdr = ("deck", "method", "coning s min/med/max", "scipy s min/med/max",
       "x med (min) [range]", "rhs/step", "rhs/sample", "smp/no",
       "csv s (% cli)", "cli s min/med/max", "cli x", "Ir coning",
       "Ir x", "final")
print("%-23s %-6s %-26s %-23s %-24s %-11s %-12s %-6s %-15s %-20s %-6s %-9s "
      "%-6s %s" % hdr)
print("%-23s %-6s %-26s %-23s %-24s %-11s %-12s" % (
    "", "", "", "", "", "coning|sci", "coning|sci"))
for d in decks:
    n = d.split("/")[-1][:-5]
    cl = open("%s/%s.coning" % (T, n)).read().splitlines()
    sl = open("%s/%s.scipy" % (T, n)).read().splitlines()
    c = fields(cl[0])
    s = fields(sl[0])
    ratio = [l for l in cl if "samples/nosamples" in l][0].split()[-1]
    csv = [l for l in cl if "csv write" in l][0].split()
    csv_med = float(csv[csv.index("med") + 1])
    cli = sorted(float(x) for x in open("%s/%s.cli" % (T, n)).read().split())
    ir = open("%s/%s.ir" % (T, n)).read().strip()
    irs = open("%s/%s.irs" % (T, n)).read().strip()
    irx = ("%.0f" % (int(irs) / int(ir)) if irs not in ("-", "")
           and ir not in ("-", "") else "-")
    cmin, cmed, cmax = float(c["min"]), float(c["med"]), float(c["max"])
    smin, smed, smax = float(s["min"]), float(s["med"]), float(s["max"])
    yc, ys = final(cl), final(sl)
    m = min(len(yc), len(ys))
    fl = 1e-6 * max(abs(v) for v in ys[:m])
    fd = max(abs(a - b) / max(abs(b), fl) for a, b in zip(yc[:m], ys[:m]))
    if n.startswith("aec"):  # 7 states on the scipy side: compare u1
        fd = abs(yc[0] - ys[0]) / abs(ys[0])
    clmed = cli[len(cli) // 2]
    cx = smed / clmed
    print("%-23s %-6s %8.5f %8.5f %8.5f %7.4f %7.4f %7.4f %5.0f (%4.0f) [%4.0f-%4.0f] "
          "%5s|%-5s %5s|%-6s %-6s %6.4f (%3.0f%%) %6.3f %6.3f %6.3f %-6s %-9s "
          "%-6s %.0e"
          % (n[:23], cl[0].split()[2], cmin, cmed, cmax, smin, smed, smax,
             smed / cmed, smin / cmin, smin / cmax, smax / cmin,
             c["rhs/step"], s["rhs/step"], c["rhs/sample"], s["rhs/sample"],
             ratio, csv_med, 100 * csv_med / clmed, cli[0], clmed, cli[-1],
             ("%.0f" if cx >= 10 else "%.2f") % cx,
             "%.3gM" % (int(ir) / 1e6) if ir not in ("-", "") else "-", irx,
             fd))
EOF
