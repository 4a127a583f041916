#!/usr/bin/env bash
# Sanitizer job: runs the unit tests and a short run of every cases/paper case in a build tree
# configured with -DWTSIM_SANITIZE=ON (scripts/setup.sh builds it in build-asan; the ctest test
# `sanitize` of the main build calls this script with --rebuild). Any AddressSanitizer,
# LeakSanitizer or UBSan report fails the job: the build uses -fno-sanitize-recover=all, the
# options below halt on the first report, and every process (also the wtsim processes the unit
# tests start, whose output a test may not show) writes its report to a file under
# BUILD_DIR/sanitize_logs, which is searched at the end.
# Usage: tests/sanitize/run.sh [--rebuild] BUILD_DIR
#   --rebuild: first bring the two instrumented targets (wtsim, wtsim_tests) up to date, so that
#              the job never tests stale binaries (a no-op right after scripts/setup.sh).
# Exit: 0 clean, 1 a failure or a report, 77 (skipped) when BUILD_DIR is not a sanitizer tree.
set -euo pipefail
rebuild=0
if [ "${1:-}" = "--rebuild" ]; then rebuild=1; shift; fi
src=$(cd "$(dirname "$0")/../.." && pwd)
build_arg=${1:?usage: run.sh [--rebuild] BUILD_DIR}
if ! grep -qs '^WTSIM_SANITIZE:BOOL=ON' "$build_arg/CMakeCache.txt"; then
  echo "sanitize: $build_arg is not a tree configured with -DWTSIM_SANITIZE=ON (scripts/setup.sh builds one): skipped"
  exit 77
fi
build=$(cd "$build_arg" && pwd)
if [ "$rebuild" = 1 ]; then
  cmake --build "$build" -j "${JOBS:-$(nproc)}" --target wtsim wtsim_tests >"$build/sanitize_rebuild.log" 2>&1 ||
    { tail -30 "$build/sanitize_rebuild.log"; echo "sanitize: the instrumented build failed"; exit 1; }
fi
log_dir="$build/sanitize_logs"
rm -rf "$log_dir"
mkdir -p "$log_dir" "$build/case_runs"
supp="$src/tests/sanitize/lsan.supp"
# log_path: reports go to $log_dir/asan.<pid> / ubsan.<pid>, whichever process they come from
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:log_path=$log_dir/asan"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$log_dir/ubsan"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
export WTSIM_CACHE_DIR="$build/modal_cache"

# Unit tests, without the few listed in tests/sanitize/excluded_tests.txt (each with its reason).
# (grep finds no line when the list is empty: `|| true`, or pipefail + set -e end the job silently)
exclude=$({ grep -v '^#' "$src/tests/sanitize/excluded_tests.txt" || true; } | sed 's/[[:space:]]*#.*//; /^[[:space:]]*$/d' | paste -sd, -)
status=0
echo "sanitize: unit tests (excluded: ${exclude:-none})"
start=$SECONDS
(cd "$build" && ./tests/wtsim_tests ${exclude:+--test-case-exclude="$exclude"} --no-intro) >"$log_dir/unit.log" 2>&1 || {
  echo "sanitize: unit tests FAILED"; grep -B2 -A12 -E 'ERROR|FAILED|runtime error' "$log_dir/unit.log" | head -80; status=1
}
tail -3 "$log_dir/unit.log"
echo "sanitize: unit tests took $((SECONDS - start)) s"

start=$SECONDS
for case_file in "$src"/cases/paper/*.toml; do
  id=$(basename "$case_file" .toml)
  if ! "$build/wtsim" run "$case_file" --set solver.end_time=0.002 --set solver.run_in_distance=0 --progress none \
      --overwrite -o "$build/case_runs/asan_$id.nc" >"$log_dir/case_$id.log" 2>&1; then
    echo "sanitize: $id FAILED"; tail -20 "$log_dir/case_$id.log"; status=1
  else
    echo "sanitize: $id ok"
  fi
done
echo "sanitize: paper cases took $((SECONDS - start)) s"
reports=$(ls "$log_dir" | grep -E '^(asan|ubsan)\.' || true)
if [ -n "$reports" ] || grep -l -E 'ERROR: (Address|Leak)Sanitizer|runtime error:' "$log_dir"/*.log; then
  for r in $reports; do echo "== $log_dir/$r"; head -60 "$log_dir/$r"; done
  echo "sanitize: reports found (see above)"; status=1
fi
[ "$status" = 0 ] && echo "sanitize: clean (zero reports)"
exit "$status"
