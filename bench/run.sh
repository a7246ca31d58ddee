#!/bin/bash
# The benchmark of issue 5: compiles the examples with singc and runs the solver rows, printing
# one row per run (set, sigma, equations and variables, boxes, LPs, wall and CPU time, peak
# memory, threads) beside the paper's Table II, and the speed-up of the generated kernels
# over the runtime's generic evaluation (--generic), writing the rows to bench/results.csv.
#
#   bench/run.sh            the issue's rows: 2-DOF cspace at sigma 0.1, its sets at 0.01
#   bench/run.sh --quick    coarser sigmas (cspace 0.5, sets 0.1) that finish in minutes
#   bench/run.sh --threads N
#   bench/run.sh --keep DIR  also keep each run's result, as DIR/EXAMPLE_SET_SIGMA.json
#
# Needs a built tree (cmake --build build) and python3 (to read the JSON summaries).
set -euo pipefail
source "$(dirname "$0")/common.sh"

keep=""
cspace_sigma=0.1
set_sigma=0.01
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) cspace_sigma=0.5; set_sigma=0.1 ;;
    --keep) keep="$2"; shift ;;
    *) bench_option "$@"; shift $((bench_used - 1)) ;;
  esac
  shift
done

singc="$build/tools/singc"
bench_require "$singc"
bench_scratch
results=bench/results.csv
echo "row,set,sigma,equations,variables,solution_boxes,boxes_processed,lps,wall_s,cpu_s,peak_mb,threads,paper" > "$results"

# Paper, Table II (C implementation, 160-thread grid, sigma 0.01).
paper() {
  case "$1" in
    RI) echo "14903 boxes 12 s" ;;
    RO) echo "12773 boxes 12 s" ;;
    IO) echo "14906 boxes 14 s" ;;
    II) echo "13062 boxes 13 s" ;;
    *) echo "" ;;
  esac
}

compile() {  # compile EXAMPLE: time singc, build the solver
  local start end
  start=$(date +%s.%N)
  "$singc" "examples/$1.sym" -o "$work/$1_solver" 2>/dev/null
  end=$(date +%s.%N)
  printf '%-28s %-8s %s s\n' "singc $1" "" "$(python3 -c "print(round($end - $start, 2))")"
  echo "singc $1,compile,,,,,,,$(python3 -c "print(round($end - $start, 2))"),,,," >> "$results"
}

run() {  # run EXAMPLE SET SIGMA [extra args]
  local example=$1 set=$2 sigma=$3
  shift 3
  "$work/${example}_solver" "$set" --sigma "$sigma" --threads "$threads" "$@" \
    --format json --out "$work/out.json" 2>/dev/null
  local sizes
  sizes=$("$singc" --emit-equations "examples/$example.sym" |
    awk -v s="$set" '$1 == "system" && $2 == s":" {getline; print $3 "," $1}')
  [ "$set" = all ] && sizes=","
  python3 - "$work/out.json" "$example" "$set" "$sigma" "$sizes" "$(paper "$set")" >> "$results" <<'PY'
import json, sys
path, example, set_, sigma, sizes, paper = sys.argv[1:]
s = json.load(open(path))["summary"]
print(f"{example},{set_},{sigma},{sizes},{s['solution_boxes']},{s['boxes_processed']},"
      f"{s['lps_solved']},{s['seconds']:.2f},{s['cpu_seconds']:.2f},{s['peak_memory_mb']:.0f},"
      f"{s['threads']},{paper}")
PY
  if [ -n "$keep" ]; then
    mkdir -p "$keep"
    cp "$work/out.json" "$keep/${example}_${set}_${sigma}$(printf '%s' "$@" | tr -c 'a-zA-Z0-9' '_').json"
  fi
  tail -1 "$results" | awk -F, '{printf "%-14s %-7s %-6s eq %-4s var %-4s boxes %-7s processed %-8s LPs %-9s wall %-8s cpu %-8s %s MB  %s threads  paper: %s\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13}'
}

compile three_slider
compile planar_2dof
run three_slider all 0.005
run planar_2dof cspace "$cspace_sigma"
for set in RI RO IO II RPM IIM; do run planar_2dof "$set" "$set_sigma"; done
# What the generated kernels buy: the same run through the runtime's generic evaluation.
run planar_2dof RPM "$set_sigma"
kernels_cpu=$(tail -1 "$results" | cut -d, -f10)
run planar_2dof RPM "$set_sigma" --generic
generic_cpu=$(tail -1 "$results" | cut -d, -f10)
sed -i '$ s/^planar_2dof,RPM/planar_2dof generic,RPM/' "$results"
echo "speed-up of the generated kernels over the generic path (RPM, CPU time): $(python3 -c "print(round($generic_cpu / $kernels_cpu, 2))")"
echo "rows written to $results"
