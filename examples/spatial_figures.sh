#!/bin/sh
# The spatial examples' runs and pictures of docs/results.md: every set of the UR5e (from
# ur5e.sym and from ur5e.urdf), the RSSR
# and the 3-RPS in their slices, the Stewart-Gough links form on lines of its
# constant-orientation slice beside the matrix form, each solver's summary line printed as it
# finishes. Not part of the test suite (about five minutes on 2 cores).
#
#   examples/spatial_figures.sh [BUILD_DIR [OUT_DIR]]
#
# BUILD_DIR defaults to build/ (singc and singplot are built there if missing), OUT_DIR to
# figures/.
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
out=${2:-figures}
mkdir -p "$out"
out=$(cd "$out" && pwd)

cmake --build "$build" --target singc singplot
singc="$build/tools/singc"
singplot="$build/tools/singplot/singplot"
sets="cspace forward inverse RI RO II IO RPM IIM all"

# run SOLVER SET SIGMA NAME [OPTIONS]: one set, its summary line on stdout.
run() {
  solver=$1 set=$2 sigma=$3 name=$4
  shift 4
  printf '%s %s --sigma %s %s: ' "$(basename "$solver")" "$set" "$sigma" "$*"
  "$solver" "$set" --sigma "$sigma" "$@" --out "$out/$name.csv" 2>&1 | tail -1
}

# The UR5e in the slice of issue 16: elbow and wrist_2 free.
"$singc" "$root/examples/ur5e.sym" --fix shoulder_pan=0 --fix wrist_3=0 --fix shoulder_lift=-1 \
  --fix wrist_1=0.3 -o "$out/ur5e_slice"
for set in $sets; do
  sigma=0.02
  [ "$set" = cspace ] && sigma=0.1
  run "$out/ur5e_slice" "$set" "$sigma" "ur5e_$set"
done
"$singplot" "$out/ur5e_all.csv" --axes elbow,wrist_2 --angles elbow,wrist_2 --degrees \
  --title "UR5e, shoulder_pan = 0, shoulder_lift = -1, wrist_1 = 0.3, wrist_3 = 0" \
  -o "$out/ur5e_slice_all.png"

# The UR5e read from examples/ur5e.urdf, in another slice: shoulder_lift and elbow free.
"$singc" "$root/examples/ur5e.urdf" --tip tool0 --fix shoulder_pan=0 --fix wrist_3=0 \
  --fix wrist_1=0.3 --fix wrist_2=0.4 -o "$out/ur5e_urdf_lift"
for set in $sets; do
  sigma=0.02
  [ "$set" = cspace ] && sigma=0.1
  run "$out/ur5e_urdf_lift" "$set" "$sigma" "ur5e_urdf_$set"
done
"$singplot" "$out/ur5e_urdf_all.csv" --axes shoulder_lift,elbow --angles shoulder_lift,elbow \
  --degrees --title "UR5e from its URDF, shoulder_pan = 0, wrist_1 = 0.3, wrist_2 = 0.4, wrist_3 = 0" \
  -o "$out/ur5e_urdf_lift_all.png"

# The RSSR, whole: its C-space is a curve on the torus (A, R).
"$singc" "$root/examples/rssr.sym" -o "$out/rssr_solver"
for set in $sets; do run "$out/rssr_solver" "$set" 0.01 "rssr_$set"; done
"$singplot" "$out/rssr_cspace.csv" "$out/rssr_all.csv" --axes A,R --angles A,R --degrees \
  --min-box 5 --title "RSSR: C-space and singularities" -o "$out/rssr_all.png"

# The 3-RPS with legs 2 and 3 at 2 and 2.5: a curve, the platform's pose along leg 1's length.
"$singc" "$root/examples/three_rps.sym" --fix P2=2 --fix P3=2.5 -o "$out/three_rps_slice"
for set in $sets; do run "$out/three_rps_slice" "$set" 0.01 "three_rps_$set"; done
"$singplot" "$out/three_rps_cspace.csv" "$out/three_rps_all.csv" --axes P1,z,theta \
  --angles theta --degrees --min-box 5 --title "3-RPS, P2 = 2, P3 = 2.5" \
  -o "$out/three_rps_slice_all.png"

# The Stewart-Gough platform at constant orientation, on lines of positions: links form and
# matrix form.
fix="--fix phi=2deg --fix theta=30deg --fix psi=87deg"
# shellcheck disable=SC2086
"$singc" "$root/examples/stewart_gough_links.sym" $fix --fix x=10 --fix y=5 -o "$out/sg_links_z"
# shellcheck disable=SC2086
"$singc" "$root/examples/stewart_gough.sym" $fix --fix x=10 --fix y=5 -o "$out/sg_matrix_z"
for line in "10 5" "-20 30" "30 -25"; do
  set -- $line
  run "$out/sg_links_z" forward 0.1 "sg_links_z_$1_$2" --param x="$1" --param y="$2"
  run "$out/sg_matrix_z" J 0.1 "sg_matrix_z_$1_$2" --param x="$1" --param y="$2"
done
# Through leg 1's vertical (its RPM): x and y where platform point 1 is above base point 1.
x1=4.180958478122484
# In full (--legs full): the picture shows the circle of U1.1 at the lock, which the reduced
# legs have no angle for.
# shellcheck disable=SC2086
"$singc" "$root/examples/stewart_gough_links.sym" $fix --fix x=$x1 --fix z=50 --legs full \
  -o "$out/sg_links_y"
# shellcheck disable=SC2086
"$singc" "$root/examples/stewart_gough.sym" $fix --fix x=$x1 --fix z=50 -o "$out/sg_matrix_y"
for set in forward RPM all; do run "$out/sg_links_y" "$set" 0.2 "sg_links_y_$set"; done
run "$out/sg_matrix_y" J 0.2 "sg_matrix_y_J"
"$singplot" "$out/sg_links_y_all.csv" --axes y,U1.1 --angles U1.1 --degrees --min-box 5 \
  --title "6-UPS at constant orientation, x = $x1, z = 50" -o "$out/sg_links_line_all.png"
echo "spatial_figures: pictures and results in $out"
