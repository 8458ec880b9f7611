#!/usr/bin/env bash
# Resource limits (docs/LIMITS.md): inputs far too large, too deep or endless, generated on the
# fly, each refused with a user error (exit 2, a message naming the file and the limit) within
# a minute and, unless the build is sanitized, within 1 GiB of address space; an input within
# the limits but large is handled in the same bounds.
#   limits_test.sh SAFEGEN SAFEPLAN SOURCE_DIR SANITIZED(0|1)
set -u
safegen=$1 safeplan=$2 src=$3 sanitized=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# expect NAME EXIT SUBSTRING -- COMMAND...: runs COMMAND bounded in time (and memory) and checks
# its exit status and that stderr holds SUBSTRING.
expect() {
  local name=$1 code=$2 sub=$3
  shift 4
  local start=$SECONDS
  (
    [ "$sanitized" = 1 ] || ulimit -v $((1024 * 1024))
    exec timeout 60 "$@"
  ) >"$work/out" 2>"$work/err"
  local got=$?
  local took=$((SECONDS - start))
  if [ "$got" -ne "$code" ]; then
    fail "$name: exit $got (124: over a minute), expected $code"
    head -c 2000 "$work/err"
  elif ! grep -qiF -- "$sub" "$work/err" "$work/out"; then
    fail "$name: output lacks '$sub'"
    head -c 2000 "$work/err"
  else
    echo "ok: $name (${took} s): $(head -c 200 "$work/err" | head -n 1)"
  fi
}

# A serial chain of N revolute joints l0 -> ... -> lN.
chain_urdf() {
  awk -v n="$1" 'BEGIN {
    print "<robot name=\"long\">"
    for (i = 0; i <= n; i++)
      printf "<link name=\"l%d\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n", i
    for (i = 0; i < n; i++)
      printf "<joint name=\"j%d\" type=\"revolute\"><parent link=\"l%d\"/><child link=\"l%d\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\n", i, i, i + 1
    print "</robot>"
  }'
}

# --- URDF -----------------------------------------------------------------------------------
chain_urdf 100000 >"$work/links100000.urdf"
expect urdf_100000_links 2 "at most 10000 links" -- \
  "$safegen" info "$work/links100000.urdf" --root l0 --tip l1
chain_urdf 9000 >"$work/links9000.urdf"
expect urdf_9000_links_handled 0 "l9000" -- \
  "$safegen" info "$work/links9000.urdf" --root l8990 --tip l9000
chain_urdf 500 >"$work/chain500.urdf"
expect chain_500_joints 2 "at most 64 moving joints" -- \
  "$safegen" info "$work/chain500.urdf" --root l0 --tip l500
expect chain_500_joints_generate 2 "at most 64 moving joints" -- \
  "$safegen" generate "$work/chain500.urdf" --root l0 --tip l500 --name c -o "$work/c"
{
  printf '<robot name="deep"><link name="a"/>'
  yes '<x>' | head -n 200000 | tr -d '\n'
  yes '</x>' | head -n 200000 | tr -d '\n'
  printf '</robot>\n'
} >"$work/deep.urdf"
expect urdf_deep_xml 2 "nested at most 64 deep" -- "$safegen" info "$work/deep.urdf" --root a --tip a

# --- files too large, or endless -------------------------------------------------------------
truncate -s 1G "$work/big.urdf" "$work/big.json" "$work/big.yaml" "$work/big.csv"  # sparse
expect urdf_1gb 2 "at most 64 MiB" -- "$safegen" info "$work/big.urdf" --root a --tip b
expect trajectory_1gb 2 "at most 16 MiB" -- "$safeplan" eval "$work/big.json" --s 0.5
expect problem_1gb 2 "at most 4 MiB" -- "$safeplan" plan "$work/big.yaml" -o "$work/p.json"
expect results_1gb 2 "at most 64 MiB" -- "$safeplan" multistart --summary-only -o "$work/big.csv"
expect urdf_dev_zero 2 "special file" -- "$safegen" info /dev/zero --root a --tip b
expect trajectory_dev_zero 2 "special file" -- "$safeplan" eval /dev/zero --s 0.5
expect problem_dev_zero 2 "special file" -- "$safeplan" plan /dev/zero -o "$work/p.json"
mkfifo "$work/fifo.yaml"
expect problem_fifo 2 "special file" -- "$safeplan" plan "$work/fifo.yaml" -o "$work/p.json"

# --- deep or explosive YAML and JSON ---------------------------------------------------------
{
  printf 'model: {urdf: %s/models/hoap3/hoap3.urdf, root: l_sole, tip: r_sole}\nduration: ' "$src"
  yes '[' | head -n 100000 | tr -d '\n'
  printf '\n'
} >"$work/deep.yaml"
expect yaml_deep 2 "deep.yaml" -- "$safeplan" plan "$work/deep.yaml" -o "$work/p.json"
# Ten levels of ten aliases each: a value of 10^10 scalars, from a file of a few hundred bytes.
value='&a0 [x, x, x, x, x, x, x, x, x, x]'
for i in 1 2 3 4 5 6 7 8 9; do
  value="&a$i [$value$(printf ', *a%d' $((i - 1)) $((i - 1)) $((i - 1)) $((i - 1)) $((i - 1)) \
    $((i - 1)) $((i - 1)) $((i - 1)) $((i - 1)))]"
done
printf 'model: {urdf: %s/models/hoap3/hoap3.urdf, root: l_sole, tip: r_sole}\nduration: %s\n' \
  "$src" "$value" >"$work/aliases.yaml"
expect yaml_aliases 2 "expected [min, max]" -- "$safeplan" plan "$work/aliases.yaml" -o "$work/p.json"
{
  printf '{"format": "safemotion-trajectory/1", "model": '
  yes '[' | head -n 100000 | tr -d '\n'
  printf '\n'
} >"$work/deep.json"
expect json_deep 2 "nested at most 64 deep" -- "$safeplan" eval "$work/deep.json" --s 0.5
{
  printf '# safemotion-multistart/1 '
  yes '{"a":' | head -n 100000 | tr -d '\n'
  printf '1'
  yes '}' | head -n 100000 | tr -d '\n'
  printf '\n'
} >"$work/deep.csv"
expect results_deep_settings 2 "nested at most 64 deep" -- \
  "$safeplan" multistart --summary-only -o "$work/deep.csv"

# --- a trajectory of a million control points, a problem asking for as many ------------------
awk -v src="$src" 'BEGIN {
  printf "{\"format\": \"safemotion-trajectory/1\", \"model\": {\"urdf\": \"%s/models/test/pendulum2.urdf\",", src
  printf " \"root\": \"base\", \"tip\": \"tip\", \"plane\": \"none\", \"locks\": {}, \"joints\": [\"shoulder\", \"elbow\"]},"
  printf " \"duration\": 1, \"spline\": {\"degree\": 3, \"knots\": [], \"control_points\": ["
  for (row = 0; row < 2; row++) {
    printf "%s[0", row ? ", " : ""
    for (i = 1; i < 1000000; i++) printf ",0.1"
    printf "]"
  }
  print "]}}"
}' >"$work/cp1e6.json"
expect trajectory_1e6_control_points 2 "at most 1000 numbers" -- \
  "$safeplan" eval "$work/cp1e6.json" --s 0.5
sed -e "s|urdf: hoap3.urdf|urdf: $src/models/hoap3/hoap3.urdf|" \
  -e 's|control_points: [0-9]*|control_points: 1000000|' "$src/models/hoap3/step5cm.yaml" \
  >"$work/cp1e6.yaml"
expect problem_1e6_control_points 2 "trajectory.control_points" -- \
  "$safeplan" plan "$work/cp1e6.yaml" -o "$work/p.json"

[ "$failures" -eq 0 ] || exit 1
echo "limits: every case behaves as docs/LIMITS.md says"
