#!/usr/bin/env bash
# Hostile names must not reach the emitted code (codegen/text_escape.hpp).
#
#   check_hostile_names.sh SAFEGEN SOURCE_DIR WORK_DIR CXX [CLANGXX]
#
# tests/golden/hostile_names.urdf is pendulum2 with every name built to break out of a comment:
# newlines followed by #error, trailing backslashes, */, ??/, control bytes, invalid UTF-8. It is
# copied to a file name with a newline, a backslash and an invalid byte, and safegen generates
# kernels `hostile` from it (root and tip links, and in a second run a --lock, named on the
# command line, so they reach the banner) and kernels `plain` from pendulum2.urdf. Then:
#   - every emitted C++ file is printable ASCII, and compiles with -Wall -Wextra -Werror
#     -pedantic -trigraphs (trigraphs on, so a ??/ left at a line end would splice) under CXX
#     and CLANGXX;
#   - manifest.json is valid JSON;
#   - hostile and plain kernels give the same bits at the same inputs (hostile_names_check.cpp);
#   - safegen info, info --json and eval exit 0, print printable text or valid JSON, and eval's
#     numbers equal plain's.
# Exit status: 0 when all hold, 1 otherwise.
set -u

[[ $# -ge 4 ]] || { echo "usage: $0 SAFEGEN SOURCE_DIR WORK_DIR CXX [CLANGXX]" >&2; exit 2; }
SAFEGEN=$1 SRC=$2 WORK=$3 CXX=$4 CLANGXX=${5:-}
[[ -n $WORK && $WORK != / ]] || { echo "hostile_names: refusing to clear '$WORK'" >&2; exit 2; }
rm -rf -- "$WORK" && mkdir -p -- "$WORK" || exit 2

failures=0
fail() {
  echo "hostile_names: FAIL: $*"
  failures=$((failures + 1))
}

URDF="$WORK/"$'hostile\nnames \\ \xff.urdf'
cp -- "$SRC/tests/golden/hostile_names.urdf" "$URDF" || exit 2
PLAIN="$SRC/models/test/pendulum2.urdf"
ROOT=$'base\n#error root link \\'
TIP='tip ??/'
ELBOW=$'elbow \x01\x1b[31m \xff\xfe \\'

# printable FILE...: every byte is printable ASCII or a newline.
printable() {
  local f
  for f in "$@"; do
    if LC_ALL=C grep -qaP '[^\x0a\x20-\x7e]' -- "$f"; then
      fail "$(basename -- "$f") holds bytes outside printable ASCII:"
      LC_ALL=C grep -naP '[^\x0a\x20-\x7e]' -- "$f" | head -3 | cat -v
    fi
  done
}

# run LOG CMD...: runs CMD with stdout to LOG; fails on any exit status but 0.
run() {
  local log=$1
  shift
  "$@" >"$log" 2>"$log.err"
  local rc=$?
  if [[ $rc -ne 0 ]]; then
    fail "exit $rc from ${*:1:2}"
    cat -v -- "$log.err" | head -5
    return 1
  fi
}

for config in free locked; do
  locks_h=() locks_p=()
  if [[ $config == locked ]]; then
    locks_h=(--lock "$ELBOW=0.25")
    locks_p=(--lock elbow=0.25)
  fi
  dir="$WORK/$config"
  run "$dir.gen_h" "$SAFEGEN" generate "$URDF" --root "$ROOT" --tip "$TIP" "${locks_h[@]}" \
    --name hostile -o "$dir/hostile" || continue
  run "$dir.gen_p" "$SAFEGEN" generate "$PLAIN" --root base --tip tip "${locks_p[@]}" \
    --name plain -o "$dir/plain" || continue
  jq -e . "$dir/hostile/manifest.json" >/dev/null || fail "$config: manifest.json is not valid JSON"
  printable "$dir"/hostile/*.cpp "$dir"/hostile/*.h
  for compiler in "$CXX" $CLANGXX; do
    for f in "$dir"/hostile/*.cpp; do
      "$compiler" -std=c++17 -trigraphs -fsyntax-only -Wall -Wextra -Werror -pedantic \
        -I"$SRC" -I"$dir/hostile" "$f" 2>"$dir.compile.err" ||
        { fail "$config: $(basename -- "$f") does not compile with $compiler:"; head -5 "$dir.compile.err"; }
    done
  done
  if "$CXX" -std=c++17 -O1 -ffp-contract=off -I"$SRC" -I"$dir/hostile" -I"$dir/plain" \
    "$SRC/tests/golden/hostile_names_check.cpp" "$dir"/hostile/*.cpp "$dir"/plain/*.cpp \
    -o "$dir/check" 2>"$dir.build.err"; then
    "$dir/check" || fail "$config: the hostile kernels compute other values than the plain ones"
  else
    fail "$config: the value check does not build:"
    head -5 "$dir.build.err"
  fi
done

if run "$WORK/info.txt" "$SAFEGEN" info "$URDF" --root "$ROOT" --tip "$TIP"; then
  printable "$WORK/info.txt"
fi
if run "$WORK/info.json" "$SAFEGEN" info --json "$URDF" --root "$ROOT" --tip "$TIP"; then
  jq -e . "$WORK/info.json" >/dev/null || fail "info --json is not valid JSON"
fi
state=(--q 0.3,-0.7 --qd 1.1,0.4 --qdd -2,3)
if run "$WORK/eval_h.json" "$SAFEGEN" eval "$URDF" --root "$ROOT" --tip "$TIP" "${state[@]}" &&
  run "$WORK/eval_p.json" "$SAFEGEN" eval "$PLAIN" --root base --tip tip "${state[@]}"; then
  if ! jq -e . "$WORK/eval_h.json" >/dev/null; then
    fail "eval is not valid JSON"
  elif [[ $(jq -S 'del(.joints)' "$WORK/eval_h.json") != "$(jq -S 'del(.joints)' "$WORK/eval_p.json")" ]]; then
    fail "eval gives other numbers for the hostile names than for the plain ones"
  fi
fi

if [[ $failures -ne 0 ]]; then
  echo "hostile_names: $failures failure(s); files in $WORK"
  exit 1
fi
echo "hostile_names: ok"
