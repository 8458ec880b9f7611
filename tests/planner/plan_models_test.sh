#!/usr/bin/env bash
# The shipped example problems beyond the sagittal walking chain, through `safeplan plan`:
#   - models/test/arm3d_reach.yaml, a fixed-base 3-D arm, with ARM_PLANNER (the arm's
#     ahead-of-time planner, tests/aot: compiling its kernels just in time takes over a minute):
#     the safe time-minimum plan is certified and `safeplan verify` agrees;
#   - models/test/arm3d_reach_rest.yaml, the same reach from rest to rest with the base joint's
#     start posture given: certified, verified (with its rest condition), j1 = 0.12 at s = 0;
#   - models/ur5/reach.yaml, the UR5 of docs/BRING_YOUR_OWN_ROBOT.md (a URDF written by others,
#     kernels compiled just in time, a few seconds): certified, verified (with its rest condition),
#     the tool at (0.15, 0.45, 0.20) at s = 1, as the tutorial shows;
#   - models/hoap3/step5cm_frames.yaml, the 5 cm step with its soles as problem-file frames
#     (kernels compiled just in time, about 2 s): certified; verify without --problem counts the
#     file's own frames as loosened (exit 1); verified against its problem, refused against one
#     whose frame moved, and the very plan of step5cm.yaml: the same
#     chain under other root and tip names gives the same trajectory and the same evaluation;
#   - models/hoap3/step5cm_3d.yaml, the 12-joint 3-D physical step (ZMP in the sole polygon,
#     friction pyramid, swing-sole clearance, lift and flat ends): one iteration is exit 1 with
#     max_iterations and no file; the full solve (about 10 s) is certified, and verify agrees.
#   plan_models_test.sh SAFEPLAN ARM_PLANNER SOURCE_DIR
set -u
safeplan=$1
arm_planner=$2
src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SAFEMOTION_CACHE="$work/cache"  # never the user's cache
status=0

if ! "$arm_planner" plan "$src/models/test/arm3d_reach.yaml" -o "$work/reach.json" >"$work/out" 2>&1; then
  echo "FAIL: arm3d_reach did not plan"; cat "$work/out"; status=1
elif ! grep -q "certified   yes" "$work/out"; then
  echo "FAIL: arm3d_reach is not certified"; cat "$work/out"; status=1
elif ! "$arm_planner" verify "$work/reach.json" >"$work/verify.json"; then
  echo "FAIL: safeplan verify rejects arm3d_reach's plan"; cat "$work/verify.json"; status=1
fi

if ! "$arm_planner" plan "$src/models/test/arm3d_reach_rest.yaml" -o "$work/rest.json" >"$work/out" 2>&1; then
  echo "FAIL: arm3d_reach_rest did not plan"; cat "$work/out"; status=1
elif ! "$arm_planner" verify "$work/rest.json" >"$work/verify_rest.json" 2>/dev/null; then
  echo "FAIL: safeplan verify rejects arm3d_reach_rest's plan"; status=1
elif ! grep -q '"rest_velocity"' "$work/verify_rest.json"; then
  echo "FAIL: arm3d_reach_rest: verify did not check the rest condition"; status=1
elif ! "$arm_planner" eval "$work/rest.json" --s 0 | grep -A1 '"q": \[' | grep -q '^ *0.12,$'; then
  echo "FAIL: arm3d_reach_rest: j1 does not start at 0.12"; status=1
fi

if ! "$safeplan" plan "$src/models/ur5/reach.yaml" -o "$work/ur5.json" >"$work/out" 2>&1; then
  echo "FAIL: ur5 reach did not plan"; cat "$work/out"; status=1
elif ! grep -q "certified   yes" "$work/out"; then
  echo "FAIL: ur5 reach is not certified"; cat "$work/out"; status=1
elif ! "$safeplan" verify "$work/ur5.json" >"$work/verify_ur5.json" 2>/dev/null; then
  echo "FAIL: safeplan verify rejects the ur5 reach's plan"; cat "$work/verify_ur5.json"; status=1
elif ! grep -q '"rest_velocity"' "$work/verify_ur5.json"; then
  echo "FAIL: ur5 reach: verify did not check the rest condition"; status=1
elif ! "$safeplan" eval "$work/ur5.json" --s 1 | tr -d ' \n' |
     sed -n 's/.*"tip":{"position":\[\([^]]*\)\].*/\1/p' | awk -F, '
       function off(a, b) { return a > b ? a - b : b - a }
       { ok = NF == 3 && off($1, 0.15) < 1e-6 && off($2, 0.45) < 1e-6 && off($3, 0.20) < 1e-6 }
       END { exit !ok }'; then
  echo "FAIL: ur5 reach: the tool does not end at (0.15, 0.45, 0.20)"; status=1
fi

if ! "$safeplan" plan "$src/models/hoap3/step5cm_frames.yaml" -o "$work/frames.json" >"$work/out" 2>&1; then
  echo "FAIL: step5cm_frames did not plan"; cat "$work/out"; status=1
elif ! grep -q "certified   yes" "$work/out"; then
  echo "FAIL: step5cm_frames is not certified"; cat "$work/out"; status=1
elif ! grep -q '"frames"' "$work/frames.json"; then
  echo "FAIL: step5cm_frames: the trajectory file does not record the frames"; status=1
elif "$safeplan" verify "$work/frames.json" >/dev/null 2>"$work/verify.err" ||
  ! grep -q "model.frames: the trajectory file adds frames" "$work/verify.err"; then
  echo "FAIL: verify without --problem trusts the file's frames"; cat "$work/verify.err"; status=1
elif ! "$safeplan" verify "$work/frames.json" --problem "$src/models/hoap3/step5cm_frames.yaml" \
  >/dev/null 2>"$work/verify.err"; then
  echo "FAIL: verify --problem rejects step5cm_frames's plan"; cat "$work/verify.err"; status=1
elif ! "$safeplan" plan "$src/models/hoap3/step5cm.yaml" -o "$work/plain.json" >/dev/null 2>&1; then
  echo "FAIL: step5cm did not plan"; status=1
elif ! diff <("$safeplan" eval "$work/frames.json" --s 0.4) <("$safeplan" eval "$work/plain.json" --s 0.4); then
  echo "FAIL: step5cm_frames: not the plan of step5cm.yaml (same chain, other names)"; status=1
fi
# The same frames listed in the other order are the same chain.
sed -e "s|urdf: hoap3.urdf|urdf: $src/models/hoap3/hoap3.urdf|" -e '/^frames:/,/^$/d' \
  "$src/models/hoap3/step5cm_frames.yaml" >"$work/reordered.yaml"
printf 'frames:\n  swing_sole: {parent: r_foot, xyz: [0.0, 0.0, -0.04]}\n  stance_sole: {parent: l_foot, xyz: [0.0, 0.0, -0.04], rpy: [0.0, 0.0, 0.0]}\n' \
  >>"$work/reordered.yaml"
"$safeplan" verify "$work/frames.json" --problem "$work/reordered.yaml" >/dev/null \
  2>"$work/verify.err" ||
  { echo "FAIL: verify --problem with the frames reordered"; cat "$work/verify.err"; status=1; }
sed -e "s|urdf: hoap3.urdf|urdf: $src/models/hoap3/hoap3.urdf|" -e "0,/-0.04]/s//-0.05]/" \
  "$src/models/hoap3/step5cm_frames.yaml" >"$work/moved_frame.yaml"
"$safeplan" verify "$work/frames.json" --problem "$work/moved_frame.yaml" >/dev/null 2>"$work/verify.err"
code=$?
if [ "$code" -ne 2 ] || ! grep -q "its locks, frames and accepted inertias" "$work/verify.err"; then
  echo "FAIL: verify --problem with a moved frame: exit $code, expected 2 naming the frames"
  cat "$work/verify.err"; status=1
fi

"$safeplan" plan "$src/models/hoap3/step5cm_3d.yaml" --max-iter 1 -o "$work/step3d.json" \
  >"$work/out3d" 2>&1
code=$?
if [ "$code" -ne 1 ] || ! grep -q "max_iterations" "$work/out3d"; then
  echo "FAIL: step5cm_3d with one iteration: exit $code, expected 1 with max_iterations"
  cat "$work/out3d"; status=1
fi
[ -e "$work/step3d.json" ] && { echo "FAIL: step5cm_3d wrote a file"; status=1; }

if ! "$safeplan" plan "$src/models/hoap3/step5cm_3d.yaml" -o "$work/step3d.json" >"$work/out3d" 2>&1; then
  echo "FAIL: step5cm_3d did not plan"; cat "$work/out3d"; status=1
elif ! grep -q "certified   yes" "$work/out3d"; then
  echo "FAIL: step5cm_3d is not certified"; cat "$work/out3d"; status=1
elif ! "$safeplan" verify "$work/step3d.json" >"$work/verify3d.json" 2>"$work/verify3d.err"; then
  echo "FAIL: safeplan verify rejects step5cm_3d's plan"; cat "$work/verify3d.err"; status=1
elif grep -q "not checked" "$work/verify3d.err"; then
  echo "FAIL: verify says a constraint family of step5cm_3d is not checked"; cat "$work/verify3d.err"
  status=1
fi

[ "$status" -eq 0 ] && echo "plan_models_test: all cases pass"
exit "$status"
