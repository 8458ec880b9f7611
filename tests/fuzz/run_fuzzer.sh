#!/usr/bin/env bash
# One bounded fuzzing run (the test fuzz.run.NAME): FUZZER from the seed corpus CORPUS (read
# only: what the run adds goes to WORK_DIR/corpus) with dictionary DICT for SECONDS, seed 1.
# Exits 0 when the run found nothing; otherwise prints the input that failed (kept in WORK_DIR)
# and how to minimise it into the corpus.
#   run_fuzzer.sh FUZZER CORPUS DICT SECONDS WORK_DIR
set -u
fuzzer=${1:?usage: run_fuzzer.sh FUZZER CORPUS DICT SECONDS WORK_DIR}
corpus=${2:?} dict=${3:?} seconds=${4:?} work=${5:?}
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"

# -timeout: an input that takes 10 s is a hang; -rss_limit_mb: 2 GB is an out-of-memory finding
# (the limits in docs/LIMITS.md keep every reader far below it). Leaks are findings as well, but
# for urdfdom's own on a cyclic URDF (tests/error/lsan.supp says why).
here=$(cd "$(dirname "$0")" && pwd)
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} \
LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/../error/lsan.supp:print_suppressions=0} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  "$fuzzer" -seed=1 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -dict="$dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
  "$work/corpus" "$corpus" >"$work/log" 2>&1
status=$?
grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::average_exec_per_sec)' "$work/log"
if [ "$status" -eq 0 ]; then
  echo "run_fuzzer: $(basename "$fuzzer"): nothing found in ${seconds} s"
  exit 0
fi
tail -n 60 "$work/log"
for a in "$work"/artifacts/*; do
  [ -e "$a" ] || continue
  echo "run_fuzzer: finding kept in $a; minimise it into the corpus with"
  echo "  $fuzzer -minimize_crash=1 -runs=100000 -exact_artifact_path=$corpus/NAME $a"
done
exit 1
