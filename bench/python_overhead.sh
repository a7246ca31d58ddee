#!/bin/bash
# The Python path against the solver binary on the 2-DOF manipulator's RI at sigma 0.02
# (docs/python.md): RUNS alternated runs of each, 2 threads, wall time of the binary's whole run
# (writing its CSV) and of Mechanism.solve() (the model compiled and cached before).
#
#   bench/python_overhead.sh [--runs RUNS] [--build DIR] [--python PYTHON]
#
# Needs a built tree with the Python module (cmake --build build, Release).
set -euo pipefail
source "$(dirname "$0")/common.sh"

runs=5
python=/usr/bin/python3
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift ;;
    --python) python="$2"; shift ;;
    *) bench_option "$@"; shift $((bench_used - 1)) ;;
  esac
  shift
done

bench_scratch
"$build/tools/singc" examples/planar_2dof.sym -o "$work/solver" 2> /dev/null
export PYTHONPATH="$build/python"
"$python" -c "import singc; singc.compile('examples/planar_2dof.sym')"  # build the model once

binary=() in_python=()
for ((k = 0; k < runs; ++k)); do
  start=$(date +%s%N)
  "$work/solver" RI --sigma 0.02 --threads 2 --out "$work/ri.csv" 2> /dev/null
  ms=$((($(date +%s%N) - start) / 1000000))
  binary+=("$((ms / 1000)).$(printf %03d $((ms % 1000)))")
  in_python+=("$("$python" -c "
import time, singc
m = singc.compile('examples/planar_2dof.sym')
start = time.perf_counter()
r = m.solve('RI', sigma=0.02, threads=2)
print(f'{time.perf_counter() - start:.3f}')
assert r.complete")")
done
median() { printf "%s\n" "$@" | sort -g | sed -n "$(( ($# + 1) / 2 ))p"; }
boxes=$(($(wc -l < "$work/ri.csv") - 1))
printf "RI --sigma 0.02, %s boxes, 2 threads, %s runs each\n" "$boxes" "$runs"
printf "binary: median %.2f s (%s)\n" "$(median "${binary[@]}")" "${binary[*]}"
printf "python: median %.2f s (%s)\n" "$(median "${in_python[@]}")" "${in_python[*]}"
