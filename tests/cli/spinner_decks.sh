#!/bin/sh
# The spinner from the command line: `coning models spinner` documents every
# record kind with its fields; the yo-yo example run as a user would, its
# final spin against the planar closed form it derives (the small coning of
# the example moves it by 5e-6 relative: bar 1e-4) and its CSV columns named
# per case (no damper columns with a yo-yo only); --set into a record
# (a damper added, a rotor's motor law set) and a record field's error from
# --set, exit 2, nothing written.
# Args: coning binary, source dir, build dir.
set -u
CONING=$1 SRC=$2 BLD=$3
T=$BLD/cli_spinner
rm -rf "$T" && mkdir -p "$T"
fails=0 passes=0
ok() { passes=$((passes + 1)); }
bad() { fails=$((fails + 1)); echo "FAIL: $*" >&2; }
cd "$SRC"
. tests/cli/lib/summary.sh

# 1. the model's documentation lists the record kinds and their fields
"$CONING" models spinner >"$T/models.txt" 2>&1 && ok || bad "models spinner"
for w in "type: pendulum" "type: ball_in_tube" "type: slug" \
         "type: viscous_wheel" "law: speed" "law: despin" \
         "type: gravity_gradient" "max_wrap" "rolling" "foreshortening"; do
  grep -q "$w" "$T/models.txt" && ok || bad "models spinner: no '$w'"
done

# 2. the yo-yo example
"$CONING" run examples/spinner/yoyo.yaml --out "$T/yoyo" --quiet \
  >"$T/yoyo.log" 2>&1 && ok || bad "yoyo: $(cat "$T/yoyo.log")"
w=$(result_of "$T/yoyo/summary.json" w3_final)
c=$(awk '/"yoyo_spin_final_tangential":/ { f = 1 } f && /"value":/ {
  sub(/,$/, "", $2); print $2; exit }' "$T/yoyo/summary.json")
awk -v a="$w" -v b="$c" 'BEGIN { exit !(a - b < 1e-4 * b && b - a < 1e-4 * b) }' &&
  ok || bad "yoyo final spin $w, closed form $c"
head -1 "$T/yoyo/timeseries.csv" | grep -q 'yoyo_angle_rad' && ok ||
  bad "yoyo CSV header"

# 3. --set into records: a damper added, a motor law; a bad field refused
"$CONING" run examples/spinner/dual_spin_dampers.yaml --out "$T/set" --quiet \
  --set run.t_end=20 --set run.plots=false \
  --set 'parameters.dampers[2]={type: slug, J: 0.5, nu: 0.2}' \
  --set 'parameters.rotors[0].motor={law: speed, kp: 200, ki: 20}' \
  >"$T/set.log" 2>&1 && ok || bad "--set records: $(cat "$T/set.log")"
head -1 "$T/set/timeseries.csv" | grep -q 'damper3_rel_rate' && ok ||
  bad "added slug's column: $(head -1 "$T/set/timeseries.csv" | cut -c1-200)"
"$CONING" run examples/spinner/dual_spin_dampers.yaml --out "$T/bad" \
  --set 'parameters.dampers[0].gama=0.3' >"$T/bad.log" 2>&1
rc=$?
[ $rc -eq 2 ] && ok || bad "bad record field: exit $rc"
grep -q 'parameters.dampers\[0\].gama: unknown key' "$T/bad.log" && ok ||
  bad "bad record field message: $(cat "$T/bad.log")"
[ -e "$T/bad" ] && bad "output written for a bad deck" || ok

echo "cli_spinner_decks: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
