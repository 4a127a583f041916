#!/usr/bin/env bash
# Sanitizer job: runs the unit tests and a short run of every cases/paper case in a build tree
# configured with -DWTSIM_SANITIZE=ON (scripts/setup.sh --sanitize). Any AddressSanitizer,
# LeakSanitizer or UBSan report fails the job (the build uses -fno-sanitize-recover=all and the
# options below halt on the first report).
# Usage: tests/sanitize/run.sh BUILD_DIR
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:?usage: run.sh BUILD_DIR}" && pwd)
supp="$src/tests/sanitize/lsan.supp"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
export WTSIM_CACHE_DIR="$build/modal_cache"
log_dir="$build/sanitize_logs"
mkdir -p "$log_dir" "$build/case_runs"

# Unit tests, without the tests that run whole simulations for seconds in Release (tens of
# minutes under ASan; the paper-case runs below cover the same code paths) — listed in
# tests/sanitize/excluded_tests.txt with the reason.
exclude=$(grep -v '^#' "$src/tests/sanitize/excluded_tests.txt" | sed '/^$/d' | paste -sd, -)
status=0
echo "sanitize: unit tests (excluded: ${exclude:-none})"
(cd "$build" && ./tests/wtsim_tests ${exclude:+--test-case-exclude="$exclude"} --no-intro) >"$log_dir/unit.log" 2>&1 || status=1
tail -3 "$log_dir/unit.log"

for case_file in "$src"/cases/paper/*.toml; do
  id=$(basename "$case_file" .toml)
  if ! "$build/wtsim" run "$case_file" --set solver.end_time=0.002 --set solver.run_in_distance=0 --progress none \
      --overwrite -o "$build/case_runs/asan_$id.nc" >"$log_dir/$id.log" 2>&1; then
    echo "sanitize: $id FAILED"; tail -20 "$log_dir/$id.log"; status=1
  else
    echo "sanitize: $id ok"
  fi
done
if grep -l -E 'ERROR: (Address|Leak)Sanitizer|runtime error:' "$log_dir"/*.log; then
  echo "sanitize: reports found (see the files above)"; status=1
fi
[ "$status" = 0 ] && echo "sanitize: clean (zero reports)"
exit "$status"
