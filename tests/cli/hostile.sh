#!/bin/sh
# tests/cli/hostile.sh CONING SRC BUILD -- the hostile-input table
# (tests/hostile/TABLE, issue 16): every row's exit status and message; for
# a `run`, an output directory holding an earlier run that exit 2 (and 64)
# must leave byte-identical.
set -u
CONING=$1
SRC=$2
BUILD=$3
W="$BUILD/cli_hostile"
rm -rf "$W"
mkdir -p "$W"
H="$SRC/tests/hostile"
EX="$SRC/examples"
nfail=0
npass=0
fail() {
  echo "hostile: FAIL: $*"
  nfail=$((nfail + 1))
}

# generated inputs: 100 000 levels of flow nesting (200 KB); 65 MiB (sparse,
# all NUL) past the deck size limit; a 100 000-character value
awk 'BEGIN { s = "model: "; for (i = 0; i < 100000; i++) s = s "["; \
  for (i = 0; i < 100000; i++) s = s "]"; print s }' >"$W/deep.yaml"
truncate -s 65M "$W/big.yaml"
LONG=$(awk 'BEGIN { s = "x"; while (length(s) < 100000) s = s s; \
  print substr(s, 1, 100000) }')

# a finished earlier run, copied into every run row's --out
"$CONING" run "$EX/aec/gyrostat_rigid.yaml" --out "$W/earlier" --quiet \
  --set run.t_end="6 s" >"$W/earlier.log" 2>&1 ||
  { echo "hostile: FAIL: the earlier run: $(cat "$W/earlier.log")"; exit 1; }

# every file (hidden ones too) with its size, mode and content hash
snapshot() {
  (cd "$1" && find . | LC_ALL=C sort | while read -r f; do
    if [ -f "$f" ]; then
      printf '%s %s %s\n' "$f" "$(stat -c '%s %a' "$f")" \
        "$(sha256sum <"$f" | cut -c1-64)"
    else
      printf '%s %s\n' "$f" "$(stat -c '%F %a' "$f")"
    fi
  done)
}

TAB=$(printf '\t')
while IFS="$TAB" read -r name want msg cmd; do
  case "$name" in '' | '#'*) continue ;; esac
  out="$W/out_$name"
  rm -rf "$out"
  set -f
  eval "set -- $cmd"
  set +f
  verb=$1
  if [ "$verb" = run ]; then
    cp -a "$W/earlier" "$out"
    snapshot "$out" >"$W/$name.before"
    set -- "$@" --out "$out"
  fi
  timeout 20 "$CONING" "$@" >"$W/$name.out" 2>"$W/$name.err" </dev/null
  rc=$?
  if [ "$rc" -ne "$want" ]; then
    fail "$name: exit $rc, want $want: $(head -c 400 "$W/$name.err")"
    continue
  fi
  where="$W/$name.err"
  [ "$want" -eq 0 ] && where="$W/$name.out"
  if ! grep -qF -- "$msg" "$where"; then
    fail "$name: message: $(head -c 400 "$W/$name.err")"
    continue
  fi
  # a message quotes, it does not echo: the longest line stays short
  len=$(awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }' \
    "$W/$name.err")
  if [ "$len" -gt 1000 ]; then
    fail "$name: a message line of $len characters"
    continue
  fi
  if [ "$verb" = run ] && { [ "$want" -eq 2 ] || [ "$want" -eq 64 ]; }; then
    snapshot "$out" >"$W/$name.after"
    if ! cmp -s "$W/$name.before" "$W/$name.after"; then
      fail "$name: exit $want changed the output directory: $(diff \
        "$W/$name.before" "$W/$name.after" | head -5)"
      continue
    fi
  fi
  npass=$((npass + 1))
done <"$H/TABLE"
echo "hostile: $npass passed, $nfail failed"
[ "$nfail" -eq 0 ]
