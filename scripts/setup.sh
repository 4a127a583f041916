#!/usr/bin/env bash
# Set up wtsim on a Debian 12 machine: install the Debian packages that are missing
# (apt-get update only when something must be installed), configure and build (Release).
# Usage: scripts/setup.sh [--no-build | --no-sanitize | --sanitize]
#   (no option): the Release build in BUILD_DIR (default build), then the sanitizer tree
#               ASAN_BUILD_DIR (default build-asan): -fsanitize=address,undefined at -O1 -g1, a
#               unity build of only the targets its job runs (wtsim, wtsim_tests, sanitize_canary).
#               The ctest test `sanitize` of the Release build runs tests/sanitize/run.sh in it
#               (label sanitize; the longest test, run alone; docs/troubleshooting.md).
#   --no-sanitize (or WTSIM_SANITIZE_BUILD=0): the Release build only; the ctest test `sanitize`
#               then reports "skipped".
#   --sanitize: only the sanitizer tree, then run tests/sanitize/run.sh in it (unit tests and a
#               short run of every cases/paper case; fails on any report), with the modal cache
#               warmed by BUILD_DIR/wtsim where that exists.
# Environment: BUILD_DIR, ASAN_BUILD_DIR, JOBS (default: nproc), WTSIM_SANITIZE_BUILD (default 1).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake git pkg-config
  libsundials-dev libsuitesparse-dev libeigen3-dev
  libnetcdf-dev netcdf-bin
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev doctest-dev libbenchmark-dev libspectra-dev
  python3 python3-numpy python3-matplotlib python3-netcdf4 python3-xarray python3-dask
  slurmctld slurmd slurm-client munge
  calculix-ccx
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "${1:-}" = "--no-build" ] && exit 0
jobs=${JOBS:-$(nproc)}
asan_dir=${ASAN_BUILD_DIR:-build-asan}
build_sanitizer_tree() {
  cmake -S . -B "$asan_dir" -DCMAKE_BUILD_TYPE=Debug -DWTSIM_SANITIZE=ON -DWTSIM_BUILD_BENCH=OFF >/dev/null
  cmake --build "$asan_dir" -j "$jobs" --target wtsim wtsim_tests sanitize_canary
}
build_dir=${BUILD_DIR:-build}
if [ "${1:-}" = "--sanitize" ]; then
  build_sanitizer_tree
  # the Release wtsim, where there is one, builds the paper cases' large modal bases quickly
  warm=()
  if [ -x "$build_dir/wtsim" ]; then warm=(--warm-cache "$build_dir/wtsim"); fi
  exec tests/sanitize/run.sh "${warm[@]}" "$asan_dir"
fi
sanitize_tree=$(realpath -m "$asan_dir")
# opted out: no tree for the ctest test `sanitize` (it then reports "skipped", even where an old
# build-asan exists)
if [ "${1:-}" = "--no-sanitize" ] || [ "${WTSIM_SANITIZE_BUILD:-1}" = 0 ]; then sanitize_tree=""; fi
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "-DWTSIM_SANITIZE_BUILD_DIR=$sanitize_tree" >/dev/null
cmake --build "$build_dir" -j "$jobs"
if [ -n "$sanitize_tree" ]; then build_sanitizer_tree; fi
