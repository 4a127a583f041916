#!/usr/bin/env bash
# Compiler and linker launcher that records what each compile and link costs
# (CMAKE_CXX_COMPILER_LAUNCHER / CMAKE_CXX_LINKER_LAUNCHER; the environment variables of those
# names work for a first configure, so a CI run can be timed unchanged): appends
# "user_s sys_s wall_s start_epoch_s end_epoch_s output" to the file $WTSIM_COMPILE_TIMES (one
# short line per compile or link, so concurrent appends do not interleave), then exits with the
# command's status. Without WTSIM_COMPILE_TIMES it only runs the command.
# Read by tools/ci_timing.py.
set -u
if [ -z "${WTSIM_COMPILE_TIMES:-}" ]; then exec "$@"; fi
output=unknown
args=("$@")
for ((i = 0; i < ${#args[@]} - 1; ++i)); do
  if [ "${args[i]}" = -o ]; then output=${args[i + 1]}; fi
done
case "$output" in /*) ;; *) output=$PWD/$output ;; esac
tmp=$(mktemp)
start=$(date +%s.%N)
/usr/bin/time -f "%U %S %e" -o "$tmp" "$@"
rc=$?
echo "$(tail -1 "$tmp") $start $(date +%s.%N) $output" >>"$WTSIM_COMPILE_TIMES"
rm -f "$tmp"
exit $rc
