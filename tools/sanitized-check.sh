#!/bin/sh
# The reliability checks CI runs after the test suite: a clang build with AddressSanitizer and
# UndefinedBehaviorSanitizer runs the test suite, then each libFuzzer target fuzzes from its
# corpus for a fixed number of runs with a fixed seed (about half a minute each on this machine), so
# that a CI run explores the same inputs every time; FUZZ_SEED and FUZZ_RUNS_SCALE change that
# for longer hunts. Inputs that crash or hang are kept in build-sanitized/fuzz-findings/; copy
# them to tests/fuzz/regressions/ once fixed.
#
#   tools/sanitized-check.sh [BUILD_DIR]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-dependencies.sh" --sanitizers
build=${1:-$root/build-sanitized}
seed=${FUZZ_SEED:-1}
scale=${FUZZ_RUNS_SCALE:-1}

# singc itself runs during the build (it generates the test solvers), sanitized too.
# Without MPI (SINGC_MPI=OFF): Open MPI's own allocations trip LeakSanitizer in every
# process, and this way CI also builds and tests the runtime as it is without MPI (its
# stand-in, no_mpi.cpp). The MPI tests ("mpi: ...") are then not registered at all; the
# threaded search they build on is still tested here.
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1
# Without the Python module (SINGC_PYTHON=OFF): the interpreter is not built with the
# sanitizers, so an instrumented extension would need their runtime preloaded; the main test
# run tests it.
# Without the spatial examples' end-to-end solvers (SINGC_SPATIAL_END_TO_END=OFF): their
# kernels are the largest to compile, and slow to build with the sanitizers; the main test run has
# them, and the sanitized codegen tests still run the spatial kernels against their IR.
CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSINGC_SANITIZE=ON -DSINGC_FUZZ=ON -DSINGC_MPI=OFF -DSINGC_SPATIAL_END_TO_END=OFF \
  -DSINGC_PYTHON=OFF
cmake --build "$build" -j2
# Left to the main test run: the nested solver builds (singc -o, install, cache), which link
# the sanitized runtime without the sanitizers' own runtime, and the 2-DOF manipulator's sets,
# the sampled sets, the resume and signal tests, the 3R arm's workspace (the 3-RPR's stays) and
# the components of curve sets at sigma 0.01 (the JSON one stays), ten times slower under the
# sanitizers; and the flat peak memory of a growing result, which ASan's quarantine of freed
# memory would make grow; the robots' collection read for each of its 31 chains (80 s
# under the sanitizers), whose reader the URDF rules' tests and the fuzzer run here.
ctest --test-dir "$build" --output-on-failure -j2 \
  -E "singc -o|installed singc|unchanged mechanism|failed solver build|2-DOF|sampled points|resumes|SIGINT|3R arm's workspace|pieces of a set|peak memory stays flat|robots' collection"

findings="$build/fuzz-findings"
mkdir -p "$findings"
for target in fuzz_frontend fuzz_urdf fuzz_result_reader; do
  corpus="$build/fuzz-corpus/$target"
  mkdir -p "$corpus"
  case $target in
    fuzz_frontend) seeds="$root/tests/fuzz/corpus/sym" runs=40000 ;;
    fuzz_urdf) seeds="$root/tests/fuzz/corpus/urdf" runs=10000 ;;
    *) seeds="$root/tests/fuzz/corpus/result" runs=100000 ;;
  esac
  "$build/tests/fuzz/$target" -seed="$seed" -runs=$((runs * scale)) -timeout=10 -max_len=4096 \
    -artifact_prefix="$findings/$target-" "$corpus" "$seeds"
done
echo "sanitized-check: tests passed under ASan and UBSan; fuzzing found nothing"
