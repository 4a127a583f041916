#!/usr/bin/env bash
# Sanitizer job: runs the unit tests and a short run of every cases/paper case in a build tree
# configured with -DWTSIM_SANITIZE=ON (scripts/setup.sh builds it in build-asan; the ctest test
# `sanitize` of the main build calls this script with --rebuild). Any AddressSanitizer,
# LeakSanitizer or UBSan report fails the job: the build uses -fno-sanitize-recover=all, the
# options below halt on the first report, and every process (also the wtsim processes the unit
# tests start, whose output a test may not show) writes its report to a file under
# BUILD_DIR/sanitize_logs, which is searched at the end.
# Usage: tests/sanitize/run.sh [--rebuild] [--warm-cache WTSIM] BUILD_DIR
#   --rebuild: first bring the two instrumented targets (wtsim, wtsim_tests) up to date, so that
#              the job never tests stale binaries (a no-op right after scripts/setup.sh).
#   --warm-cache WTSIM: build the modal bases of the cases/paper cases with this (uninstrumented,
#              Release) wtsim executable first (`wtsim check`, into the job's cache
#              BUILD_DIR/modal_cache). The cache key is the model data, not the build, so the
#              instrumented runs then read them; instrumented at -O1 the large bases would take
#              most of the job. The unit tests still build their own small bases instrumented, so
#              the basis builders are checked too.
# Exit: 0 clean, 1 a failure or a report, 77 (skipped) when BUILD_DIR is not a sanitizer tree.
set -euo pipefail
rebuild=0
warm_wtsim=""
while [ $# -gt 1 ]; do
  case "$1" in
    --rebuild) rebuild=1; shift ;;
    --warm-cache) warm_wtsim=${2:?--warm-cache needs the path of a wtsim executable}; shift 2 ;;
    *) break ;;
  esac
done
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
paper_cases=("$src"/cases/paper/*.toml)

if [ -n "$warm_wtsim" ]; then
  start=$SECONDS
  for case_file in "${paper_cases[@]}"; do
    # ASAN_OPTIONS etc. are ignored by an uninstrumented executable
    "$warm_wtsim" check "$case_file" >"$log_dir/warm_$(basename "$case_file" .toml).log" 2>&1 ||
      { echo "sanitize: warming the modal cache with $warm_wtsim failed for $case_file"; tail -5 "$log_dir/warm_$(basename "$case_file" .toml).log"; exit 1; }
  done
  echo "sanitize: modal cache warmed with $warm_wtsim in $((SECONDS - start)) s ($(ls "$WTSIM_CACHE_DIR" | wc -l) entries)"
fi

# Unit tests, without the few listed in tests/sanitize/excluded_tests.txt (each with its reason).
# (grep finds no line when the list is empty: `|| true`, or pipefail + set -e end the job silently)
exclude=$({ grep -v '^#' "$src/tests/sanitize/excluded_tests.txt" || true; } | sed 's/[[:space:]]*#.*//; /^[[:space:]]*$/d' | paste -sd, -)
status=0
# The test cases in SANITIZE_JOBS (default 2) processes, each a contiguous slice of one fixed
# random order (the long system tests are spread over the slices). They already run
# concurrently under ctest -j2, so they share no files.
unit_jobs=${SANITIZE_JOBS:-2}
filter=(${exclude:+--test-case-exclude="$exclude"} --no-intro --order-by=rand --rand-seed=17)
n_cases=$(cd "$build" && ./tests/wtsim_tests "${filter[@]}" --count | sed -n 's/.*passing the current filters: *\([0-9]*\).*/\1/p')
echo "sanitize: $n_cases unit test cases in $unit_jobs processes (excluded: ${exclude:-none})"
start=$SECONDS
pids=()
for ((k = 0; k < unit_jobs; k++)); do
  # --duration: each test case's time in the log, to keep the exclusion list honest
  (cd "$build" && exec ./tests/wtsim_tests "${filter[@]}" --first=$((k * n_cases / unit_jobs + 1)) \
       --last=$(((k + 1) * n_cases / unit_jobs)) --duration=true) >"$log_dir/unit_$k.log" 2>&1 &
  pids+=($!)
done
for ((k = 0; k < unit_jobs; k++)); do
  if ! wait "${pids[k]}"; then
    echo "sanitize: unit tests FAILED (slice $k)"; grep -B2 -A12 -E 'ERROR|FAILED|runtime error' "$log_dir/unit_$k.log" | head -80; status=1
  fi
  grep -h '^\[doctest\] test cases' "$log_dir/unit_$k.log" || { echo "sanitize: slice $k ended without a summary"; tail -5 "$log_dir/unit_$k.log"; status=1; }
done
echo "sanitize: unit tests took $((SECONDS - start)) s"

start=$SECONDS
entries_before=$(ls "$WTSIM_CACHE_DIR" 2>/dev/null | wc -l)
for case_file in "${paper_cases[@]}"; do
  id=$(basename "$case_file" .toml)
  if ! "$build/wtsim" run "$case_file" --set solver.end_time=0.002 --set solver.run_in_distance=0 --progress none \
      --overwrite -o "$build/case_runs/asan_$id.nc" >"$log_dir/case_$id.log" 2>&1; then
    echo "sanitize: $id FAILED"; tail -20 "$log_dir/case_$id.log"; status=1
  else
    echo "sanitize: $id ok"
  fi
done
echo "sanitize: ${#paper_cases[@]} paper cases took $((SECONDS - start)) s" \
  "($(( $(ls "$WTSIM_CACHE_DIR" | wc -l) - entries_before )) modal bases built instrumented)"
reports=$(ls "$log_dir" | grep -E '^(asan|ubsan)\.' || true)
if [ -n "$reports" ] || grep -l -E 'ERROR: (Address|Leak)Sanitizer|runtime error:' "$log_dir"/*.log; then
  for r in $reports; do echo "== $log_dir/$r"; head -60 "$log_dir/$r"; done
  echo "sanitize: reports found (see above)"; status=1
fi
[ "$status" = 0 ] && echo "sanitize: clean (zero reports)"
exit "$status"
