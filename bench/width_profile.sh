#!/bin/bash
# Where a search spends its LPs, by box width: builds this checkout's HEAD with
# bench/width_profile.patch applied (in a temporary worktree, Release), compiles MECH.sym with
# it and runs SET at SIGMA, then prints per octave of width / sigma (of each box as it leaves
# the search's stack) the LPs its shrinking solved, those of the boxes found empty, and how many
# boxes were found empty, kept as solutions, split, refined without LPs or kept whole.
#
#   bench/width_profile.sh MECH.sym SET SIGMA [SOLVER_OPTION...]
#
# SINGC_OPTIONS holds singc's own options (e.g. "--fix phi=2deg"). Example (docs/singularities.md,
# where a refining run's time goes):
#   bench/width_profile.sh examples/planar_2dof.sym RI 0.01 --threads 2 --refine-certified
# The build takes several minutes on 2 cores.
set -euo pipefail

if [ "${1:-}" = -h ] || [ "${1:-}" = --help ]; then
  sed -n '2,13p' "$0"
  exit 0
fi
if [ $# -lt 3 ]; then
  sed -n '2,13p' "$0" >&2
  exit 2
fi
mech=$(realpath "$1") set=$2 sigma=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
root=$(git -C "$here" rev-parse --show-toplevel)
dir=$(mktemp -d)
cleanup() {
  git -C "$root" worktree remove --force "$dir/src" 2> /dev/null || true
  rm -rf "$dir"
}
trap cleanup EXIT

git -C "$root" worktree add --detach "$dir/src" HEAD > /dev/null 2>&1
git -C "$dir/src" apply "$here/width_profile.patch"
cmake -S "$dir/src" -B "$dir/build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$dir/build" -j2 --target singc singc_runtime > /dev/null
# shellcheck disable=SC2086
"$dir/build/tools/singc" "$mech" ${SINGC_OPTIONS:-} -o "$dir/solver" > /dev/null
"$dir/solver" "$set" --sigma "$sigma" "$@" --out "$dir/boxes.json"
