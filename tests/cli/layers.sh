#!/bin/sh
# tests/cli/layers.sh -- the library's layers only point down.
#
#   src/core      0  deck, units, errors, the model contract's helpers,
#                    integrator, output, plots, linear algebra, the
#                    case-parallel map
#   src/models    1  the models (a folder per family) and their registry
#   src/analysis  2  the analyses and the libraries they share
#   src/run       3  case resolution, the analysis registry, the sweep
#
# Every coning_* symbol an object file of layer L uses must be defined in
# layer L or below (nm on the library's object files, listed by CMake in
# BUILDDIR/coning_objects.txt), and no source file
# of layer L may include a private header of a higher layer. Usage:
# sh tests/cli/layers.sh CLI SRCDIR BUILDDIR (CLI unused).
set -eu
src=${2:?source dir}
build=${3:?build dir}
list=$build/coning_objects.txt # written by CMake (file(GENERATE))
[ -f "$list" ] || {
  echo "layers: no object list $list" >&2
  exit 1
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT


# One nm over every object: "OBJ: [ADDR] TYPE SYMBOL" lines; the object's
# path below src/ names its layer.
# shellcheck disable=SC2046 # one word per object path
nm -A -g $(cat "$list") >"$tmp/nm"
awk -v def="$tmp/def" -v use="$tmp/use" -v bad="$tmp/bad" '
  BEGIN { r["core"] = 0; r["models"] = 1; r["analysis"] = 2; r["run"] = 3 }
  { f = $1; sub(/\.o:.*/, ".o", f); sub(/.*\/src\//, "", f); split(f, p, "/")
    if (!(p[1] in r)) { print f > bad; next }
    sym = $NF; typ = $(NF - 1)
    if (sym !~ /^coning_/) next
    if (typ == "U") print sym, r[p[1]], f > use
    else print sym, r[p[1]], f > def
    seen[f] = 1 }
  END { n = 0; for (k in seen) n++; print n > (def ".n") }' "$tmp/nm"
: >>"$tmp/def"
: >>"$tmp/use"
[ ! -s "$tmp/bad" ] || {
  echo "layers: in no layer: $(sort -u "$tmp/bad" | tr '\n' ' ')" >&2
  exit 1
}
nobj=$(cat "$tmp/def.n")
[ "$nobj" -gt 0 ] || {
  echo "layers: no object files in $list" >&2
  exit 1
}

# A symbol defined twice would make the check ambiguous (and the link).
dups=$(awk '{ print $1 }' "$tmp/def" | sort | uniq -d)
[ -z "$dups" ] || {
  echo "layers: defined more than once: $dups" >&2
  exit 1
}

fail=0
awk 'NR == FNR { lay[$1] = $2; at[$1] = $3; next }
     ($1 in lay) && lay[$1] > $2 {
       printf "layers: %s (layer %d) uses %s from %s (layer %d)\n",
              $3, $2, $1, at[$1], lay[$1]; bad = 1 }
     END { exit bad }' "$tmp/def" "$tmp/use" || fail=1

# Private headers: src/<layer>/... included from a lower layer.
grep -rnE '^#include "(core|models|analysis|run)/' "$src/src/core" \
  "$src/src/models" "$src/src/analysis" >"$tmp/inc" || true
awk -v src="$src/src/" '
  BEGIN { r["core"] = 0; r["models"] = 1; r["analysis"] = 2; r["run"] = 3 }
  { f = substr($0, length(src) + 1); split(f, p, "/"); from = p[1]
    h = $0; sub(/.*#include "/, "", h); split(h, q, "/"); to = q[1]
    if (r[to] > r[from]) {
      sub(/:.*/, "", f)
      printf "layers: src/%s includes a private header of src/%s\n", f, to
      bad = 1 } }
  END { exit bad }' "$tmp/inc" >&2 || fail=1

nsym=$(wc -l <"$tmp/use")
echo "layers: $nobj objects, $nsym uses of coning_* symbols checked"
exit $fail
