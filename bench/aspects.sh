#!/bin/bash
# The aspects and clearance figures of docs/singularities.md: the UR5e's aspects (shoulder_pan
# and wrist_3 fixed, a 4-D torus of joint angles) at sigma 0.2 and 0.1, whose count is 8, and
# its clearance at one configuration at sigma 0.01; prints each run's summary and wall time.
#
#   bench/aspects.sh [--threads N] [--build DIR]
#
# Needs a built tree (cmake --build build, Release). Takes about 5 minutes on 2 cores; the
# sigma 0.1 result file is about 1.9 GB (written to the scratch folder, then removed).
set -euo pipefail
source "$(dirname "$0")/common.sh"

while [ $# -gt 0 ]; do
  case "$1" in
    *) bench_option "$@"; shift $((bench_used - 1)) ;;
  esac
  shift
done

singc="$build/tools/singc"
bench_require "$singc"
bench_scratch

solver="$work/ur5e"
"$singc" examples/ur5e.sym --fix shoulder_pan=0 --fix wrist_3=0 -o "$solver" 2> /dev/null
TIMEFORMAT="wall %R s"
for sigma in 0.2 0.1; do
  { time "$solver" aspects --sigma "$sigma" --threads "$threads" --progress=none \
      --out "$work/aspects.csv"; } 2>&1 | sed "s/^/ur5e aspects sigma $sigma: /"
  rm -f "$work/aspects.csv"
done
{ time "$solver" clearance --sigma 0.01 --at shoulder_lift=-1,elbow=1.2,wrist_1=0.3,wrist_2=0.4; } \
  2>&1 | sed "s/^/ur5e clearance: /"
