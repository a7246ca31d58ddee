#!/bin/bash
# The default search against commit 8d6b184's (issue 34's benchmark): the 2-DOF manipulator's
# RI, RO, II and IO at sigma 0.01, the 3-slider's C-space at 1e-4 and the Stewart-Gough
# orientation slice's J at sigma 0.5, each solver built by either singc, run alternately with
# no flags; one line per run (build, row, solution boxes, boxes processed, LPs, seconds, peak
# MB), then per row the median seconds of each, their ratio, and whether each set lies within
# sigma of the other both ways (bench/compare_sets.py; for the 2-DOF sets 0.03, as
# docs/results.md explains).
#
#   bench/speed.sh [--base-singc PATH] [--repeats N] [--only ROW] [--threads N] [--build DIR]
#
# --base-singc: a singc built from 8d6b184 (git worktree add DIR 8d6b184; cmake -S DIR -B
# DIR/build; cmake --build DIR/build --target singc); without it one is built in the scratch
# folder (about 8 minutes on 2 cores). --repeats defaults to 3, --threads to 2. --only runs the
# rows whose name contains ROW (e.g. 2dof, sg). Needs a built tree and python3. With --only
# 2dof --repeats 2 it took 3 minutes here, every row with --repeats 2 about 10 minutes (the
# Stewart-Gough row's two comparisons of 800000 boxes about a minute each).
set -euo pipefail
source "$(dirname "$0")/common.sh"
threads=2
repeats=3
base_singc=""
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --base-singc) base_singc="${2:?--base-singc needs a path}"; shift ;;
    --repeats) repeats="${2:?--repeats needs a number}"; shift ;;
    --only) only="${2:?--only needs a row name}"; shift ;;
    *) bench_option "$@"; shift $((bench_used - 1)) ;;
  esac
  shift
done

singc="$build/tools/singc"
bench_require "$singc"
bench_scratch
if [ -z "$base_singc" ]; then
  echo "building singc at 8d6b184 in $work/base (pass --base-singc to reuse one)" >&2
  git worktree add -q "$work/base" 8d6b184
  trap 'git worktree remove --force "$work/base"; rm -rf "$work"' EXIT
  cmake -S "$work/base" -B "$work/base/build" -DCMAKE_BUILD_TYPE=Release > "$work/base.log"
  cmake --build "$work/base/build" --target singc -j "$(nproc)" >> "$work/base.log"
  base_singc="$work/base/build/tools/singc"
fi
bench_require "$base_singc"

orientation="--fix phi=2deg --fix theta=30deg --fix psi=87deg"
# row | example (the Stewart-Gough platform compiled in its slice) | set | sigma | compare tolerance
rows=(
  "2dof_RI|planar_2dof|RI|0.01|0.03"
  "2dof_RO|planar_2dof|RO|0.01|0.03"
  "2dof_II|planar_2dof|II|0.01|0.03"
  "2dof_IO|planar_2dof|IO|0.01|0.03"
  "3slider_cspace|three_slider|cspace|1e-4|1e-4"
  "sg_slice_J|stewart_gough|J|0.5|0.5"
)

for build_name in base new; do
  compiler=$singc
  [ "$build_name" = base ] && compiler=$base_singc
  for example in planar_2dof three_slider stewart_gough; do
    extra=""
    [ "$example" = stewart_gough ] && extra=$orientation
    # shellcheck disable=SC2086
    "$compiler" "examples/$example.sym" $extra -o "$work/${build_name}_$example" \
      > "$work/compile.log" 2>&1 || { cat "$work/compile.log" >&2; exit 1; }
  done
done

summary() {
  python3 - "$@" <<'PY'
import json, sys
path, build, row = sys.argv[1:]
s = json.load(open(path))["summary"]
print(f"{build} {row} {s['solution_boxes']} {s['boxes_processed']} {s['lps_solved']} "
      f"{s['seconds']:.2f} {s.get('peak_memory_mb', '')}")
PY
}

printf "%-5s %-15s %9s %9s %9s %8s %5s\n" build row boxes processed LPs seconds MB
for row in "${rows[@]}"; do
  IFS='|' read -r name example set sigma tolerance <<< "$row"
  [ -n "$only" ] && [[ "$name" != *"$only"* ]] && continue
  : > "$work/$name.times"
  for ((i = 0; i < repeats; ++i)); do
    for build_name in base new; do
      "$work/${build_name}_$example" "$set" --sigma "$sigma" --threads "$threads" \
        --format json --out "$work/$name.$build_name.json" 2> /dev/null
      summary "$work/$name.$build_name.json" "$build_name" "$name" | tee -a "$work/$name.times"
    done
  done
  python3 - "$work/$name.times" "$name" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
median = {b: statistics.median(float(r[5]) for r in rows if r[0] == b) for b in ("base", "new")}
print(f"{sys.argv[2]}: median {median['base']:.2f} s against {median['new']:.2f} s, "
      f"{median['base'] / median['new']:.2f} times faster")
PY
  python3 bench/compare_sets.py --tolerance "$tolerance" "$work/$name.base.json" "$work/$name.new.json"
  python3 bench/compare_sets.py --tolerance "$tolerance" "$work/$name.new.json" "$work/$name.base.json"
done
