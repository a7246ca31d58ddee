#!/bin/sh
# Reproduces the paper's figures with singplot: the 3-slider's C-space and singularities for
# L2 = 1 and 0.8 (Fig. 2), and the 2-DOF manipulator's C-space on (x, y, tA) and singularity
# sets on (x, y) and (tA, tE, tD) (Figs. 6 to 10), with the manipulator drawn at an RPM
# configuration and the 2R arm's aspects (docs/plotting.md). Not part of the test suite: the
# 2-DOF sets take about 17 minutes on 2 cores (README "Measured"); --three-slider-only skips
# them (the drawings take seconds and stay).
#
#   examples/figures.sh [--three-slider-only] [BUILD_DIR [OUT_DIR]]
#
# BUILD_DIR defaults to build/ (singc and singplot are built there if missing), OUT_DIR to
# figures/. SIGMA_2DOF (default 0.1) and SIGMA_2DOF_CSPACE (default 0.5) set the 2-DOF sigmas.
set -eu

three_slider_only=false
if [ "${1:-}" = "--three-slider-only" ]; then
  three_slider_only=true
  shift
fi
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
out=${2:-figures}
mkdir -p "$out"
out=$(cd "$out" && pwd)
sigma_2dof=${SIGMA_2DOF:-0.1}
sigma_2dof_cspace=${SIGMA_2DOF_CSPACE:-0.5}

cmake --build "$build" --target singc singplot
singc="$build/tools/singc"
singplot="$build/tools/singplot/singplot"

# Fig. 2: the 3-slider, C-space in blue, RPM orange, IIM black, RO/II red.
"$singc" "$root/examples/three_slider.sym" -o "$out/three_slider_solver"
for L2 in 1 0.8; do
  "$out/three_slider_solver" cspace --sigma 0.02 --param L2=$L2 --out "$out/three_slider_cspace_L2_$L2.json"
  "$out/three_slider_solver" all --sigma 0.005 --param L2=$L2 --out "$out/three_slider_all_L2_$L2.json"
  "$singplot" "$out/three_slider_cspace_L2_$L2.json" "$out/three_slider_all_L2_$L2.json" \
    --axes yA,yB,xC --min-box 7 --title "3-slider, L2 = $L2: C-space and singularities" \
    -o "$out/fig2_three_slider_L2_$L2.png"
  "$singplot" "$out/three_slider_cspace_L2_$L2.json" "$out/three_slider_all_L2_$L2.json" \
    --axes yA,xC --min-box 7 --title "3-slider, L2 = $L2: on (yA, xC)" \
    -o "$out/fig2_three_slider_L2_${L2}_yA_xC.png"
done
# The 2-DOF manipulator (links and joints) drawn at an RPM configuration, as the paper's
# Fig. 8 does; the 2R arm's aspects (docs/plotting.md).
"$singc" "$root/examples/planar_2dof_links.sym" -o "$out/planar_2dof_links_solver"
"$out/planar_2dof_links_solver" RPM --sigma 0.05 --out "$out/planar_2dof_links_rpm.csv"
"$singplot" --mechanism "$root/examples/planar_2dof_links.sym" --at "$out/planar_2dof_links_rpm.csv:1" \
  --title "2-DOF manipulator at an RPM configuration: BC, DC and CG aligned" --size 700x520 \
  -o "$out/planar_2dof_rpm_drawing.png"
"$singc" "$root/examples/arm2R.sym" -o "$out/arm2R_solver"
"$out/arm2R_solver" aspects --sigma 0.05 --out "$out/arm2R_aspects.csv"
"$singplot" "$out/arm2R_aspects.csv" --axes upper,fore --color-by component --size 700x520 \
  --title "2R arm: its aspects, cut by the inverse singularities (grey)" -o "$out/arm2R_aspects.png"
[ "$three_slider_only" = true ] && exit 0

# Figs. 6 to 10: the 2-DOF manipulator. Two solver runs at a time, one per core.
angles="--angles tA,tB,tC,tD,tE,tG --degrees"
"$singc" "$root/examples/planar_2dof.sym" -o "$out/planar_2dof_solver"
run() { "$out/planar_2dof_solver" "$1" --sigma "$2" --out "$out/planar_2dof_$1.json"; }
run cspace "$sigma_2dof_cspace" & run RPM "$sigma_2dof" & wait
run IIM "$sigma_2dof" & run RI "$sigma_2dof" & wait
run RO "$sigma_2dof" & run II "$sigma_2dof" & wait
run IO "$sigma_2dof"

"$singplot" "$out/planar_2dof_cspace.json" --axes x,y,tA $angles \
  --title "2-DOF manipulator: C-space" -o "$out/fig6_planar_2dof_cspace_x_y_tA.png"
for set in RI RO II IO RPM IIM; do
  "$singplot" "$out/planar_2dof_$set.json" --axes x,y $angles --min-box 4 \
    -o "$out/planar_2dof_${set}_x_y.png"
  "$singplot" "$out/planar_2dof_$set.json" --axes tA,tE,tD $angles --min-box 4 \
    -o "$out/planar_2dof_${set}_tA_tE_tD.png"
done
# All sets together, the most specific drawn last (on top).
sets=""
for set in RI IO RO II RPM IIM; do sets="$sets $out/planar_2dof_$set.json"; done
"$singplot" $sets --axes x,y $angles --min-box 4 --title "2-DOF manipulator: singularities" \
  -o "$out/planar_2dof_singularities_x_y.png"
"$singplot" $sets --axes tA,tE,tD $angles --min-box 4 --title "2-DOF manipulator: singularities" \
  -o "$out/planar_2dof_singularities_tA_tE_tD.png"
echo "figures: written to $out"
