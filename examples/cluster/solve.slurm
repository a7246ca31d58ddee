#!/bin/bash
# A singc solver on a SLURM cluster, for runs longer than one job's wall-time limit: each job
# runs the solver on every node, stops it before the limit (it writes a last checkpoint),
# and submits the next job, which resumes the checkpoint, until the result is whole.
#
#   cp examples/cluster/solve.slurm . && sbatch solve.slurm
#
# Set the #SBATCH lines and the variables below for your cluster and your run. WALL_SECONDS
# must match --time; the solver stops MARGIN seconds before it (checkpoints of a large job
# take seconds; docs/performance.md has measured ones). Should the job be killed anyway (a
# node fails), the checkpoint of at most CHECKPOINT_INTERVAL seconds ago survives: submit the
# script again and it resumes from there.
#SBATCH --job-name=singc
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=04:00:00
#SBATCH --output=singc-%j.log
# SIGTERM to every rank 120 s before the limit, should --time-limit not have stopped it yet.
#SBATCH --signal=TERM@120
set -u

SOLVER=${SOLVER:-./stewart_gough_solver}   # made by `singc mech.sym -o stewart_gough_solver`
ARGS=${ARGS:-cspace --sigma 0.02 --fix theta=0 --fix phi=0 --fix psi=0}
OUT=${OUT:-result.csv}
CHECKPOINT=${CHECKPOINT:-$OUT.checkpoint}
CHECKPOINT_INTERVAL=${CHECKPOINT_INTERVAL:-600}
WALL_SECONDS=${WALL_SECONDS:-14400}   # --time above, in seconds
MARGIN=${MARGIN:-300}
MAX_JOBS=${MAX_JOBS:-20}   # jobs at most, against a run that never ends
JOB_NUMBER=${JOB_NUMBER:-1}
# How to start the ranks: srun, or for example `srun --mpi=pmix` where the site asks for it.
SRUN=${SRUN:-srun}
# This script, to submit again: SLURM runs a copy of it, so ask SLURM where the original is.
if [ -z "${SCRIPT:-}" ]; then
  SCRIPT=$(scontrol show job "${SLURM_JOB_ID:-}" 2>/dev/null | sed -n 's/^ *Command=//p')
  [ -n "$SCRIPT" ] || SCRIPT=$0
fi

resume=()
if [ -f "$CHECKPOINT" ]; then
  resume=(--resume "$CHECKPOINT")
  echo "job $JOB_NUMBER: resuming $CHECKPOINT"
fi

# One rank per task, each with the task's cores as worker threads.
$SRUN "$SOLVER" $ARGS --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT" \
  --checkpoint "$CHECKPOINT" --checkpoint-interval "$CHECKPOINT_INTERVAL" \
  --time-limit $((WALL_SECONDS - MARGIN)) "${resume[@]}"
status=$?

# 0: the result is whole (the solver removed its checkpoint). 3: stopped early by the time
# limit or a signal, with a checkpoint to continue from. Anything else: a failure, left for a
# person to look at (the last checkpoint is still there).
if [ "$status" -eq 3 ] && [ -f "$CHECKPOINT" ]; then
  if [ "$JOB_NUMBER" -ge "$MAX_JOBS" ]; then
    echo "job $JOB_NUMBER: not whole after $MAX_JOBS jobs; resubmit to go on" >&2
    exit 3
  fi
  echo "job $JOB_NUMBER: stopped before the limit; submitting job $((JOB_NUMBER + 1))"
  sbatch --export=ALL,JOB_NUMBER=$((JOB_NUMBER + 1)) "$SCRIPT"
  exit 0
fi
[ "$status" -eq 0 ] && echo "job $JOB_NUMBER: done, $OUT is whole"
exit "$status"
