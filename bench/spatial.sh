#!/bin/bash
# The spatial examples of docs/results.md, each in its slice, with the link poses composed along
# the tree (singc's default) and with each link's rotation and origin as variables
# (singc --frames variables): one row per example, set and form, with the system's size
# (variables, of them auxiliary, and equations, from --emit-equations) and the run's boxes and
# time, written to bench/spatial.csv.
#
#   bench/spatial.sh [--threads N] [--build DIR]
#
# Needs a built tree (cmake --build build). Takes about ten minutes on 2 cores.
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
results=bench/spatial.csv
echo "example,slice,set,sigma,frames,variables,auxiliary,equations,boxes,processed,wall_s" > "$results"

orientation="--fix phi=2deg --fix theta=30deg --fix psi=87deg"
# example | slice (singc --fix ...) | set | sigma | solver options
rows=(
  "ur5e|--fix shoulder_pan=0 --fix wrist_3=0 --fix shoulder_lift=-1 --fix wrist_1=0.3|inverse|0.02|"
  "ur5e|--fix shoulder_pan=0 --fix wrist_3=0 --fix shoulder_lift=-1 --fix wrist_1=0.3|IO|0.02|"
  "stewart_gough_links|$orientation --fix x=10 --fix y=5|forward|0.1|"
  "stewart_gough_links|$orientation --fix x=4.180958478122484 --fix z=50|RPM|0.2|"
  "stewart_gough_links|$orientation --fix x=10 --fix y=5|cspace|0.5|"
  "rssr||all|0.01|"
  "three_rps|--fix P2=2 --fix P3=2.5|forward|0.05|"
  "three_rps|--fix P2=2 --fix P3=2.5|cspace|0.05|"
)

# "N variables, E equations, I inequalities, S squares, P products" of SET's system.
system_size() {
  awk -v set="$2" '$1 == "system" && $2 == set ":" { getline; print; exit }' "$1"
}

printf "%-20s %-8s %-6s %-10s %9s %6s %9s %9s %8s\n" example set sigma frames variables aux equations boxes wall_s
for row in "${rows[@]}"; do
  IFS='|' read -r example slice set sigma extra <<< "$row"
  for frames in composed variables; do
    solver="$work/${example}_$frames"
    # shellcheck disable=SC2086
    "$singc" "examples/$example.sym" $slice --frames "$frames" --emit-equations > "$solver.txt"
    # shellcheck disable=SC2086
    "$singc" "examples/$example.sym" $slice --frames "$frames" -o "$solver" 2> /dev/null
    size=$(system_size "$solver.txt" "${set/all/forward}")
    variables=$(echo "$size" | awk '{print $1}')
    equations=$(echo "$size" | awk '{print $3}')
    squares=$(echo "$size" | awk '{print $7}')
    products=$(echo "$size" | awk '{print $9}')
    auxiliary=$((squares + products))
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    summary=$("$solver" "$set" --sigma "$sigma" --threads "$threads" $extra --out /dev/null 2>&1 | tail -1)
    wall=$(echo "$(date +%s.%N) - $start" | bc)
    boxes=$(echo "$summary" | sed -n 's/.*: \([0-9]*\) \(solution \)\?boxes.*/\1/p' | head -1)
    processed=$(echo "$summary" | sed -n 's/.* \([0-9]*\) boxes processed.*/\1/p' | tail -1)
    printf "%-20s %-8s %-6s %-10s %9s %6s %9s %9s %8.2f\n" "$example" "$set" "$sigma" "$frames" \
      "$variables" "$auxiliary" "$equations" "$boxes" "$wall"
    echo "$example,\"$slice\",$set,$sigma,$frames,$variables,$auxiliary,$equations,$boxes,$processed,$wall" >> "$results"
  done
done
echo "rows written to $results"
