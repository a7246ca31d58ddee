#!/bin/bash
# A/B of --refine-certified against another build's plain search (issue 19's targets): runs
# solver A plainly and solver B with --refine-certified, alternately, on each SET at SIGMA, and
# prints per run: build, set, solution boxes, boxes processed, LPs, wall seconds, certified or
# refined boxes; then compares the last two runs' sets both ways with bench/compare_sets.py at
# tolerance 0.03.
#
#   bench/refine_ab.sh SOLVER_A SOLVER_B SIGMA "SET..." [THREADS [REPEATS [EXTRA_B]]]
#
# SOLVER_A is usually a solver built from commit 8d6b184 (git worktree add DIR 8d6b184; build
# it; DIR/build/tools/singc MECH.sym -o A), SOLVER_B the same mechanism built now. EXTRA_B
# are more options for B (default --refine-certified). THREADS defaults to 2, REPEATS to 2.
# Needs python3.
set -euo pipefail

if [ "${1:-}" = -h ] || [ "${1:-}" = --help ]; then
  sed -n '2,13p' "$0"
  exit 0
fi
if [ $# -lt 4 ]; then
  sed -n '2,13p' "$0" >&2
  exit 2
fi
a=$1 b=$2 sigma=$3 sets=$4 threads=${5:-2} repeats=${6:-2} extra=${7:---refine-certified}
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

summary() {
  python3 - "$1" "$2" "$3" <<'PY'
import json, sys
path, build, set_ = sys.argv[1:]
s = json.load(open(path))["summary"]
extra = s.get("refined_boxes", s.get("certified_boxes", ""))
print(f"{build} {set_} {s['solution_boxes']} {s['boxes_processed']} {s['lps_solved']} "
      f"{s['seconds']:.2f} {extra}")
PY
}

for set in $sets; do
  for ((i = 0; i < repeats; ++i)); do
    "$a" "$set" --sigma "$sigma" --threads "$threads" --out "$dir/a.json" 2> /dev/null
    summary "$dir/a.json" A "$set"
    # shellcheck disable=SC2086
    "$b" "$set" --sigma "$sigma" --threads "$threads" $extra --out "$dir/b.json" 2> /dev/null
    summary "$dir/b.json" B "$set"
  done
  python3 "$here/compare_sets.py" --tolerance 0.03 "$dir/a.json" "$dir/b.json"
  python3 "$here/compare_sets.py" --tolerance 0.03 "$dir/b.json" "$dir/a.json"
done
