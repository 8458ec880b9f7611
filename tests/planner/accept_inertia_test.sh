#!/usr/bin/env bash
# Impossible inertias end to end (frontend/inertia_check.hpp) on tests/data/gripper_arm.urdf, whose
# gripper breaks the triangle inequality by 3 %:
#   - safegen, the gripper off the chain: a warning on stderr naming the file, the link and the
#     principal moments;
#   - safeplan plan tests/data/gripper_arm_reach.yaml (the gripper on the chain): exit 2 without
#     an acceptance; with --accept-inertia gripper certified, the acceptance written into the
#     trajectory's model block, and verify rebuilds the same model and says what it accepted,
#     but without --problem the file's own acceptance is a loosening (exit 1);
#   - the same with model.accept_inertia in the problem file;
#   - the acceptance taken out of the trajectory file, or a trusted problem file without it:
#     verify refuses (exit 2), never checking against another model silently.
#   accept_inertia_test.sh SAFEGEN SAFEPLAN SOURCE_DIR
set -u
safegen=$1
safeplan=$2
src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SAFEMOTION_CACHE="$work/cache"  # never the user's cache
status=0
urdf=$src/tests/data/gripper_arm.urdf
problem=$src/tests/data/gripper_arm_reach.yaml

fail() {
  echo "FAIL: $*"
  status=1
}

# has FILE TEXT...: every TEXT is in FILE (fixed strings).
has() {
  local file=$1
  shift
  for text in "$@"; do
    grep -qF -- "$text" "$file" || { fail "$(basename "$file") lacks '$text'"; cat "$file"; }
  done
}

# accepted_in TRAJ: the trajectory's model block lists the gripper in accept_inertia.
accepted_in() {
  grep -A1 '"accept_inertia": \[' "$1" | grep -qF '"gripper"' ||
    fail "$(basename "$1"): model.accept_inertia does not list the gripper"
}

"$safegen" info "$urdf" --root base --tip tip >"$work/out" 2>"$work/err" ||
  fail "safegen info, the gripper off the chain: exit $?"
has "$work/err" "safegen: warning: $urdf: link 'gripper' <inertial>: principal moments 0.0001, 0.0001, 0.000206" \
  "by 3%" "off the chain: lumped as given into the chain body of link 'lower'"

"$safeplan" plan "$problem" -o "$work/refused.json" >"$work/out" 2>"$work/err"
code=$?
[ "$code" -eq 2 ] || fail "plan without an acceptance: exit $code, expected 2"
has "$work/err" "link 'gripper' <inertial>" "model.accept_inertia: [gripper]" "--accept-inertia gripper"
[ -e "$work/refused.json" ] && fail "plan without an acceptance wrote a file"

if ! "$safeplan" plan "$problem" --accept-inertia gripper -o "$work/flag.json" >"$work/out" 2>"$work/err"; then
  fail "plan --accept-inertia gripper did not plan"; cat "$work/out" "$work/err"
else
  has "$work/out" "certified   yes"
  has "$work/err" "safeplan: warning:" "link 'gripper' <inertial>" "used as given"
  accepted_in "$work/flag.json"
  # Without a problem the user trusts, the file's own acceptance is a loosening: exit 1.
  "$safeplan" verify "$work/flag.json" >"$work/verify.json" 2>"$work/verify.err"
  code=$?
  [ "$code" -eq 1 ] || fail "verify of a file that accepts an inertia itself: exit $code, expected 1"
  has "$work/verify.err" "verify: warning:" "link 'gripper' <inertial>" \
    "used as given (model.accept_inertia of $work/flag.json)" \
    "model.accept_inertia: the trajectory file accepts the impossible inertias of gripper" \
    "pass --problem FILE"

  "$safeplan" verify "$work/flag.json" --problem "$problem" >/dev/null 2>"$work/err"
  code=$?
  [ "$code" -eq 2 ] || fail "verify --problem without the acceptance: exit $code, expected 2"
  has "$work/err" "accepted inertias"

  sed 's/"accept_inertia"/"accept_inertia_removed"/' "$work/flag.json" >"$work/removed.json"
  "$safeplan" verify "$work/removed.json" >/dev/null 2>"$work/err"
  code=$?
  [ "$code" -eq 2 ] || fail "verify without the acceptance: exit $code, expected 2"
  has "$work/err" "link 'gripper' <inertial>" "model.accept_inertia: [gripper]"
fi

sed -e "s|urdf: gripper_arm.urdf|urdf: $src/tests/data/gripper_arm.urdf|" \
  -e "s|^  tip: gripper$|  tip: gripper\n  accept_inertia: [gripper]|" "$problem" >"$work/key.yaml"
if ! "$safeplan" plan "$work/key.yaml" -o "$work/key.json" >"$work/out" 2>"$work/err"; then
  fail "plan with model.accept_inertia: [gripper] did not plan"; cat "$work/out" "$work/err"
else
  has "$work/err" "used as given (model.accept_inertia of $work/key.yaml)"
  accepted_in "$work/key.json"
  "$safeplan" verify "$work/key.json" --problem "$work/key.yaml" >/dev/null 2>"$work/err" ||
    { fail "verify --problem with the acceptance rejects the plan"; cat "$work/err"; }
fi

[ "$status" -eq 0 ] && echo "accept_inertia_test: all cases pass"
exit "$status"
