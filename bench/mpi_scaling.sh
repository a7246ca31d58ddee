#!/bin/bash
# Cluster runs measured on this machine (docs/performance.md, "Cluster runs"): the 2-DOF
# manipulator's C-space at sigma 0.1 on 1, 2, 4 and 8 ranks of one thread (oversubscribed past
# the cores), the cost of coordinated checkpoints at two intervals and their size, and the peak
# memory of a job whose result has over 10 million solution boxes (the 3-slider's C-space at
# sigma 1.6e-6, 1.3 GB of CSV, written to a scratch file and deleted), streamed without and
# with checkpoints. Prints markdown tables.
#
#   bench/mpi_scaling.sh [--build DIR] [--skip-memory] [--scratch DIR]
#
# Needs a Release build with SINGC_MPI (cmake --build build). About 10 minutes on 2 cores, of
# which the memory runs take 4; the scratch directory (default: a temporary one) needs 3 GB.
set -euo pipefail
source "$(dirname "$0")/common.sh"

memory=1
scratch=
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift ;;
    --skip-memory) memory=0 ;;
    --scratch) scratch="$2"; shift ;;
    -h|--help) bench_usage; exit 0 ;;
    *) echo "error: unknown option $1 (see bench/mpi_scaling.sh --help)" >&2; exit 2 ;;
  esac
  shift
done

arm="$build/tests/end_to_end/planar_2dof_solver"
slider="$build/tests/end_to_end/three_slider_solver"
bench_require "$arm" "$slider"
bench_scratch ${scratch:+-p "$scratch"}
mpirun=(mpirun --oversubscribe --allow-run-as-root)

# The fields of a summary line: solution boxes, wall s, CPU s, peak MB, messages, fewest and
# most boxes per rank (empty for one process).
summary() {
  sed -n 's/.*: \([0-9]*\) solution boxes, \([0-9]*\) boxes processed, [0-9]* LPs solved, \([0-9.]*\) s (\([0-9.]*\) s CPU, [0-9]* threads, \([0-9]*\) MB peak)\(.*\)/\1 \2 \3 \4 \5 \6/p' "$1" |
    awk '{ m = "-"; r = "-"; if (match($0, /[0-9]+ MPI messages/)) m = substr($0, RSTART, RLENGTH - 13);
           if (match($0, /[0-9]+ to [0-9]+ boxes processed per rank/)) r = substr($0, RSTART, RLENGTH - 25);
           print $1, $2, $3, $4, $5, m, r }'
}

# Wall time of a whole command (mpirun's start and end included).
timed() {
  local start end
  start=$(date +%s.%N)
  "$@"
  end=$(date +%s.%N)
  echo "$start $end" | awk '{ printf "%.2f", $2 - $1 }'
}

echo "## Scaling: planar_2dof_solver cspace --sigma 0.1 --threads 1, $(nproc) cores"
echo
echo "| ranks | wall (s) | search (s) | CPU (s) | solution boxes | messages (per box processed) | boxes per rank | peak (MB) |"
echo "|---|---|---|---|---|---|---|---|"
for ranks in 1 2 4 8; do
  for round in 1 2; do
    if [ "$ranks" = 1 ]; then
      wall=$(timed "$arm" cspace --sigma 0.1 --threads 1 --out "$work/r.csv" 2>"$work/err")
    else
      wall=$(timed "${mpirun[@]}" -np "$ranks" "$arm" cspace --sigma 0.1 --threads 1 --out "$work/r.csv" 2>"$work/err")
    fi
    read -r boxes processed search cpu peak messages per_rank <<<"$(summary "$work/err")"
    per_box=-
    [ "$messages" != - ] && per_box=$(awk -v m="$messages" -v p="$processed" 'BEGIN { printf "%.4f", m / p }')
    echo "| $ranks | $wall | $search | $cpu | $boxes | $messages ($per_box) | $per_rank | $peak |"
  done
done

echo
echo "## Checkpoints: mpirun -np 2 planar_2dof_solver cspace --sigma 0.1 --threads 1"
echo
echo "| checkpoint interval | wall (s) | search (s) | checkpoints | cost per checkpoint (ms) |"
echo "|---|---|---|---|---|"
baseline=
for interval in none 1 0.25; do
  for round in 1 2; do
    extra=()
    [ "$interval" != none ] && extra=(--checkpoint "$work/ck.json" --checkpoint-interval "$interval")
    wall=$(timed "${mpirun[@]}" -np 2 "$arm" cspace --sigma 0.1 --threads 1 --out "$work/r.csv" "${extra[@]}" 2>"$work/err")
    read -r _ _ search _ <<<"$(summary "$work/err")"
    if [ "$interval" = none ]; then
      baseline=${baseline:-$search}
      echo "| none | $wall | $search | 0 | |"
    else
      awk -v s="$search" -v b="$baseline" -v i="$interval" -v w="$wall" 'BEGIN {
        n = int(s / i); printf "| %s s | %s | %s | %d | %.1f |\n", i, w, s, n, (n > 0 ? 1000 * (s - b) / n : 0) }' 
    fi
  done
done
# The files of a checkpoint taken halfway: rank 1 killed after half the run.
"${mpirun[@]}" -np 2 sh -c 'if [ "$OMPI_COMM_WORLD_RANK" = 1 ]; then (sleep 3 && kill -9 $$) & fi; exec "$0" "$@"' \
  "$arm" cspace --sigma 0.1 --threads 1 --checkpoint "$work/half.json" --checkpoint-interval 0.5 \
  --out "$work/half.csv" >/dev/null 2>&1 || true
if [ -f "$work/half.json" ]; then
  python3 - "$work/half.json" <<'PY'
import json, os, sys
path = sys.argv[1]
d = json.load(open(path))
print(f"\nA checkpoint 3 s into the job (rank 1 then killed): {len(d['open'])} open boxes, "
      f"{d['solution_boxes']} solution boxes; {os.path.getsize(path)} bytes of JSON, "
      f"{os.path.getsize(path + '.solutions')} bytes of solution log.")
PY
fi

[ "$memory" = 1 ] || exit 0
echo
echo "## Memory: mpirun -np 2 three_slider_solver cspace --sigma 1.6e-6 --threads 1"
echo
echo "| checkpoints | solution boxes | search (s) | peak of the largest rank (MB) | boxes per rank | result file |"
echo "|---|---|---|---|---|---|"
for checkpoints in no every 10 s; do
  [ "$checkpoints" = s ] && continue
  extra=()
  [ "$checkpoints" = every ] && extra=(--checkpoint "$work/big.json" --checkpoint-interval 10)
  "${mpirun[@]}" -np 2 "$slider" cspace --sigma 1.6e-6 --threads 1 --out "$work/big.csv" "${extra[@]}" 2>"$work/err"
  read -r boxes _ search _ peak _ per_rank <<<"$(summary "$work/err")"
  size=$(stat -c %s "$work/big.csv")
  label=$([ "$checkpoints" = every ] && echo "every 10 s" || echo none)
  echo "| $label | $boxes | $search | $peak | $per_rank | $size bytes |"
  rm -f "$work/big.csv"
done
