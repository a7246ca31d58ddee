#!/bin/sh
# Installs the Debian packages singc needs to build and test, skipping those already present.
# With --sanitizers, also clang and its sanitizer and libFuzzer runtimes, for
# tools/sanitized-check.sh. Run as root (or with sudo available); safe to run again.
set -eu

packages="cmake g++ make pkg-config libginac-dev libeigen3-dev coinor-libclp-dev libmimalloc-dev catch2 \
libcli11-dev nlohmann-json3-dev libcairo2-dev libopenmpi-dev openmpi-bin libtinyxml2-dev \
pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest \
libjs-three chromium chromium-driver python3-selenium"
if [ "${1:-}" = "--sanitizers" ]; then
  packages="$packages clang libclang-rt-dev"
fi

missing=""
for p in $packages; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "install-dependencies: everything is installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=""
elif command -v sudo >/dev/null 2>&1; then
  as_root="sudo"
else
  echo "install-dependencies: missing:$missing; run this script as root" >&2
  exit 1
fi

echo "install-dependencies: installing$missing"
$as_root apt-get update -q
DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -q --no-install-recommends $missing
