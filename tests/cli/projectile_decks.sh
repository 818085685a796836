#!/bin/sh
# tests/cli/projectile_decks.sh CONING SRC BUILD -- every spinning-projectile
# deck (examples/projectile/*.yaml; issue 12) end to end through the CLI:
# the files each analysis promises, and headline numbers against
# independent expectations (docs/projectile.md, "Acceptance"):
#   McCoy sec. 10.11, every printed intermediate, to half a unit of its
#     last digit; McCoy's 105 mm M1 muzzle S_g 3.1;
#   the M107 at the muzzle: the exact roots against the integrated
#     equation (100 rtol), the boundaries by sweep against the criterion
#     (1e-10), McCoy's error against its predicted leading term (1e-3), the
#     published table converted on input against the converted one (1e-12);
#   seed 003's decks as projectile decks against missile_linear (1e-12);
#   the ASAT-13 trajectory against the published time of flight and
#     deceleration (1 %) and the figure's summit and largest yaw;
#   FT 155-AM-2: range and time of flight within 1.5 % at all 15 points,
#     drift right and 0..+30 %;
#   the twist sweep's verdicts flip at the criterion's twist;
# and a flight that leaves its Mach table mid-flight: exit 3 (found at run
# time, so kept like a numerical failure), the deck's key, the Mach and time
# reached in the message, the trajectory kept.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_projectile_decks"
PY=/usr/bin/python3
rm -rf "$W"
mkdir -p "$W"
fail() { echo "projectile_decks: FAIL: $*"; exit 1; }
need() { [ -s "$W/$1" ] || fail "missing $1"; }

n=0
for f in "$SRC"/examples/projectile/*.yaml; do
  d=$(basename "$f" .yaml)
  "$CONING" run "$f" --out "$W/$d" --quiet >"$W/$d.log" 2>&1 ||
    fail "$d: exit $? ($(tail -1 "$W/$d.log"))"
  need "$d/summary.json"
  n=$((n + 1))
done
[ $n -eq 10 ] || fail "ran $n projectile decks, expected 10"
for d in m107_muzzle mccoy_308 seed_magnus_as_projectile; do
  for f in stability.png stability.svg growth.png epicycle.png yaw.png \
           spin_sweep.csv magnus_sweep.csv timeseries.csv; do
    need "$d/$f"
  done
done
for d in m107_asat13 m107_charge8; do
  for f in trajectory.csv stability.png stability_factors.png epicycle.png \
           yaw.png trajectory.png; do
    need "$d/$f"
  done
done
need m107_firing_table/results.csv
need m107_twist_sweep/results.csv
"$CONING" run "$SRC/examples/coning/missile_magnus.yaml" --out "$W/seed_magnus" \
  --quiet >/dev/null 2>&1 || fail "missile_magnus"
"$CONING" run "$SRC/examples/coning/missile_finned.yaml" --out "$W/seed_finned" \
  --quiet >/dev/null 2>&1 || fail "missile_finned"

$PY - "$W" "$SRC" <<'EOF' || exit 1
import json, sys, csv
W, SRC = sys.argv[1], sys.argv[2]
bad = []
def res(d):
    return json.load(open('%s/%s/summary.json' % (W, d)))['results']
def v(r, k):
    x = r[k]
    return x['value'] if isinstance(x, dict) else x
def near(tag, got, want, tol, rel=False):
    e = abs(got - want) / (abs(want) if rel else 1.0)
    if not (e <= tol):
        bad.append('%s: %.12g, want %.12g (%s err %.3g > %.3g)'
                   % (tag, got, want, 'rel' if rel else 'abs', e, tol))

# McCoy 10.11: half a unit of the last printed digit
r = res('mccoy_308')
for k, want, tol in [('P', 0.021645, 5e-7), ('M', 0.000068889, 5e-10),
                     ('H', 0.00026597, 5e-9), ('T', 0.000015249, 5e-10),
                     ('S_g', 1.70, 0.005), ('S_d', 0.1147, 5e-5),
                     ('phi_F_mccoy', 0.017768, 5e-7),
                     ('phi_S_mccoy', 0.003877, 5e-7),
                     ('lambda_F_mccoy', -0.00031645, 5e-9),
                     ('lambda_S_mccoy', 0.00005048, 5e-9)]:
    near('mccoy_308 ' + k, v(r, k), want, tol)
if not (4.6 < v(r, 'S_g_required') < 4.65): bad.append('mccoy S_g required')
if v(r, 'stable') != 0: bad.append('mccoy_308: the slow arm grows')
near('M1 S_g', v(res('m1_105mm_muzzle'), 'S_g'), 3.1, 0.05)

# the M107 at the muzzle
r = res('m107_muzzle')
for k, want, tol in [('S_g', 3.2447, 5e-5), ('S_d', 0.8881, 5e-5),
                     ('omega_F_mccoy', 150.36, 5e-3),
                     ('omega_S_mccoy', 13.81, 5e-3),
                     ('lambda_F_mccoy_per_s', -0.903, 5e-4),
                     ('lambda_S_mccoy_per_s', -0.689, 5e-4),
                     ('repose_classical', 0.0459, 5e-5)]:
    near('m107_muzzle ' + k, v(r, k), want, tol)
# integrated against closed form: rtol 1e-10, bar 100 rtol
if not (v(r, 'epicycle_error_rel') < 1e-8): bad.append('m107 epicycle')
for k in ['p_boundary_rel_diff', 'p_gyro_rel_diff', 'T_boundary_rel_diff_slow',
          'T_boundary_rel_diff_fast']:
    if not (abs(v(r, k)) < 1e-10): bad.append('m107 ' + k + ' %g' % v(r, k))
if not (v(r, 'eig_vs_roots') < 1e-12): bad.append('m107 eig_vs_roots')
near('m107 lambda diff order', v(r, 'lambda_F_exact_minus_mccoy'),
     v(r, 'lambda_F_diff_predicted'), 1e-3, True)
near('m107 phi diff order', v(r, 'phi_F_exact_minus_mccoy'),
     v(r, 'phi_F_diff_predicted'), 1e-3, True)
q = res('m107_muzzle_published_table')
for k in ['S_g', 'S_d', 'lambda_F', 'lambda_S', 'phi_F', 'phi_S', 'P', 'M',
          'H', 'T', 'repose_right', 'p_required', 'C_Mpa_neutral_fast']:
    near('published table ' + k, v(q, k), v(r, k), 1e-12, True)

# seed 003 as projectile decks
for seed, prj in [('seed_magnus', 'seed_magnus_as_projectile'),
                  ('seed_finned', 'seed_finned_as_projectile')]:
    a, b = res(seed), res(prj)
    for ks, kp, sg in [('growth_plus_exact', 'lambda_F_per_s', 1),
                       ('growth_minus_exact', 'lambda_S_per_s', 1),
                       ('freq_plus_exact', 'omega_F', 1),
                       ('freq_minus_exact', 'omega_S', 1),
                       ('psi_dot_plus', 'omega_F_mccoy', 1),
                       ('psi_dot_minus', 'omega_S_mccoy', 1),
                       ('lambda_plus', 'lambda_F_mccoy_per_s', -1),
                       ('lambda_minus', 'lambda_S_mccoy_per_s', -1)]:
        near(prj + ' ' + kp, sg * v(b, kp), v(a, ks), 1e-12, True)
    if v(a, 'dynamically_stable') != v(b, 'stable'):
        bad.append(prj + ' verdict')

# ASAT-13 (published; figure readings as ranges)
r = res('m107_asat13')
near('asat TOF', v(r, 'time_of_flight'), 66.67, 0.01, True)
near('asat decel', v(r, 'decel_muzzle'), 4.45, 0.01, True)
if not (30 < v(r, 'summit_time') < 31.5): bad.append('asat summit time')
if not (1.2 < v(r, 'yaw_max') < 1.4 and 31 < v(r, 'yaw_max_time') < 33.5):
    bad.append('asat max yaw')
# charge 8, 2 rad/s: the python DOP853 reference (references.md R17)
r = res('m107_charge8')
near('charge8 TOF', v(r, 'time_of_flight'), 67.6617, 2e-4, True)
near('charge8 range', v(r, 'range'), 17786.8, 2e-4, True)

# FT 155-AM-2
ft = [row for row in csv.reader(l for l in open(SRC +
      '/examples/projectile/m107_ft155am2.csv') if not l.startswith('#'))][1:]
rows = list(csv.DictReader(open(W + '/m107_firing_table/results.csv')))
if len(rows) != 15: bad.append('FT rows %d' % len(rows))
for want, got in zip(ft, rows):
    rng, tof, dr = float(want[3]), float(want[4]), float(want[5])
    near('FT range ch%s' % want[0], float(got['range_m']), rng, 0.015, True)
    near('FT TOF ch%s' % want[0], float(got['time_of_flight_s']), tof, 0.015,
         True)
    e = float(got['drift_m']) / dr - 1
    if not (0 <= e <= 0.30): bad.append('FT drift ch%s %+.3f' % (want[0], e))

# the twist sweep: stable up to the criterion's twist, unstable beyond
rows = list(csv.DictReader(open(W + '/m107_twist_sweep/results.csv')))
tr = float(rows[0]['twist_required'])
for row in rows:
    n = float(row['parameters.twist'])
    if int(float(row['stable'])) != (1 if n < tr else 0):
        bad.append('twist %g: stable %s, criterion twist %.4f'
                   % (n, row['stable'], tr))
if bad:
    print('projectile_decks: FAIL:\n  ' + '\n  '.join(bad))
    sys.exit(1)
EOF

# ---- a flight that leaves its table (Mach 0.9 and up) mid-flight ----
T="$W/exit"
"$CONING" run "$SRC/tests/decks/projectile/table_exit.yaml" --out "$T" \
  >"$W/exit.log" 2>&1
rc=$?
[ $rc -eq 3 ] || fail "table exit: exit $rc, want 3"
grep -q "coning: error: .*table_exit.yaml:[0-9]*:[0-9]*: parameters.aero: the aerodynamic table (.*m107_aero_from_0.9.csv) covers Mach 0.9..2, held to Mach 0.9..2.05; the flight reaches Mach 0.9 at t = [0-9.]* s" \
  "$W/exit.log" || fail "table exit message: $(tail -1 "$W/exit.log")"
[ -s "$T/trajectory.csv" ] || fail "table exit: trajectory not kept"
grep -q '"status":[[:space:]]*"numeric"' "$T/summary.json" ||
  fail "table exit: status"
echo "projectile_decks: ok ($n decks)"
