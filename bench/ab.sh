#!/bin/bash
# A/B timing of two runtime builds: runs one solver alternately with the runtime library of
# build A and of build B (by LD_LIBRARY_PATH), so that both see the same minutes of a machine
# whose speed drifts, and prints one line per run: build, set, solution boxes, boxes
# processed, LPs, wall seconds.
#
#   bench/ab.sh SOLVER LIB_DIR_A LIB_DIR_B SET SIGMA [THREADS [REPEATS]]
#
# A LIB_DIR holds a copy of build/runtime/libsingc_runtime.so*, taken after building that
# commit (cp -a build/runtime/libsingc_runtime.so* DIR/). THREADS defaults to 2, REPEATS to 3.
# The solvers singc builds find their runtime by RUNPATH, which LD_LIBRARY_PATH overrides.
# Needs python3 (to read the JSON summaries).
set -euo pipefail

if [ "${1:-}" = -h ] || [ "${1:-}" = --help ]; then
  sed -n '2,12p' "$0"
  exit 0
fi
if [ $# -lt 5 ]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
solver=$1 a=$2 b=$3 set=$4 sigma=$5 threads=${6:-2} repeats=${7:-3}
for dir in "$a" "$b"; do
  ls "$dir"/libsingc_runtime.so* > /dev/null 2>&1 ||
    { echo "error: no libsingc_runtime.so in $dir" >&2; exit 2; }
done
out=$(mktemp --suffix=.json)
trap 'rm -f "$out"' EXIT

for ((i = 0; i < repeats; ++i)); do
  for dir in "$a" "$b"; do
    LD_LIBRARY_PATH="$dir" "$solver" "$set" --sigma "$sigma" --threads "$threads" \
      --format json --out "$out" 2>/dev/null
    python3 - "$out" "$dir" "$set" <<'PY'
import json, sys
path, build, set_ = sys.argv[1:]
s = json.load(open(path))["summary"]
print(f"{build} {set_} {s['solution_boxes']} {s['boxes_processed']} {s['lps_solved']} "
      f"{s['seconds']:.2f}")
PY
  done
done
