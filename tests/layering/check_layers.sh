#!/usr/bin/env bash
# The include layering of the source tree (runtime/README.md): a file may include only its own
# folder's layer or lower ones. Prints every include that reaches upward and exits 1 if there is
# one; exits 2 when a source file sits in no known folder (the map must name every folder).
#   check_layers.sh SOURCE_DIR
set -u
src=${1:?usage: check_layers.sh SOURCE_DIR}
cd "$src" || exit 2

# Folder -> rank, lowest first. Equal ranks may include each other.
layers=(
  "frontend 0"
  "runtime/numeric 1"
  "codegen 2"
  "generated 3"
  "runtime/trajectory 4"
  "runtime/kernels 5"
  "runtime/bound 6"
  "runtime/problem 7"
  "runtime/planner 8"
  "runtime/multistart 9"
  "runtime/experiments 9"
  "runtime/cli 10"
)

# The rank of PATH's folder (the longest matching prefix), or empty.
rank_of() {
  local path=$1 best="" best_len=0 entry dir r
  for entry in "${layers[@]}"; do
    dir=${entry% *}
    r=${entry#* }
    case "$path" in
      "$dir"/*)
        if [ ${#dir} -gt "$best_len" ]; then
          best=$r
          best_len=${#dir}
        fi
        ;;
    esac
  done
  echo "$best"
}

violations=0
unmapped=0
while IFS= read -r file; do
  own=$(rank_of "$file")
  if [ -z "$own" ]; then
    echo "unmapped: $file is in no folder of the layer map"
    unmapped=$((unmapped + 1))
    continue
  fi
  while IFS= read -r line; do
    inc=${line#*\"}
    inc=${inc%%\"*}
    target=$(rank_of "$inc")
    [ -z "$target" ] && continue  # a header of its own folder, or a generated one by name
    if [ "$target" -gt "$own" ]; then
      echo "upward: $file includes $inc (layer $target above its own $own)"
      violations=$((violations + 1))
    fi
  done < <(grep -E '^[[:space:]]*#[[:space:]]*include[[:space:]]+"' "$file")
done < <(find runtime frontend codegen generated -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)

[ "$unmapped" -gt 0 ] && exit 2
if [ "$violations" -gt 0 ]; then
  echo "$violations include(s) reach a higher layer (runtime/README.md)"
  exit 1
fi
echo "layering: every include stays at its layer or below"
