#!/usr/bin/env bash
# `safeplan plan` end to end on bad input and on a solver failure:
#   - a malformed problem file, a problem whose URDF is missing or does not parse, a bad flag:
#     exit 2, the message names the file and the key, and no output file appears;
#   - impossible bounds (a step shorter than the velocity limits allow): the solver's status,
#     exit 1, the most violated rows at its last point, that point in OUT.failed.json (which
#     verify refuses as not a plan), and an output file already there is left exactly as it was;
#   - --ipopt NAME=VALUE: refused (exit 2) unless Ipopt has the option and takes the value.
#   plan_cli_test.sh SAFEPLAN SOURCE_DIR
set -u
safeplan=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# expect NAME EXIT SUBSTRING... -- ARGS...: runs safeplan ARGS and checks its exit and stderr.
expect() {
  local name=$1 code=$2
  shift 2
  local subs=()
  while [ "$1" != -- ]; do
    subs+=("$1")
    shift
  done
  shift
  "$safeplan" "$@" >"$work/out" 2>"$work/err"
  local got=$?
  [ "$got" -eq "$code" ] || fail "$name: exit $got, expected $code"
  for s in "${subs[@]}"; do
    grep -qiF -- "$s" "$work/err" || fail "$name: stderr lacks '$s'"
  done
  if [ "$failures" -gt 0 ]; then
    echo "--- $name stderr ---"
    cat "$work/err"
  fi
}

problems=$src/tests/runtime/problem/problems
expect unknown_key 2 unknown_top_key.yaml discretization -- \
  plan "$problems/unknown_top_key.yaml" -o "$work/a.json"
[ -e "$work/a.json" ] && fail "unknown_key: an output file was written"

expect urdf_missing 2 no_such_robot.urdf model.urdf -- \
  plan "$problems/model_urdf_not_found.yaml" -o "$work/b.json"
[ -e "$work/b.json" ] && fail "urdf_missing: an output file was written"

sed -e "s|urdf: hoap3.urdf|urdf: $src/tests/error/cases/garbage.urdf|" \
  "$src/models/hoap3/step5cm.yaml" >"$work/garbage_urdf.yaml"
expect urdf_unreadable 2 garbage.urdf -- \
  plan "$work/garbage_urdf.yaml" -o "$work/e.json"
[ -e "$work/e.json" ] && fail "urdf_unreadable: an output file was written"

expect bad_flag 2 --method -- \
  plan "$src/models/hoap3/step5cm.yaml" --method gridless -o "$work/c.json"
[ -e "$work/c.json" ] && fail "bad_flag: an output file was written"

expect duration_reversed 2 --duration "MIN < MAX" -- \
  plan "$src/models/hoap3/step5cm.yaml" --duration 3,1 -o "$work/f.json"
[ -e "$work/f.json" ] && fail "duration_reversed: an output file was written"

# At 5 rad/s the shortest 5 cm step takes 0.0477 s: [0.01, 0.011] is infeasible.
sed -e "s|^duration: .*|duration: [0.01, 0.011]|" \
  -e "s|urdf: hoap3.urdf|urdf: $src/models/hoap3/hoap3.urdf|" \
  -e "s|max_iterations: .*|max_iterations: 40|" \
  "$src/models/hoap3/step5cm.yaml" >"$work/impossible.yaml"
echo "precious" >"$work/d.json"
expect impossible 1 "no trajectory" "no plan written" "d.failed.json" "violated" "by" -- \
  plan "$work/impossible.yaml" --method classical -o "$work/d.json"
[ "$(cat "$work/d.json")" = precious ] || fail "impossible: the existing output was overwritten"
[ -z "$(find "$work" -name 'd.json?*')" ] || fail "impossible: a temporary file was left behind"
# The solver's last point is there to inspect, and verify never takes it for a plan.
grep -q '"failed"' "$work/d.failed.json" || fail "impossible: no d.failed.json marked failed"
expect impossible_verify 1 "not a plan" -- verify "$work/d.failed.json"

# A mirrored step on a chain whose sided joints have no partner on it (the left leg only, up to
# the pelvis): they would mirror themselves, silently: exit 2, naming them.
sed -e "s|urdf: hoap3.urdf|urdf: $src/models/hoap3/hoap3.urdf|" -e "s|tip: r_sole|tip: pelvis|" \
  "$src/models/hoap3/step5cm.yaml" >"$work/unpaired.yaml"
expect unpaired 2 "trajectory.cyclic" "l_knee (no r_knee)" "mirror: {JOINT: JOINT}" -- \
  plan "$work/unpaired.yaml" -o "$work/f.json"
[ -e "$work/f.json" ] && fail "unpaired: an output file was written"

# An explicit mirror map that names a joint off the chain.
{ cat "$work/unpaired.yaml"; echo "mirror: {l_knee: r_elbow}"; } >"$work/bad_map.yaml"
expect bad_map 2 "mirror" "r_elbow" -- plan "$work/bad_map.yaml" -o "$work/g.json"

# A planning margin that leaves no height in the flat-end band: refused before solving.
sed -e "s|urdf: hoap3.urdf|urdf: $src/models/hoap3/hoap3.urdf|" -e "s|  margin: 1.0e-6|  margin: 1.0e-5|" \
  "$src/models/hoap3/step5cm_physical.yaml" >"$work/margin.yaml"
expect margin_flat 2 "solver.margin" "flat on the ground" -- plan "$work/margin.yaml" -o "$work/m.json"

# Legs that are not exact mirrors (the right shank 0.2 mm, then 5 mm longer, as real robots'
# legs differ): within mirror_tolerance (1 mm) the mirrored step plans; beyond it, exit 2.
for mm in 0.2 5; do
  shank=$(awk "BEGIN { printf \"%.4f\", -0.105 - $mm / 1000 }")
  awk -v z="$shank" '/<joint name="r_knee"/ { knee = 1 }
    knee && /<origin/ { sub(/xyz="0 0 -0.105"/, "xyz=\"0 0 " z "\""); knee = 0 } { print }' \
    "$src/models/hoap3/hoap3.urdf" >"$work/legs_$mm.urdf"
  sed -e "s|urdf: hoap3.urdf|urdf: $work/legs_$mm.urdf|" \
    "$src/models/hoap3/step5cm.yaml" >"$work/legs_$mm.yaml"
done
expect legs_within_tolerance 0 -- plan "$work/legs_0.2.yaml" -o "$work/h.json"
grep -q "the legs mirror each other to within 0.0003" "$work/h.json" ||
  fail "legs_within_tolerance: no note of the deviation in the trajectory file"
expect legs_beyond_tolerance 2 "mirror_tolerance" "legs that differ by 0.009" -- \
  plan "$work/legs_5.yaml" -o "$work/i.json"
[ -e "$work/i.json" ] && fail "legs_beyond_tolerance: an output file was written"

# An end pose out of reach: the unmet boundary equality leads the most violated rows.
sed -e "s|urdf: arm3d.urdf|urdf: $src/models/test/arm3d.urdf|" \
  -e "s|end: {x: 0.2074,|end: {x: 2.0,|" "$src/models/test/arm3d_reach.yaml" >"$work/far.yaml"
expect out_of_reach 1 "violated" "end.x (boundary equality) by" -- \
  plan "$work/far.yaml" --max-iter 100 -o "$work/far.json"

# A URDF that gives no velocity limit (velocity="0") for a joint is refused before any kernel
# is compiled for the robot (the UR5 has none linked in), naming the joint's <limit>.
sed -e '0,/velocity="3.15"/s//velocity="0"/' "$src/models/ur5/ur5_robot.urdf" >"$work/ur5_novel.urdf"
sed -e "s|urdf: ur5_robot.urdf|urdf: $work/ur5_novel.urdf|" "$src/models/ur5/reach.yaml" \
  >"$work/ur5_novel.yaml"
SAFEMOTION_CACHE=$work/empty_cache expect no_velocity_limit 2 "<limit velocity>" "limits: {shoulder_pan_joint: {velocity: VALUE}}" -- \
  plan "$work/ur5_novel.yaml" -o "$work/n.json"
grep -q "compiling the kernels" "$work/err" && fail "no_velocity_limit: kernels compiled first"

# An output directory that does not exist is refused before the solve, naming it.
expect no_output_directory 2 "no directory '$work/missing'" "mkdir -p $work/missing" -- \
  plan "$src/models/hoap3/step5cm.yaml" -o "$work/missing/q.json"
grep -q "safe plan" "$work/err" && fail "no_output_directory: the problem was solved first"

# --ipopt: an option Ipopt does not have, or a value it refuses, is a user error before any solve.
expect ipopt_unknown 2 "--ipopt no_such_option=1" "an Ipopt option" -- \
  plan "$src/models/hoap3/step5cm.yaml" --ipopt no_such_option=1 -o "$work/o.json"
expect ipopt_bad_value 2 "--ipopt max_iter=-3" -- \
  plan "$src/models/hoap3/step5cm.yaml" --ipopt max_iter=-3 -o "$work/o.json"
grep -q "max_iter" "$work/out" && fail "ipopt_bad_value: Ipopt's own complaint on stdout"
[ -e "$work/o.json" ] && fail "ipopt_unknown: an output file was written"
# An accepted one reaches the solver and is recorded with the others in the trajectory file.
expect ipopt_applied 1 "max_iterations" "iterations in 2 starts (solver.restarts)" -- \
  plan "$src/models/hoap3/step5cm.yaml" --ipopt max_iter=2 -o "$work/p.json"
grep -q '"max_iter": 2' "$work/p.failed.json" ||
  fail "ipopt_applied: max_iter=2 not among the solver options of p.failed.json"

[ "$failures" -eq 0 ] && echo "plan_cli_test: all cases pass"
[ "$failures" -eq 0 ]
