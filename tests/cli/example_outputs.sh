#!/bin/sh
# Every example deck's outputs describe themselves (issue 14): each deck
# with a top-level `model:` is run with --netcdf, then
#   tests/cli/lib/outputs_check.py: every CSV has its columns.json (every
#     column named, with unit, SI factor and meaning), units agree with
#     summary.json, summary.json is strict JSON with NaN/inf as strings,
#     every .nc read back through the netCDF C API (build/nc_csv) and
#     xarray equals its CSV;
#   tests/cli/lib/report_check.py: every report.html renders in one
#     headless Chromium (DevTools protocol) without console errors or
#     network requests, with its results table, every plot drawn, a
#     sweep's cases, and a screenshot.
# Run time: about 90 s for the runs (sweep_mc, cone_sweep, escape are most
# of it), 10 s for the checks, 15 s for the browser (2-core CI machine).
# Args: coning binary, source dir, build dir.
set -u
CONING=$1 SRC=$2 BLD=$3
PY=/usr/bin/python3
T=$BLD/cli_example_outputs
rm -rf "$T" && mkdir -p "$T/out"
cd "$SRC"
fail=0
for f in $(find examples -name '*.yaml' | LC_ALL=C sort); do
  grep -q '^model:' "$f" || continue
  stem=$(echo "$f" | sed 's|^examples/||; s|\.yaml$||; s|/|__|g')
  "$CONING" run "$f" --out "$T/out/$stem" --netcdf --quiet >"$T/$stem.log" 2>&1
  rc=$?
  # exit 3 keeps what was computed (a numerical stop is an example's
  # point in a few decks); anything else is a failure here
  if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then
    echo "FAIL $f: exit $rc"; cat "$T/$stem.log"; fail=1
  fi
done
# tests/cli/lib/undescribed_columns.txt: the analysis tables whose columns
# have no meaning yet (to be described; the list may only shrink)
$PY tests/cli/lib/outputs_check.py "$BLD/nc_csv" --root "$T/out" \
  --known tests/cli/lib/undescribed_columns.txt || fail=1
if command -v chromium >/dev/null 2>&1; then
  $PY tests/cli/lib/report_check.py --root "$T/out" --shots "$T/shots" \
    >"$T/report_check.log" 2>&1 || { cat "$T/report_check.log"; fail=1; }
  tail -1 "$T/report_check.log"
else
  echo "FAIL: chromium not installed (scripts/install-deps.sh)"; fail=1
fi
[ $fail -eq 0 ] && echo "example_outputs: ok"
exit $fail
