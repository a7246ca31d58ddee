#!/bin/bash
# The ik and cuspidal figures of docs/singularities.md: Wenger's orthogonal 3R (cuspidal) at
# sigma 0.1, a witness from seed 1, and the configurations of one pose at sigma 0.05; the
# elbow 3R without offsets (not cuspidal) over 1000 poses at sigma 0.1 and 0.05, with the share
# of its configurations located in an aspect; two 6R arms with the tool's frame as the pose
# (singc --frames variables): Wenger's 3R with a spherical wrist (cuspidal) and the UR5e from
# its DH table over 100 poses, with the configurations found per pose; the set cusp of
# Wenger's 3R, of a 3R drawn at random (with its cuspidal run over 200 poses) and of the elbow
# 3R. Prints each run's summary and wall time.
#
#   bench/cuspidal.sh [--threads N] [--build DIR]
#
# Needs a built tree (cmake --build build, Release) and python3. Takes about 5 minutes on 2
# cores, most of it the UR5e's 100 poses.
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
TIMEFORMAT="wall %R s"

wenger="$work/wenger_3r"
"$singc" tests/end_to_end/mechanisms/wenger_3r.sym -o "$wenger" 2> /dev/null
{ time "$wenger" cuspidal --sigma 0.1 --seed 1 --threads "$threads" --progress=none \
    --out "$work/wenger.json"; } 2>&1 | sed "s/^/Wenger 3R cuspidal sigma 0.1: /"
{ time "$wenger" ik --sigma 0.05 --at E.x=1,E.y=2,E.z=0.5 --threads "$threads" \
    --progress=none --out "$work/wenger_ik.csv"; } 2>&1 | sed "s/^/Wenger 3R ik sigma 0.05: /"

{ time "$wenger" cusp --sigma 0.01 --threads "$threads" --progress=none \
    --out "$work/wenger_cusp.csv"; } 2>&1 | sed "s/^/Wenger 3R cusp sigma 0.01: /"

generic="$work/generic_3r"
"$singc" tests/end_to_end/mechanisms/generic_3r.sym -o "$generic" 2> /dev/null
{ time "$generic" cusp --sigma 0.05 --threads "$threads" --progress=none \
    --out "$work/generic_cusp.csv"; } 2>&1 | sed "s/^/random 3R cusp sigma 0.05: /"
{ time "$generic" cuspidal --sigma 0.1 --poses 200 --threads "$threads" --progress=none \
    --out "$work/generic.json" || [ $? -eq 5 ]; } 2>&1 | sed "s/^/random 3R cuspidal sigma 0.1: /"
python3 - "$work/generic.json" <<'PY'
import collections, json, sys
r = json.load(open(sys.argv[1]))
counts = collections.Counter(len(p["configurations"]) for p in r["poses_without_witness"])
print(f"random 3R cuspidal: {len(r['poses_without_witness'])} poses, configurations per pose "
      f"{dict(sorted(counts.items()))}, cusp boxes {len(r['cusp_points']['boxes'])}")
PY

elbow="$work/elbow_3r"
"$singc" tests/end_to_end/mechanisms/elbow_3r.sym -o "$elbow" 2> /dev/null
{ time "$elbow" cusp --sigma 0.1 --threads "$threads" --progress=none \
    --out "$work/elbow_cusp.csv"; } 2>&1 | sed "s/^/elbow 3R cusp sigma 0.1: /"
for sigma in 0.1 0.05; do
  { time "$elbow" cuspidal --sigma "$sigma" --poses 1000 --seed 7 --threads "$threads" \
      --progress=none --out "$work/elbow.json" || [ $? -eq 5 ]; } 2>&1 |
    sed "s/^/elbow 3R cuspidal sigma $sigma: /"
  python3 - "$work/elbow.json" "$sigma" <<'PY'
import json, sys
poses = json.load(open(sys.argv[1]))["poses_without_witness"]
located = sum(a >= 0 for p in poses for a in p["aspects"])
total = sum(len(p["aspects"]) for p in poses)
whole = sum(all(a >= 0 for a in p["aspects"]) for p in poses)
print(f"elbow 3R cuspidal sigma {sys.argv[2]}: {located} of {total} configurations located, "
      f"{whole} of {len(poses)} poses with every one located")
PY
done

wenger6="$work/wenger_6r"
"$singc" tests/end_to_end/mechanisms/wenger_6r.sym --frames variables -o "$wenger6" 2> /dev/null
{ time "$wenger6" cuspidal --seed 1 --threads "$threads" --progress=none \
    --out "$work/wenger6.json" > /dev/null; } 2>&1 | sed "s/^/Wenger 6R cuspidal: /"
python3 - "$work/wenger6.json" <<'PY'
import json, sys
w = json.load(open(sys.argv[1]))
print(f"Wenger 6R cuspidal: witness {w['cuspidal']} at pose {len(w['poses_without_witness']) + 1}, "
      f"a path of {len(w['path'])} waypoints")
PY

ur="$work/ur5e_frames"
"$singc" examples/ur5e.sym --frames variables -o "$ur" 2> /dev/null
{ time "$ur" cuspidal --poses 100 --seed 1 --threads "$threads" --progress=none \
    --out "$work/ur5e.json" > /dev/null || [ $? -eq 5 ]; } 2>&1 | sed "s/^/UR5e cuspidal: /"
python3 - "$work/ur5e.json" <<'PY'
import collections, json, sys
r = json.load(open(sys.argv[1]))
counts = collections.Counter(len(p["configurations"]) for p in r["poses_without_witness"])
print(f"UR5e cuspidal: witness {r['cuspidal']}, {len(r['poses_without_witness'])} poses, "
      f"configurations per pose {dict(sorted(counts.items()))}, "
      f"{r['poses_not_proven']} with one not certified")
PY
