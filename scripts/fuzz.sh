#!/bin/sh
# Build the libFuzzer harnesses with clang and run each for a bounded time
# (seconds, default 60) from the corpus kept in tests/fuzz/corpus/. New
# inputs go to a scratch directory; a crash fails the run and leaves its
# reproducer in build-fuzz/.
set -eu
cd "$(dirname "$0")/.."
secs=${1:-60}
CC=clang cmake -S . -B build-fuzz -DCONING_FUZZ=ON -DCONING_WITH_MPI=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_deck fuzz_units fuzz_set \
  fuzz_journal
for f in deck units set journal; do
  scratch=$(mktemp -d)
  (cd build-fuzz/tests/fuzz && LSAN_OPTIONS=suppressions=$PWD/../../../tests/fuzz/lsan.supp ./fuzz_$f -max_total_time="$secs" -timeout=10 \
     -rss_limit_mb=2048 "$scratch" "../../../tests/fuzz/corpus/$f") 2>build-fuzz/fuzz_$f.log ||
    { tail -40 build-fuzz/fuzz_$f.log; exit 1; }
  tail -1 build-fuzz/fuzz_$f.log
  rm -rf "$scratch"
done
echo "fuzz: 4 passed, 0 failed"
