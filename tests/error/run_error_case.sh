#!/usr/bin/env bash
# Runs one line of a case table against a tool and checks the outcome: cases.txt against safegen,
# safeplan_cases.txt against safeplan (SAFEGEN below is whichever tool the table is for).
#
#   run_error_case.sh SAFEGEN CASES_TXT CASES_DIR NAME   run case NAME
#   run_error_case.sh --check-table CASES_TXT CASES_DIR  check the table itself
#
# A case fails when the tool dies by a signal, times out, exits with another code than expected,
# prints a sanitizer or std::terminate report, or (exit 2) leaves stderr empty or without one of
# the substrings, or (exit 0) leaves one of the substrings out of stdout. Matching ignores case.
# A substring that names a file (ends in .urdf or .json, or holds a '/') is looked for in the
# whole stream; any other substring in the stream with the input file names (.urdf and .json
# arguments) taken out, so that "mass" is not found merely because the message quotes
# negative_mass.urdf.
set -u

TIMEOUT_SECONDS=30

trim() {
  local s=$1
  s=${s#"${s%%[![:space:]]*}"}
  s=${s%"${s##*[![:space:]]}"}
  printf '%s' "$s"
}

# parse_line LINE: sets NAME, ARGS, EXPECTED and SUBSTRINGS (an array); returns 1 if malformed.
parse_line() {
  local line=$1 rest
  [[ $line == *'|'*'|'*'|'* ]] || return 1
  NAME=$(trim "${line%%|*}"); rest=${line#*|}
  ARGS=$(trim "${rest%%|*}"); rest=${rest#*|}
  EXPECTED=$(trim "${rest%%|*}"); rest=${rest#*|}
  [[ $rest == *'|'* ]] && return 1
  SUBSTRINGS=()
  local piece
  IFS=';' read -ra pieces <<<"$rest"
  for piece in "${pieces[@]}"; do
    piece=$(trim "$piece")
    [[ -n $piece ]] && SUBSTRINGS+=("$piece")
  done
  [[ $NAME =~ ^[A-Za-z0-9_]+$ && ($EXPECTED == 0 || $EXPECTED == 2) ]] || return 1
  return 0
}

# expand_args CASES_DIR: sets ARGV from ARGS, split on whitespace, @CASES@ replaced in each word.
# Leading words NAME=VALUE (NAME in capitals) go to ENVS instead: the tool's environment.
expand_args() {
  local word
  ARGV=() ENVS=()
  read -ra words <<<"$ARGS"
  for word in "${words[@]}"; do
    if [[ ${#ARGV[@]} -eq 0 && $word =~ ^[A-Z_][A-Z0-9_]*= ]]; then
      ENVS+=("${word//@CASES@/$1}")
    else
      ARGV+=("${word//@CASES@/$1}")
    fi
  done
}

table_lines() {
  grep -v -E '^[[:space:]]*(#|$)' "$1"
}

check_table() {
  local cases_txt=$1 cases_dir=$2 bad=0 line word
  declare -A seen=()
  while IFS= read -r line; do
    if ! parse_line "$line"; then
      echo "malformed line: $line"; bad=1; continue
    fi
    if [[ -n ${seen[$NAME]:-} ]]; then echo "duplicate case name: $NAME"; bad=1; fi
    seen[$NAME]=1
    if [[ $EXPECTED == 2 && ${#SUBSTRINGS[@]} -eq 0 ]]; then
      echo "$NAME: an error case needs at least one substring"; bad=1
    fi
    expand_args "$cases_dir"
    for word in "${ARGV[@]}"; do
      [[ $word == *.urdf || $word == *.json ]] || continue
      if [[ $(basename "$word") == does_not_exist* ]]; then
        [[ -e $word ]] && { echo "$NAME: $word must not exist"; bad=1; }
      else
        [[ -f $word ]] || { echo "$NAME: $word does not exist (typo in cases.txt?)"; bad=1; }
      fi
    done
  done < <(table_lines "$cases_txt")
  echo "${#seen[@]} cases checked"
  return $bad
}

if [[ ${1:-} == --check-table ]]; then
  [[ $# -eq 3 ]] || { echo "usage: $0 --check-table CASES_TXT CASES_DIR" >&2; exit 2; }
  check_table "$2" "$3"
  exit $?
fi

[[ $# -eq 4 ]] || { echo "usage: $0 SAFEGEN CASES_TXT CASES_DIR NAME" >&2; exit 2; }
SAFEGEN=$1 CASES_TXT=$2 CASES_DIR=$3 WANTED=$4
CASES_DIR=$(cd "$CASES_DIR" && pwd) || { echo "FAIL: no cases directory $3"; exit 1; }
[[ $SAFEGEN == /* ]] || SAFEGEN=$PWD/$SAFEGEN

found=""
while IFS= read -r line; do
  if parse_line "$line" && [[ $NAME == "$WANTED" ]]; then found=$line; break; fi
done < <(table_lines "$CASES_TXT")
if [[ -z $found ]]; then
  echo "FAIL: no well-formed case '$WANTED' in $CASES_TXT"
  exit 1
fi
parse_line "$found"
expand_args "$CASES_DIR"
[[ -x $SAFEGEN ]] || { echo "FAIL: tool not found or not executable: $SAFEGEN"; exit 1; }

# Only matters under SAFEMOTION_SANITIZE: urdfdom leaks the link graph of a cyclic URDF.
export LSAN_OPTIONS="suppressions=$(dirname "$(readlink -f "$0")")/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The working directory is empty and scratch, so a command that writes files cannot dirty the tree;
# so is the kernel cache of a tool that compiles kernels just in time (docs/JIT.md).
export SAFEMOTION_CACHE=$work/kernel-cache
(cd "$work" && exec env "${ENVS[@]}" timeout --kill-after=5 "$TIMEOUT_SECONDS" "$SAFEGEN" \
   "${ARGV[@]}" </dev/null >"$work/stdout" 2>"$work/stderr")
rc=$?
out=$(cat "$work/stdout")
err=$(cat "$work/stderr")

failures=()
if [[ $rc -eq 124 ]]; then
  failures+=("timed out after ${TIMEOUT_SECONDS}s (an infinite loop on this input?)")
elif [[ $rc -gt 128 ]]; then
  failures+=("killed by signal $((rc - 128)) ($(kill -l $((rc - 128)) 2>/dev/null || echo '?'))")
elif [[ $rc -ne $EXPECTED ]]; then
  failures+=("exit code $rc, expected $EXPECTED")
fi
for marker in 'AddressSanitizer' 'LeakSanitizer' 'UndefinedBehaviorSanitizer' 'runtime error:' \
              'terminate called' 'Assertion' 'Segmentation fault' 'core dumped'; do
  [[ $err == *"$marker"* ]] && failures+=("stderr contains '$marker'")
done
if [[ $EXPECTED == 2 ]]; then
  [[ -n ${err//[[:space:]]/} ]] || failures+=("stderr is empty; a user error must say what is wrong")
  haystack=${err,,} stream=stderr
else
  haystack=${out,,} stream=stdout
fi
scrubbed=$haystack
for word in "${ARGV[@]}"; do
  [[ $word == *.urdf || $word == *.json ]] || continue
  base=$(basename "$word")
  scrubbed=${scrubbed//"${base,,}"/}
done
for s in "${SUBSTRINGS[@]}"; do
  if [[ $s == *.urdf || $s == *.json || $s == */* ]]; then
    [[ $haystack == *"${s,,}"* ]] || failures+=("$stream lacks '$s'")
  else
    [[ $scrubbed == *"${s,,}"* ]] || failures+=("$stream lacks '$s' (outside the file name)")
  fi
done

printf 'case:     %s\ncommand: ' "$NAME"
[[ ${#ENVS[@]} -gt 0 ]] && printf ' %q' "${ENVS[@]}"
printf ' %s' "$SAFEGEN"
printf ' %q' "${ARGV[@]}"
printf '\nexit:     %s (expected %s)\n' "$rc" "$EXPECTED"
if [[ ${#failures[@]} -eq 0 ]]; then
  printf -- '--- stderr ---\n%s\nPASS\n' "$err"
  exit 0
fi
for f in "${failures[@]}"; do echo "FAIL: $f"; done
printf -- '--- stderr (%d bytes) ---\n%s\n' "${#err}" "$err"
printf -- '--- stdout (first 40 lines) ---\n%s\n' "$(head -n 40 <<<"$out")"
exit 1
