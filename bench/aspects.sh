#!/bin/bash
# The aspects, path and clearance figures of docs/singularities.md: the UR5e's aspects
# (shoulder_pan and wrist_3 fixed, a 4-D torus of joint angles) at sigma 0.2 and 0.1, whose
# count is 8, a path in one of them, and its clearance at one configuration at sigma 0.01;
# Innocenti and Parenti-Castelli's 3-RPR (leg 1 held) at sigma 0.05: its 2 aspects and a path
# between two assembly modes of one pair of leg lengths; Wenger's orthogonal 3R at sigma 0.1
# and 0.05 (2 aspects); prints each run's summary and wall
# time.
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
{ time "$solver" path --sigma 0.2 --threads "$threads" --progress=none \
    --from shoulder_lift=-1,elbow=1.2,wrist_1=0.3,wrist_2=0.4 \
    --to shoulder_lift=-2,elbow=2.5,wrist_1=-1,wrist_2=2.5 --out "$work/path.csv"; } 2>&1 |
  sed "s/^/ur5e path sigma 0.2: /"
{ time "$solver" clearance --sigma 0.01 --at shoulder_lift=-1,elbow=1.2,wrist_1=0.3,wrist_2=0.4; } \
  2>&1 | sed "s/^/ur5e clearance: /"

rpr="$work/innocenti_3rpr"
"$singc" tests/end_to_end/mechanisms/innocenti_3rpr.sym --fix P1=14.98 -o "$rpr" 2> /dev/null
{ time "$rpr" aspects --sigma 0.05 --threads "$threads" --progress=none --out "$work/rpr.csv"; } \
  2>&1 | sed "s/^/3-RPR aspects sigma 0.05: /"
{ time "$rpr" path --sigma 0.05 --threads "$threads" --progress=none \
    --from P2=15.38,P3=12,leg1=2.19,platform=-0.99 --to P2=15.38,P3=12,leg1=-0.09,platform=1.0 \
    --out "$work/rpr_path.csv"; } 2>&1 | sed "s/^/3-RPR path sigma 0.05: /"

wenger="$work/wenger_3r"
"$singc" tests/end_to_end/mechanisms/wenger_3r.sym -o "$wenger" 2> /dev/null
for sigma in 0.1 0.05; do
  { time "$wenger" aspects --sigma "$sigma" --threads "$threads" --progress=none \
      --out "$work/wenger.csv"; } 2>&1 | sed "s/^/Wenger 3R aspects sigma $sigma: /"
done
