#!/usr/bin/env bash
# Cold timing of the sanitizer job as CI runs it (issue #17): configure a fresh instrumented tree
# exactly as scripts/setup.sh does, with no compiler cache, build wtsim + wtsim_tests, then run
# tests/sanitize/run.sh in it with an empty modal cache (warmed by RELEASE_WTSIM when given).
# Prints the build's wall/user/sys seconds, the job's wall seconds and the job's own summary.
# On a loaded machine wall times mean little: compare the build's user + sys CPU seconds.
# usage: bench/sanitizer_job.sh [RELEASE_WTSIM]    (env: JOBS, default nproc; TREE, default a new
#        build-asan-timing.XXXX in the source tree, removed at the end unless KEEP_TREE=1)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
tree=${TREE:-$(mktemp -d "$src/build-asan-timing.XXXX")}
jobs=${JOBS:-$(nproc)}
warm=()
if [ -n "${1:-}" ]; then warm=(--warm-cache "$(realpath "$1")"); fi
cmake -S "$src" -B "$tree" -DCMAKE_BUILD_TYPE=Debug -DWTSIM_SANITIZE=ON -DWTSIM_BUILD_BENCH=OFF \
  -DCMAKE_CXX_COMPILER_LAUNCHER= >/dev/null
/usr/bin/time -f "sanitizer build: wall %e s, user %U s, sys %S s, max RSS %M KB" -o "$tree/build_time.txt" \
  cmake --build "$tree" -j "$jobs" --target wtsim wtsim_tests >"$tree/build.log" 2>&1 ||
  { tail -30 "$tree/build.log"; echo "sanitizer build failed"; exit 1; }
start=$SECONDS
status=0
"$src/tests/sanitize/run.sh" "${warm[@]}" "$tree" | tee "$tree/job.txt" || status=$?
cat "$tree/build_time.txt"
echo "sanitizer job (run.sh): wall $((SECONDS - start)) s, exit $status"
if [ "${KEEP_TREE:-0}" != 1 ] && [ -z "${TREE:-}" ]; then rm -rf "$tree"; fi
exit "$status"
