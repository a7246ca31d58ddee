# What the bench scripts share (source it after `set -euo pipefail`): it moves to the project's
# root, takes the options every script takes (--threads N, --build DIR, and -h, which prints
# the script's header comment), checks that the tree is built, and makes a scratch folder that
# is removed on exit. A script's option loop hands it what it does not take itself:
#
#   while [ $# -gt 0 ]; do
#     case "$1" in
#       --runs) runs="$2"; shift ;;
#       *) bench_option "$@"; shift $((bench_used - 1)) ;;
#     esac
#     shift
#   done

cd "$(dirname "$0")/.."
build=build
threads=$(nproc)

# The script's header comment, the lines after the shebang up to the first that is not one.
bench_usage() { awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$0"; }

# Takes --threads N, --build DIR or -h; bench_used is how many words it took.
bench_option() {
  bench_used=1
  case "$1" in
    --threads) threads="${2:?--threads needs a number}"; bench_used=2 ;;
    --build) build="${2:?--build needs a folder}"; bench_used=2 ;;
    -h | --help) bench_usage; exit 0 ;;
    *) echo "error: unknown option $1 (see $0 --help)" >&2; exit 2 ;;
  esac
}

# Each program given must have been built.
bench_require() {
  local program
  for program in "$@"; do
    [ -x "$program" ] || { echo "error: $program not found: build first (cmake --build $build)" >&2; exit 2; }
  done
}

# $work, a scratch folder removed on exit (mktemp's options may be given, e.g. -p DIR).
bench_scratch() {
  work=$(mktemp -d "$@")
  trap 'rm -rf "$work"' EXIT
}
