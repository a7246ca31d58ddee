#!/bin/sh
# SIGINT and SIGTERM stop a run cleanly: exit code 3, a whole JSON result marked incomplete,
# and a checkpoint from which --resume reaches the boxes of an uninterrupted run.
#   check_signals.sh SOLVER WORK_DIR SET SIGMA
set -u
solver=$1 work=$2 set=$3 sigma=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "check_signals: $*" >&2; exit 1; }
sorted() { tail -n +2 "$1" | sort; }

"$solver" "$set" --sigma "$sigma" --threads 2 --out "$work/whole.csv" 2>/dev/null ||
  fail "the uninterrupted run failed"
for signal in INT TERM; do
  "$solver" "$set" --sigma "$sigma" --threads 2 --checkpoint "$work/$signal.ck.json" \
    --out "$work/$signal.partial.json" 2>"$work/$signal.err" &
  pid=$!
  sleep 0.5  # early in the run (seconds on 2 cores), after its handlers are in place
  kill -s "$signal" "$pid"
  wait "$pid"
  status=$?
  [ "$status" -eq 3 ] || fail "SIG$signal: exit code $status, expected 3 (incomplete)"
  python3 -c "import json, sys; d = json.load(open(sys.argv[1])); sys.exit(d['complete'] is not False)" \
    "$work/$signal.partial.json" || fail "SIG$signal: the result is not a whole JSON file marked incomplete"
  [ -f "$work/$signal.ck.json" ] || fail "SIG$signal: no checkpoint written"
  "$solver" "$set" --sigma "$sigma" --threads 2 --resume "$work/$signal.ck.json" \
    --out "$work/$signal.resumed.csv" 2>/dev/null || fail "SIG$signal: the resumed run failed"
  [ "$(sorted "$work/$signal.resumed.csv")" = "$(sorted "$work/whole.csv")" ] ||
    fail "SIG$signal: resumed, not the boxes of the uninterrupted run"
done
echo "check_signals: SIGINT and SIGTERM runs stopped with exit code 3 and resumed to $(sorted "$work/whole.csv" | wc -l) boxes"
