#!/bin/sh
# Python package benchmark (issue 13): coning.run's in-process overhead per
# case, and a 100-case sweep from Python against the CLI's.
# Usage: bench/run_python.sh [build dir] [runs N] [repetitions R]
set -eu
cd "$(dirname "$0")/.."
B=${1:-build}
cmake --build "$B" --target python coning_cli >/dev/null
PYTHONPATH="$B/python" /usr/bin/python3 bench/python_bench.py "$B" "${2:-200}" \
  "${3:-3}"
