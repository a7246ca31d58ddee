#!/bin/bash
# The workspace boundaries of docs/results.md: the limited 3R arm (examples/arm3R.sym) and the
# 3-RPR at a fixed orientation (examples/three_rpr.sym --fix platform=0), each run RUNS times;
# prints the boxes, boxes processed and LPs of a run and the wall times of all (median first).
#
#   bench/workspace.sh [--threads N] [--runs RUNS] [--build DIR]
#
# Needs a built tree (cmake --build build, Release). Takes about a minute on 2 cores.
set -euo pipefail
source "$(dirname "$0")/common.sh"

runs=5
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift ;;
    *) bench_option "$@"; shift $((bench_used - 1)) ;;
  esac
  shift
done

singc="$build/tools/singc"
bench_require "$singc"
bench_scratch

# example | slice (singc --fix ...) | sigma
rows=("arm3R||0.05" "three_rpr|--fix platform=0|0.05")
printf "%-10s %-6s %8s %10s %10s  %s\n" example sigma boxes processed LPs "wall s (median, then each run)"
for row in "${rows[@]}"; do
  IFS='|' read -r example slice sigma <<< "$row"
  solver="$work/$example"
  # shellcheck disable=SC2086
  "$singc" "examples/$example.sym" $slice -o "$solver" 2> /dev/null
  times=()
  for ((k = 0; k < runs; ++k)); do
    summary=$("$solver" workspace --sigma "$sigma" --threads "$threads" --out "$work/boxes.csv" 2>&1 >/dev/null | tail -1)
    times+=("$(sed -E 's/.* LPs solved, ([0-9.]+) s .*/\1/' <<< "$summary")")
  done
  read -r boxes processed lps <<< "$(sed -E 's/workspace: ([0-9]+) solution boxes, ([0-9]+) boxes processed, ([0-9]+) LPs.*/\1 \2 \3/' <<< "$summary")"
  median=$(printf "%s\n" "${times[@]}" | sort -g | sed -n "$(( (runs + 1) / 2 ))p")
  printf "%-10s %-6s %8s %10s %10s  %s (%s)\n" "$example" "$sigma" "$boxes" "$processed" "$lps" "$median" "${times[*]}"
done
