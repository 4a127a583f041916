#!/usr/bin/env bash
# Cold timing of the sanitizer job as CI runs it (issue #17): configure a fresh instrumented tree
# exactly as scripts/setup.sh does, with no compiler cache, build wtsim, wtsim_tests and the
# canary, then run tests/sanitize/run.sh in it with an empty modal cache (warmed by RELEASE_WTSIM
# when given). Prints the build's wall/user/sys seconds (libraries + wtsim, then the unit tests),
# their CPU total, the job's wall seconds and the job's own summary.
# On a loaded machine wall times mean little: compare the build's user + sys CPU seconds.
# usage: bench/sanitizer_job.sh [RELEASE_WTSIM]    (env: JOBS, default nproc; TREE, default a new
#        build-asan-timing.XXXX in the source tree, removed at the end unless KEEP_TREE=1;
#        EXTRA_CMAKE_ARGS, more -D options for the instrumented tree)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
tree=${TREE:-$(mktemp -d "$src/build-asan-timing.XXXX")}
jobs=${JOBS:-$(nproc)}
warm=()
if [ -n "${1:-}" ]; then warm=(--warm-cache "$(realpath "$1")"); fi
# EXTRA_CMAKE_ARGS: e.g. "-DWTSIM_UNITY_TESTS=OFF" to time the other build layout
cmake -S "$src" -B "$tree" -DCMAKE_BUILD_TYPE=Debug -DWTSIM_SANITIZE=ON -DWTSIM_BUILD_BENCH=OFF \
  -DCMAKE_CXX_COMPILER_LAUNCHER= ${EXTRA_CMAKE_ARGS:-} >/dev/null
# two steps, so that the CPU time of the libraries + wtsim and of the unit tests are told apart
/usr/bin/time -f "sanitizer build, libraries + wtsim: wall %e s, user %U s, sys %S s, max RSS %M KB" \
  -o "$tree/build_time.txt" cmake --build "$tree" -j "$jobs" --target wtsim >"$tree/build.log" 2>&1 ||
  { tail -30 "$tree/build.log"; echo "sanitizer build failed"; exit 1; }
/usr/bin/time -f "sanitizer build, unit tests + canary: wall %e s, user %U s, sys %S s, max RSS %M KB" \
  -a -o "$tree/build_time.txt" cmake --build "$tree" -j "$jobs" --target wtsim_tests sanitize_canary >>"$tree/build.log" 2>&1 ||
  { tail -30 "$tree/build.log"; echo "sanitizer build failed"; exit 1; }
start=$SECONDS
status=0
"$src/tests/sanitize/run.sh" "${warm[@]}" "$tree" | tee "$tree/job.txt" || status=$?
cat "$tree/build_time.txt"
awk '{for (i = 1; i <= NF; ++i) if ($i == "user" || $i == "sys") cpu += $(i + 1)} END {printf "sanitizer build: %.0f CPU s (user + sys)\n", cpu}' \
  "$tree/build_time.txt"
echo "sanitizer job (run.sh): wall $((SECONDS - start)) s, exit $status"
if [ "${KEEP_TREE:-0}" != 1 ] && [ -z "${TREE:-}" ]; then rm -rf "$tree"; fi
exit "$status"
