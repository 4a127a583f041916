#!/usr/bin/env bash
# Set up wtsim on a Debian 12 machine: install the Debian packages that are missing
# (apt-get update only when something must be installed), configure and build (Release).
# Usage: scripts/setup.sh [--no-build | --sanitize]
#   --sanitize: instead of the Release build, build a second tree (ASAN_BUILD_DIR, default
#               build-asan) with -fsanitize=address,undefined and run tests/sanitize/run.sh in it
#               (unit tests and a short run of every cases/paper case; fails on any report).
# Environment: BUILD_DIR (default: build), ASAN_BUILD_DIR (default: build-asan), JOBS.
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
if [ "${1:-}" = "--sanitize" ]; then
  asan_dir=${ASAN_BUILD_DIR:-build-asan}
  cmake -S . -B "$asan_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWTSIM_SANITIZE=ON -DWTSIM_BUILD_BENCH=OFF >/dev/null
  cmake --build "$asan_dir" -j "${JOBS:-$(nproc)}"
  exec tests/sanitize/run.sh "$asan_dir"
fi
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j "${JOBS:-$(nproc)}"
