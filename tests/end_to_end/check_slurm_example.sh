#!/bin/sh
# The SLURM example (examples/cluster/solve.slurm) without SLURM: `srun` is mpirun with 3 ranks,
# and `sbatch` runs the script it is given at once. With a wall time of 3 s, each job's solver
# stops after 1 s with a checkpoint and submits the next job; the last job's result must be the
# boxes of an uninterrupted run, and no checkpoint may be left.
#   check_slurm_example.sh SCRIPT MPIEXEC SOLVER WORK_DIR SET SIGMA
set -u
script=$1 mpiexec=$2 solver=$3 work=$4 set=$5 sigma=$6
rm -rf "$work" && mkdir -p "$work/bin" && cd "$work" || exit 1
fail() { echo "check_slurm_example: $*" >&2; exit 1; }
sorted() { tail -n +2 "$1" | sort; }

cat > bin/sbatch <<'SBATCH'
#!/bin/sh
# sbatch for the test: runs the job script now, with --export's variables.
for arg; do
  case $arg in
    --export=*) vars=${arg#--export=} ;;
    *) job=$arg ;;
  esac
done
IFS=,
for v in $vars; do [ "$v" = ALL ] || export "$v"; done
unset IFS
echo "sbatch: $job" >> sbatch.log
exec bash "$job"
SBATCH
chmod +x bin/sbatch

"$solver" "$set" --sigma "$sigma" --threads 2 --out whole.csv 2>/dev/null ||
  fail "the uninterrupted run failed"
PATH="$work/bin:$PATH" SRUN="$mpiexec -np 3 --oversubscribe --allow-run-as-root" \
  SOLVER="$solver" ARGS="$set --sigma $sigma" OUT=result.csv CHECKPOINT_INTERVAL=0.5 \
  WALL_SECONDS=3 MARGIN=2 MAX_JOBS=40 SLURM_CPUS_PER_TASK=1 SCRIPT="$script" \
  bash "$script" > jobs.log 2>&1 || fail "a job failed: $(cat jobs.log)"
jobs=$(grep -c "^job [0-9]*: stopped before the limit" jobs.log)
[ "$jobs" -ge 1 ] || fail "no job stopped before its limit: give the run more work: $(cat jobs.log)"
grep -q "done, result.csv is whole" jobs.log || fail "the last job did not finish: $(cat jobs.log)"
[ ! -e result.csv.checkpoint ] && [ ! -e result.csv.checkpoint.solutions ] ||
  fail "the checkpoint of a finished run is still there"
[ "$(sorted result.csv)" = "$(sorted whole.csv)" ] ||
  fail "after $jobs resubmissions, not the boxes of the uninterrupted run"
echo "check_slurm_example: $((jobs + 1)) jobs gave the $(sorted whole.csv | wc -l) boxes"
