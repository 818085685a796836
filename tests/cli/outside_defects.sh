#!/bin/sh
# The defects found from outside (issue 9), end to end: each section failed
# before its fix. Args: coning binary, source dir, build dir.
set -u
CONING=$1 SRC=$2 BLD=$3
T=$BLD/cli_outside_defects
rm -rf "$T" && mkdir -p "$T/deck/sub" "$T/elsewhere"
fails=0 passes=0
ok() { passes=$((passes + 1)); }
bad() { fails=$((fails + 1)); echo "FAIL: $*" >&2; }
cd "$SRC"

# 1. `appendage: none` in a deck outside the working directory: the word is
# not a file name (it was resolved to DECKDIR/none)
sed 's|appendage: "builtin:baseline"|appendage: none|' \
  examples/flexible/baseline.yaml >"$T/deck/sub/rigid.yaml"
(cd "$T/elsewhere" && "$CONING" check ../deck/sub/rigid.yaml) >"$T/none.log" 2>&1 &&
  ok || bad "appendage none from another directory: $(tail -1 "$T/none.log")"
grep -q '^  appendage *= none$' "$T/none.log" && ok ||
  bad "appendage none: $(grep appendage "$T/none.log" | head -1)"
# ... while a file name beside the deck is still resolved against it
cp examples/flexible/panel1.yaml "$T/deck/sub/"
sed 's|appendage: "builtin:baseline"|appendage: panel1.yaml|' \
  examples/flexible/baseline.yaml >"$T/deck/sub/panel.yaml"
(cd "$T/elsewhere" && "$CONING" check ../deck/sub/panel.yaml) >"$T/panel.log" 2>&1 &&
  ok || bad "appendage file beside the deck: $(tail -1 "$T/panel.log")"

# 4. --set of list-valued keys
"$CONING" check examples/aec/gyrostat_rigid.yaml \
  --set 'parameters.cone_axis=[1, 0, 0]' --set 'initial.w=[0.002, 0, "1 rad/s"]' \
  >"$T/list.log" 2>&1 && ok || bad "--set list: $(tail -1 "$T/list.log")"
grep -q '^  cone_axis *= \[1, 0, 0\]' "$T/list.log" && ok ||
  bad "--set list: $(grep cone_axis "$T/list.log")"
grep -q '^  w *= \[0.002, 0, 1\] rad/s' "$T/list.log" && ok ||
  bad "--set list with units: $(grep ' w ' "$T/list.log")"

# 5a. an install to a custom prefix runs without LD_LIBRARY_PATH
cmake --install "$BLD" --prefix "$T/inst" >/dev/null 2>&1 && ok || bad "install"
env -u LD_LIBRARY_PATH "$T/inst/bin/coning" version >"$T/inst.log" 2>&1 && ok ||
  bad "installed coning: $(cat "$T/inst.log")"
# 5b. an unknown flag is refused (usage, exit 64), not ignored (--json is
# known to models and analyses since issue 13, alone)
for cmd in "models aec_bearing --json" "models --yaml" "analyses --brief" \
           "analyses --json x" "version --json" "models aec_bearing gyrostat"; do
  # shellcheck disable=SC2086
  "$CONING" $cmd >"$T/flag.out" 2>"$T/flag.err"
  rc=$?
  [ $rc -eq 64 ] && ok || bad "coning $cmd: exit $rc, want 64"
  grep -q '^coning: ' "$T/flag.err" && ok || bad "coning $cmd: no message"
done

# 6. an appendage data file given as a deck says what it is
"$CONING" check examples/flexible/panel1.yaml >"$T/data.log" 2>&1
rc=$?
[ $rc -eq 2 ] && ok || bad "data file as a deck: exit $rc"
grep -q 'examples/flexible/panel1.yaml:9:9: format: this is appendage modal data (coning-appendage-1), not a run deck' \
  "$T/data.log" && ok || bad "data file as a deck: $(cat "$T/data.log")"

echo "cli_outside_defects: $passes passed, $fails failed"
[ $fails -eq 0 ]
