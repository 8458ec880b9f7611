#!/usr/bin/env bash
# Two `safeplan plan` processes planning the same new robot (no shipped kernels: both compile
# its kernels just in time) into one fresh kernel cache at once: both succeed with the same
# plan, the cache is left with whole entries only (no temporary files), and a third plan loads
# the kernels from it (issue 17).
#   concurrent_jit_test.sh SAFEPLAN PROBLEM
set -u
safeplan=$1 problem=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SAFEMOTION_CACHE=$work/cache SAFEMOTION_JIT_TIMING=1
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

"$safeplan" plan "$problem" -o "$work/a.json" >"$work/a.out" 2>"$work/a.err" &
first=$!
"$safeplan" plan "$problem" -o "$work/b.json" >"$work/b.out" 2>"$work/b.err" &
second=$!
wait "$first"
a=$?
wait "$second"
b=$?
[ "$a" -eq 0 ] || { fail "first plan exited $a"; cat "$work/a.err"; }
[ "$b" -eq 0 ] || { fail "second plan exited $b"; cat "$work/b.err"; }

# The plans agree but for the solver's timing and how the kernels were obtained (compiled by
# one, perhaps loaded from the other's entry by the other).
strip() {
  sed -E -e 's/"(seconds|cpu_seconds|compile_seconds|load_seconds)": [0-9.e+-]+/"\1": .../' \
    -e 's/"from_cache": (true|false)/"from_cache": .../' "$1"
}
if [ "$failures" -eq 0 ] && ! diff <(strip "$work/a.json") <(strip "$work/b.json") >"$work/diff"; then
  fail "the two plans differ:"
  head -n 40 "$work/diff"
fi

entries=$(find "$work/cache" -name '*.kernels' | wc -l)
leftovers=$(find "$work/cache" -type f ! -name '*.kernels' | wc -l)
[ "$entries" -ge 1 ] || fail "no cache entry was written"
[ "$leftovers" -eq 0 ] || fail "temporary files left in the cache: $(find "$work/cache" -type f ! -name '*.kernels')"

"$safeplan" plan "$problem" -o "$work/c.json" >"$work/c.out" 2>"$work/c.err" ||
  fail "the third plan failed: $(cat "$work/c.err")"
grep -q "loaded from cache" "$work/c.err" || { fail "the third plan did not load the cache"; cat "$work/c.err"; }
grep -q "compiling" "$work/c.err" && fail "the third plan compiled again"

[ "$failures" -eq 0 ] || exit 1
echo "concurrent plans: both succeeded, the same plan, one cache"
