#!/bin/sh
# tests/cli/valgrind_plot.sh CONING SRC BUILD -- a run that draws plots
# (PLplot, cairo, pango) under valgrind memcheck: no memory error and no
# definite leak but fontconfig's process-lifetime caches, suppressed with
# their reason in tests/valgrind/fontconfig.supp (issue 16 item 13).
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_valgrind_plot"
if ! command -v valgrind >/dev/null 2>&1; then
  echo "valgrind_plot: SKIP: valgrind not found"
  exit 0
fi
if ldd "$CONING" 2>/dev/null | grep -q 'libasan'; then
  echo "valgrind_plot: SKIP: an AddressSanitizer build (scripts/sanitize.sh)"
  exit 0
fi
rm -rf "$W"
mkdir -p "$W"
valgrind --leak-check=full --errors-for-leak-kinds=definite \
  --error-exitcode=9 --suppressions="$SRC/tests/valgrind/fontconfig.supp" \
  "$CONING" run "$SRC/examples/aec/gyrostat_rigid.yaml" --out "$W/out" \
  --quiet --set run.t_end="6 s" >"$W/vg.log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then
  echo "valgrind_plot: FAIL: exit $rc"
  grep -E 'definitely lost|Invalid|uninitialised|ERROR SUMMARY' "$W/vg.log" |
    head -20
  exit 1
fi
ls "$W/out"/*.png >/dev/null 2>&1 || { echo "valgrind_plot: FAIL: no plot"; exit 1; }
echo "valgrind_plot: ok ($(grep -o 'suppressed: [0-9,]* bytes' "$W/vg.log" |
  head -1) of fontconfig's caches)"
exit 0
