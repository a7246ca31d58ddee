#!/bin/bash
# Whether a change left singc's output alone: the generated C++ of every example (each .sym,
# the UR5e's URDF, the slices the tests build) and of every chain of the robots' collection,
# written by this tree's singc and by REV's (built in a temporary worktree), compared byte for
# byte. Prints one line per mechanism that differs and a count; exits 1 if any does.
#
#   bench/generated_sources.sh REV [BUILD_DIR]
#
# BUILD_DIR is this tree's build (default build/, with singc built). REV's singc takes a few
# minutes to build on 2 cores.
set -euo pipefail

if [ "${1:-}" = -h ] || [ "${1:-}" = --help ] || [ $# -lt 1 ]; then
  sed -n '2,10p' "$0"
  [ $# -ge 1 ] && exit 0 || exit 2
fi
rev=$1
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${2:-$root/build}" && pwd)
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/base" > /dev/null 2>&1 || true; rm -rf "$work"' EXIT

git -C "$root" worktree add --detach "$work/base" "$rev" > /dev/null
cmake -S "$work/base" -B "$work/base/build" -DCMAKE_BUILD_TYPE=Release > "$work/cmake.log"
cmake --build "$work/base/build" -j2 --target singc > "$work/build.log"

# name|input|singc options, inputs relative to the root.
cases=()
for sym in "$root"/examples/*.sym; do
  cases+=("$(basename "$sym" .sym)|examples/$(basename "$sym")|")
done
cases+=("ur5e_urdf|examples/ur5e.urdf|--tip tool0")
cases+=("ur5e_slice|examples/ur5e.sym|--fix shoulder_pan=0 --fix wrist_3=0 --fix shoulder_lift=-1 --fix wrist_1=0.3")
cases+=("sg_orientation|examples/stewart_gough.sym|--fix phi=2deg --fix theta=30deg --fix psi=87deg")
while read -r file chain_root tip outputs _; do
  case $file in '' | '#'*) continue ;; esac
  options="--tip $tip"
  [ "$chain_root" != - ] && options="$options --root $chain_root"
  [ "$outputs" != - ] && options="$options --outputs $outputs"
  cases+=("${file%.urdf}_$tip|tests/frontend/urdf/robots/$file|$options")
done < "$root/tests/frontend/urdf/robots/chains.txt"

differ=0
for c in "${cases[@]}"; do
  IFS='|' read -r name input options <<< "$c"
  for side in new old; do
    singc=$build/tools/singc
    [ $side = old ] && singc=$work/base/build/tools/singc
    # shellcheck disable=SC2086
    (cd "$root" && "$singc" "$input" $options --emit-cpp "$work/$side/$name" --no-build \
      > /dev/null 2> "$work/$side.$name.err") || echo "error" > "$work/$side.$name.err"
  done
  if ! diff -r "$work/old/$name" "$work/new/$name" > /dev/null 2>&1 ||
    ! diff "$work/old.$name.err" "$work/new.$name.err" > /dev/null; then
    echo "differs: $name ($input $options)"
    differ=$((differ + 1))
  fi
done
echo "${#cases[@]} mechanisms, $differ whose generated sources differ from $rev's"
[ $differ -eq 0 ]
