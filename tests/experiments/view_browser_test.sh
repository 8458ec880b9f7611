#!/usr/bin/env bash
# The 3-D view (`safeplan experiment view`) in headless Chromium (Debian's chromium, WebGL on
# SwiftShader, no GPU): the pages of the 3-D step (PLAN, planned by the ctest fixture
# experiments.view_plan) and of a walk of two copies of it load without a console error (the page
# logs "safemotion-view: ok" after its first drawing, and "safemotion-view: error: ..." for any
# error or console.error; an uncaught exception or a WebGL error message fails too), and for each
# page two screenshots at two slider positions (URL fragment #t=PERCENT%) are not blank and differ
# (png_compare). Exits 77 (skipped) when no chromium is installed; scripts/install-deps installs it.
#   view_browser_test.sh SAFEPLAN PNG_COMPARE PLAN SOURCE_DIR
set -u
safeplan=$1
png_compare=$2
plan=$3
src=$4

chromium=$(command -v chromium || command -v chromium-browser) || {
  echo "SKIP: no chromium on the PATH (Debian: apt-get install chromium; scripts/install-deps)"
  exit 77
}
[ -f "$plan" ] || { echo "FAIL: $plan is missing (the fixture experiments.view_plan plans it)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0

# A walk of two copies of the step, the second turned by 0.2 rad where the first one's swing sole
# lands (not a step the robot could take after the first: the test is of the drawing).
sed "s|\"urdf\": *\"[^\"]*\"|\"urdf\": \"$src/models/hoap3/hoap3.urdf\"|" "$plan" >"$work/step.json"
step=$(cat "$work/step.json")
printf '{"format": "safemotion-walk/1", "steps": [%s, %s], "placements": [%s, %s]}\n' \
  "$step" "$step" '{"stance": "l_sole", "xyz": [0, 0, 0]}' \
  '{"stance": "l_sole", "xyz": [0.05, -0.078, 0], "rpy": [0, 0, 0.2]}' >"$work/walk.json"

for page in step walk; do
  if ! "$safeplan" experiment view "$work/$page.json" -o "$work/$page.html" >"$work/$page.out" 2>&1; then
    echo "FAIL: safeplan experiment view $page.json"; cat "$work/$page.out"; exit 1
  fi
done

# shot PAGE FRAGMENT NAME: a screenshot of PAGE at FRAGMENT into NAME.png, its log in NAME.log,
# chromium's exit code in NAME.code.
shot() {
  local page=$1 fragment=$2 name=$3
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --use-angle=swiftshader \
    --enable-unsafe-swiftshader --user-data-dir="$work/profile-$name" --no-first-run \
    --disable-extensions --disable-background-networking --disable-component-update \
    --disable-sync --no-pings --hide-scrollbars --enable-logging=stderr --v=0 --window-size=800,600 \
    --screenshot="$work/$name.png" "file://$work/$page.html#$fragment" \
    >"$work/$name.stdout" 2>"$work/$name.log"
  echo $? >"$work/$name.code"
}

# check PAGE FRAGMENT NAME: the shot was taken and the page drew without errors.
check() {
  local page=$1 fragment=$2 name=$3 code
  code=$(cat "$work/$name.code")
  if [ "$code" -ne 0 ] || [ ! -s "$work/$name.png" ]; then
    echo "FAIL: chromium on $page.html#$fragment: exit $code, no screenshot"; tail -20 "$work/$name.log"
    status=1
  elif ! grep -q '"safemotion-view: ok"' "$work/$name.log" ||
       grep -E 'CONSOLE.*(safemotion-view: error|Uncaught|WebGL: )' "$work/$name.log"; then
    echo "FAIL: $page.html#$fragment did not draw without errors; its console:"
    grep CONSOLE "$work/$name.log"
    status=1
  fi
}

# Two browsers at a time: each spends most of its time starting.
shots=("step t=0% step_start" "step t=50% step_middle" "walk t=10% walk_first" "walk t=80% walk_second")
for ((i = 0; i < ${#shots[@]}; i += 2)); do
  shot ${shots[i]} &
  shot ${shots[i + 1]} &
  wait
done
for s in "${shots[@]}"; do check $s; done
for pair in "step_start step_middle" "walk_first walk_second"; do
  set -- $pair
  [ -s "$work/$1.png" ] && [ -s "$work/$2.png" ] || continue
  if ! "$png_compare" "$work/$1.png" "$work/$2.png"; then
    echo "FAIL: the screenshots $1 and $2"; status=1
  fi
done
[ "$status" -eq 0 ] && echo "PASS: both pages drew without errors; their screenshots differ"
exit "$status"
