#!/usr/bin/env bash
# check_layers.sh must fail on what it is there to catch: a seeded upward include (exit 1, the
# line named), a source file outside every folder of the map (exit 2), and pass a clean tree.
#   seeded_violation_test.sh CHECK_LAYERS
set -u
check=${1:?usage: seeded_violation_test.sh CHECK_LAYERS}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
mkdir -p "$work"/{frontend,codegen,generated,runtime/numeric,runtime/planner,runtime/cli}
echo '#include "frontend/errors.hpp"' >"$work/runtime/numeric/interval.hpp"
echo '#include "runtime/numeric/interval.hpp"' >"$work/runtime/planner/plan.hpp"
echo '#include "runtime/planner/plan.hpp"' >"$work/runtime/cli/main.cpp"
"$check" "$work" >"$work/out" 2>&1
[ $? -eq 0 ] || { echo "FAIL: a clean tree was refused"; cat "$work/out"; failures=$((failures + 1)); }

echo '#include "runtime/cli/command.hpp"' >>"$work/runtime/numeric/interval.hpp"
"$check" "$work" >"$work/out" 2>&1
code=$?
[ $code -eq 1 ] || { echo "FAIL: an upward include gave exit $code, expected 1"; failures=$((failures + 1)); }
grep -q "upward: runtime/numeric/interval.hpp includes runtime/cli/command.hpp" "$work/out" ||
  { echo "FAIL: the upward include is not named"; cat "$work/out"; failures=$((failures + 1)); }

sed -i '$d' "$work/runtime/numeric/interval.hpp"
mkdir -p "$work/runtime/misc"
echo 'int x;' >"$work/runtime/misc/stray.cpp"
"$check" "$work" >"$work/out" 2>&1
code=$?
[ $code -eq 2 ] || { echo "FAIL: an unmapped folder gave exit $code, expected 2"; failures=$((failures + 1)); }
grep -q "unmapped: runtime/misc/stray.cpp" "$work/out" ||
  { echo "FAIL: the unmapped file is not named"; cat "$work/out"; failures=$((failures + 1)); }

echo "seeded layering checks: $failures failure(s)"
[ "$failures" -eq 0 ]
