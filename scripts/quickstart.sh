#!/bin/sh
# One command on a fresh Debian machine: install what is missing, build
# (the library, the CLI and the Python package, build/python), and run the
# flagship AE-C example (seed 000, Table 1).
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)"
out=out/aec_table1
./build/coning run examples/aec/aec_table1.yaml --out "$out"
echo
echo "AE-C example outputs in $out/:"
ls -1 "$out" | sed 's/^/  /'
echo "(time series timeseries.csv, summary summary.json, plots *.png / *.svg)"
# the Python package (docs/python.md), built above for Debian's python3
if [ -d build/python/coning ]; then
  PYTHONPATH=build/python /usr/bin/python3 -c "import coning; \
r = coning.run('examples/aec/aec_table1.yaml', progress=False); \
print('Python: coning', coning.__version__, '-', r.model, r.status, \
'coning_rate_end =', r['coning_rate_end'], '1/s')"
  echo "(PYTHONPATH=build/python /usr/bin/python3, then import coning: docs/python.md)"
fi
