#!/bin/sh
# Every example deck, run to its end, gives the summary values of the golden
# record tests/golden/summaries.tsv: the guard that a refactoring changes no
# result (issue 9). Every examples/**/*.yaml with a top-level `model:` key
# is a run deck and is run; appendage data files (`format:`) are not decks.
# Nothing is skipped: a deck that is added without regenerating the record
# fails as "not in the golden record".
#
# What is compared and what is left out (wall-clock times, the version, the
# deck path): tests/cli/lib/golden.py. Run time: about 70 s on the 2-core
# CI machine, most of it sweep_mc, cone_sweep and escape (see README).
#
#   sh tests/cli/golden_summaries.sh build/coning . build           # check
#   sh tests/cli/golden_summaries.sh build/coning . build --update  # regenerate
#   CONING_GOLDEN_MODE=rel:1e-9 sh tests/cli/golden_summaries.sh ...  # tolerant
#
# The mode is exact by default (text equality to the last printed digit);
# rel:TOL is for a change meant to move the numbers (a new integrator):
# then regenerate with --update and say so in the commit.
#
# Exact holds for the build and machine the record was made on, which its
# header names (compiler, build type, sanitizers, CPU): the flexible
# models' eigen-analyses go through OpenBLAS/LAPACK, whose kernels depend
# on the CPU and on the alignment of the data, and their last digits move
# (up to 2e-10 relative, in near-degenerate modes' energy shares) under
# clang, the ASan build or another CPU. Where the signature differs and no
# mode is set, the comparison says so and uses rel:1e-8 (CSV digests not
# compared); regenerate on the machine that runs the suite for exactness.
# Args: coning binary, source dir, build dir [, --update].
set -u
CONING=$1 SRC=$2 BLD=$3 UPDATE=${4:-}
MODE=${CONING_GOLDEN_MODE:-}
PY=/usr/bin/python3
T=$BLD/cli_golden
GOLDEN=tests/golden/summaries.tsv
rm -rf "$T" && mkdir -p "$T/out"
# what the exact record depends on (see above)
signature() {
  cc=$(sed -n 's/^set(CMAKE_C_COMPILER_ID "\(.*\)")$/\1/p' \
    "$BLD"/CMakeFiles/*/CMakeCCompiler.cmake 2>/dev/null | head -1)
  bt=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BLD/CMakeCache.txt" 2>/dev/null)
  san=$(sed -n 's/^CONING_SANITIZE:[A-Z]*=//p' "$BLD/CMakeCache.txt" 2>/dev/null)
  cpu=$(sed -n 's/^model name[^:]*: *//p' /proc/cpuinfo 2>/dev/null | head -1)
  echo "${cc:-?} ${bt:-?} sanitize=${san:-?} cpu=${cpu:-?}"
}
SIG=$(signature)
cd "$SRC"

for f in $(find examples -name '*.yaml' | LC_ALL=C sort); do
  grep -q '^model:' "$f" || continue
  stem=$(echo "$f" | sed 's|^examples/||; s|\.yaml$||; s|/|__|g')
  "$CONING" run "$f" --out "$T/out/$stem" --quiet >"$T/out/$stem.log" 2>&1
  echo $? >"$T/out/$stem.rc"
done
$PY tests/cli/lib/golden.py flatten "$T/out" >"$T/now.tsv" || exit 1
if [ "$UPDATE" = "--update" ]; then
  {
    echo "# Golden summaries of every example deck: regenerate with"
    echo "#   sh tests/cli/golden_summaries.sh build/coning . build --update"
    echo "# (columns: example, JSON path, value as printed; see golden.py)"
    echo "# build: $SIG"
    cat "$T/now.tsv"
  } >"$GOLDEN"
  echo "golden record written: $GOLDEN ($(grep -vc '^#' "$GOLDEN") leaves)"
  exit 0
fi
if [ -z "$MODE" ]; then
  REC=$(sed -n 's/^# build: //p' "$GOLDEN")
  if [ "$REC" = "$SIG" ]; then
    MODE=exact
  else
    MODE=rel:1e-8
    echo "golden: this build ($SIG) is not the record's ($REC):" \
      "comparing within rel 1e-8, CSV digests not compared"
  fi
fi
$PY tests/cli/lib/golden.py compare "$GOLDEN" "$T/now.tsv" "$MODE"
