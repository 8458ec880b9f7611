#!/usr/bin/env bash
# Output files are never written through a symbolic link planted in the output directory
# (issue 17): at the output's own name the link is replaced by the file, at a temporary name
# (the fixed names older versions used: .NAME.tmp beside safegen's files) it is never opened;
# whatever a link points to keeps its content. Covers safegen generate -o, safeplan plan's
# failed-plan file and multistart's summary files (the results file, appended in place, refuses a
# link: tests/multistart/test_results_file.cpp).
#   output_safety_test.sh SAFEGEN SAFEPLAN SOURCE_DIR
set -u
safegen=$1 safeplan=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
victim=$work/victim.txt
echo precious >"$victim"

# expect_replaced FILE: FILE is a regular file now (the planted link replaced), the victim intact.
expect_replaced() {
  [ -L "$1" ] && fail "$1 is still a symbolic link"
  [ -f "$1" ] || fail "$1 was not written"
  [ "$(cat "$victim")" = precious ] || fail "the victim was written through $1"
}

out=$work/kernels
mkdir -p "$out"
ln -s "$victim" "$out/pend.h"
ln -s "$victim" "$out/.pend_values.cpp.tmp"
"$safegen" generate "$src/models/test/pendulum2.urdf" --root base --tip tip --name pend -o "$out" \
  2>"$work/err" || fail "safegen generate: $(cat "$work/err")"
expect_replaced "$out/pend.h"
expect_replaced "$out/pend_values.cpp"

# A plan the solver cannot finish in one iteration: its last point goes to OUT.failed.json.
sed -e "s|urdf: hoap3.urdf|urdf: $src/models/hoap3/hoap3.urdf|" \
  -e 's|max_iterations: [0-9]*|max_iterations: 1|' -e 's|restarts: [0-9]*|restarts: 0|' \
  "$src/models/hoap3/step5cm.yaml" >"$work/step.yaml"
ln -s "$victim" "$work/plan.failed.json"
ln -s "$victim" "$work/plan.json"
"$safeplan" plan "$work/step.yaml" -o "$work/plan.json" >/dev/null 2>"$work/err"
status=$?
[ "$status" -eq 1 ] || fail "safeplan plan exited $status, expected 1: $(cat "$work/err")"
expect_replaced "$work/plan.failed.json"

# multistart --summary-only writes NAME.summary.md and .json beside the results.
{
  printf '# safemotion-multistart/1 {"method":"safe","cost":"time"}\n'
  printf 'seed,method,cost_function,status,converged,cost,iterations,solve_seconds,run_seconds,certified,worst_violation,worst_constraint\n'
  printf '1,safe,time,solved,1,0.5,10,1,1.2,1,-0.01,q_max[j]\n'
} >"$work/r.csv"
ln -s "$victim" "$work/r.summary.md"
ln -s "$victim" "$work/r.summary.json"
"$safeplan" multistart --summary-only -o "$work/r.csv" >/dev/null 2>"$work/err" ||
  fail "multistart --summary-only: $(cat "$work/err")"
expect_replaced "$work/r.summary.md"
expect_replaced "$work/r.summary.json"

[ "$failures" -eq 0 ] || exit 1
echo "output safety: no file was written through a planted link"
