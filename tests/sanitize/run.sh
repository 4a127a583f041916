#!/usr/bin/env bash
# Sanitizer job: runs the unit tests and a short run of every cases/paper case in a build tree
# configured with -DWTSIM_SANITIZE=ON (scripts/setup.sh builds it in build-asan; the ctest test
# `sanitize` of the main build calls this script with --rebuild). Any AddressSanitizer,
# LeakSanitizer or UBSan report fails the job: the build uses -fno-sanitize-recover=all, the
# options below halt on the first report, and every process (also the wtsim processes the unit
# tests start, whose output a test may not show) writes its report to a file under
# BUILD_DIR/sanitize_logs, which is searched at the end. Before anything else a canary
# (tests/sanitize/canary.cpp) checks that a deliberate error of each kind is caught that way.
# Usage: tests/sanitize/run.sh [--rebuild] [--warm-cache WTSIM] BUILD_DIR
#   --rebuild: first bring the instrumented targets (wtsim, wtsim_tests, sanitize_canary) up to
#              date, so that the job never tests stale binaries (a no-op right after scripts/setup.sh).
#   --warm-cache WTSIM: build the modal bases of the cases/paper cases with this (uninstrumented,
#              Release) wtsim executable first (`wtsim check`, into the job's cache
#              BUILD_DIR/modal_cache). The cache key is the model data, not the build, so the
#              instrumented runs then read them; instrumented at -O1 the large bases would take
#              most of the job. The unit tests still build their own small bases instrumented, so
#              the basis builders are checked too.
# Environment: SANITIZE_JOBS (default 2) processes at a time, JOBS (build, default nproc).
# Exit: 0 clean, 1 a failure or a report, 77 (skipped) when BUILD_DIR is empty or not a sanitizer tree.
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
build_arg=${1-}
if [ -z "$build_arg" ]; then
  echo "sanitize: no sanitizer tree configured (scripts/setup.sh --no-sanitize or WTSIM_SANITIZE_BUILD=0): skipped"
  exit 77
fi
if ! grep -qs '^WTSIM_SANITIZE:BOOL=ON' "$build_arg/CMakeCache.txt"; then
  echo "sanitize: $build_arg is not a tree configured with -DWTSIM_SANITIZE=ON (scripts/setup.sh builds one): skipped"
  exit 77
fi
build=$(cd "$build_arg" && pwd)
targets=(wtsim wtsim_tests sanitize_canary)
if [ "$rebuild" = 1 ]; then
  cmake --build "$build" -j "${JOBS:-$(nproc)}" --target "${targets[@]}" >"$build/sanitize_rebuild.log" 2>&1 ||
    { tail -30 "$build/sanitize_rebuild.log"; echo "sanitize: the instrumented build failed"; exit 1; }
fi
log_dir="$build/sanitize_logs"
times_file="$build/sanitize_times.txt"  # seconds per item of the last run: the next run starts the longest first
rm -rf "$log_dir" "$build/sanitize_canary"
mkdir -p "$log_dir" "$build/case_runs" "$build/sanitize_canary" "$build/modal_cache"
supp="$src/tests/sanitize/lsan.supp"
sanitizer_options() {  # $1: directory of the report files
  # log_path: reports go to $1/asan.<pid> / ubsan.<pid>, whichever process they come from
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:log_path=$1/asan"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$1/ubsan"
  export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
}
export WTSIM_CACHE_DIR="$build/modal_cache"

# Self-check: each deliberate error must halt the canary and leave a report naming it.
declare -A canary_report=([heap-use-after-free]="AddressSanitizer: heap-use-after-free"
                          [leak]="LeakSanitizer: detected memory leaks"
                          [signed-integer-overflow]="runtime error: signed integer overflow")
for kind in "${!canary_report[@]}"; do
  mkdir -p "$build/sanitize_canary/$kind"
  sanitizer_options "$build/sanitize_canary/$kind"
  if "$build/tests/sanitize_canary" "$kind" >/dev/null 2>&1 ||
     ! cat "$build/sanitize_canary/$kind"/* 2>/dev/null | grep -qF "${canary_report[$kind]}"; then
    echo "sanitize: the canary's deliberate $kind was not reported (see $build/sanitize_canary/$kind):" \
         "the job could not detect a real one"
    exit 1
  fi
done
echo "sanitize: canary ok (${!canary_report[*]}: each halted with its report)"
sanitizer_options "$log_dir"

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
entries_before=$(ls "$WTSIM_CACHE_DIR" | wc -l)

# Unit tests, without the few listed in tests/sanitize/excluded_tests.txt (each with its reason).
# (grep finds no line when the list is empty: `|| true`, or pipefail + set -e end the job silently)
exclude=$({ grep -v '^#' "$src/tests/sanitize/excluded_tests.txt" || true; } | sed 's/[[:space:]]*#.*//; /^[[:space:]]*$/d' | paste -sd, -)
filter=(${exclude:+--test-case-exclude="$exclude"} --no-intro)
n_cases=$(cd "$build" && ./tests/wtsim_tests "${filter[@]}" --count | sed -n 's/.*passing the current filters: *\([0-9]*\).*/\1/p')
n_excluded=$(( $(cd "$build" && ./tests/wtsim_tests --no-intro --count | sed -n 's/.*passing the current filters: *\([0-9]*\).*/\1/p') - n_cases ))

# The work items: one wtsim_tests process per test file (unit:FILE) and one 2 ms run per paper
# case (case:ID), SANITIZE_JOBS at a time from one queue, so that both cores stay busy to the end;
# the items that took longest in the last run go first. They share no files (the tests already
# run concurrently under ctest -j2).
items=()
while IFS= read -r f; do items+=("unit:$f"); done < <(cd "$src/tests" && find . -name '*.cpp' ! -path './bad_input/*' \
  ! -path './sanitize/*' ! -name test_main.cpp | sed 's|^\./||' | sort)
for case_file in "${paper_cases[@]}"; do items+=("case:$(basename "$case_file" .toml)"); done
if [ -s "$times_file" ]; then
  mapfile -t items < <(printf '%s\n' "${items[@]}" | awk 'NR == FNR { t[$2] = $1; next } { print (($0 in t) ? t[$0] : 1e9), FNR, $0 }' \
                         "$times_file" - | sort -k1,1gr -k2,2n | cut -d' ' -f3-)
fi
item_log() {  # unit:cli/test_cli.cpp -> $log_dir/unit_cli_test_cli.log, case:ID -> $log_dir/case_ID.log
  echo "$log_dir/${1%%:*}_$(echo "${1#*:}" | tr '/' '_' | sed 's/\.cpp$//').log"
}
run_item() {  # $1 = unit:FILE or case:ID; appends "seconds item exit_code" to $log_dir/status.txt
  local item=$1 start=$SECONDS rc=0 log
  log=$(item_log "$item")
  if [ "${item%%:*}" = unit ]; then
    # --duration: each test case's time in the log, to keep the exclusion list honest
    (cd "$build" && exec ./tests/wtsim_tests "${filter[@]}" --source-file="*tests/${item#*:}" --duration=true) >"$log" 2>&1 || rc=$?
  else
    "$build/wtsim" run "$src/cases/paper/${item#*:}.toml" --set solver.end_time=0.002 --set solver.run_in_distance=0 \
      --progress none --overwrite -o "$build/case_runs/asan_${item#*:}.nc" >"$log" 2>&1 || rc=$?
  fi
  echo "$((SECONDS - start)) $item $rc" >>"$log_dir/status.txt"
}
jobs_at_once=${SANITIZE_JOBS:-2}
echo "sanitize: $n_cases unit test cases in ${#items[@]} processes (one per test file and paper case), $jobs_at_once at a time" \
     "($n_excluded excluded: tests/sanitize/excluded_tests.txt)"
start=$SECONDS
running=0
for item in "${items[@]}"; do
  if ((running >= jobs_at_once)); then wait -n; running=$((running - 1)); fi
  run_item "$item" &
  running=$((running + 1))
done
wait
echo "sanitize: all processes took $((SECONDS - start)) s wall ($(awk '{s += $1} END {print s}' "$log_dir/status.txt") s summed)"
awk '{print $1, $2}' "$log_dir/status.txt" >"$times_file"

status=0
while read -r seconds item rc; do
  log=$(item_log "$item")
  if [ "$rc" != 0 ]; then
    echo "sanitize: $item FAILED (exit $rc, $seconds s; $log)"
    grep -B2 -A12 -E 'ERROR|FAILED|runtime error' "$log" | head -60 || tail -20 "$log"
    status=1
  elif [ "${item%%:*}" = case ]; then
    echo "sanitize: ${item#*:} ok ($seconds s)"
  fi
done <"$log_dir/status.txt"
# every test case ran exactly once: the per-file processes add up to the filtered count
ran=$(cat "$log_dir"/unit_*.log | sed -n 's/^\[doctest\] test cases: *\([0-9]*\) |.*/\1/p' | awk '{s += $1} END {print s + 0}')
if [ "$ran" != "$n_cases" ]; then
  echo "sanitize: the test files ran $ran test cases, not the $n_cases of the filtered suite"; status=1
fi
echo "sanitize: $ran unit test cases and ${#paper_cases[@]} paper cases run" \
  "($(( $(ls "$WTSIM_CACHE_DIR" | wc -l) - entries_before )) modal bases built instrumented)"
reports=$(ls "$log_dir" | grep -E '^(asan|ubsan)\.' || true)
if [ -n "$reports" ] || grep -l -E 'ERROR: (Address|Leak)Sanitizer|runtime error:' "$log_dir"/*.log; then
  for r in $reports; do echo "== $log_dir/$r"; head -60 "$log_dir/$r"; done
  echo "sanitize: reports found (see above)"; status=1
fi
[ "$status" = 0 ] && echo "sanitize: clean (zero reports)"
exit "$status"
