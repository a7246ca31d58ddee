#!/bin/bash
# Pieces and aspects at two sigmas (docs/singularities.md): the 2-DOF manipulator's IO curves
# with --components at sigma 0.02 and 0.01 (the count should not change), and the aspects of
# the 2R arm and the crank-rocker at sigma 0.1 and 0.05; prints each run's count and time.
#
#   bench/components.sh [--threads N] [--build DIR]
#
# Needs a built tree (cmake --build build, Release). Takes about a minute on 2 cores.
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

# The distinct ids (>= 0) of a result's last column.
count() { tail -n +2 "$1" | awk -F, '$NF >= 0 { print $NF }' | sort -u | wc -l; }

# example | set and its options | sigmas
rows=("planar_2dof|IO --components|0.02 0.01"
      "arm2R|aspects|0.1 0.05"
      "four_bar|aspects --aspects-of inverse|0.1 0.05")
printf "%-12s %-32s %-6s %8s %8s %8s\n" example run sigma boxes pieces "wall s"
for row in "${rows[@]}"; do
  IFS='|' read -r example args sigmas <<< "$row"
  solver="$work/$example"
  "$singc" "examples/$example.sym" -o "$solver" 2> /dev/null
  for sigma in $sigmas; do
    # shellcheck disable=SC2086
    summary=$("$solver" $args --sigma "$sigma" --threads "$threads" --out "$work/out.csv" 2>&1 >/dev/null | tail -1)
    seconds=$(grep -oE '[0-9]+\.[0-9]+ s' <<< "$summary" | head -1 | cut -d' ' -f1)  # the wall time, before the CPU time
    boxes=$(($(wc -l < "$work/out.csv") - 1))
    printf "%-12s %-32s %-6s %8s %8s %8s\n" "$example" "$args" "$sigma" "$boxes" "$(count "$work/out.csv")" "$seconds"
  done
done
