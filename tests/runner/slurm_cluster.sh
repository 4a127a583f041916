#!/usr/bin/env bash
# A private one-node Slurm cluster on localhost (munged, slurmctld, slurmd in a temporary
# directory, non-default ports, nothing system-wide changed), used to test `wtsim sweep slurm`:
#  1. a 6-member lumped sweep submitted with --submit (MaxArraySize = 5 → two array chunks) and a
#     collect job chained with --dependency=afterok (its file must equal a later collect),
#     collected, must equal `sweep run --jobs 2` of the same sweep (timings and paths excluded);
#  2. a member cancelled with scancel mid-run is reported (status interrupted, not completed)
#     and a following `sweep run` completes it;
#  3. a growth generation on Slurm: `wtsim grow --slurm --submit` submits the driver job, which
#     runs the passages as an array job; its roughness equals `wtsim grow --jobs 2` bitwise.
# Exit 77 (ctest: skipped) when the Slurm/munge packages are missing and cannot be installed.
set -uo pipefail
wtsim=$1 src=$2 work=$3
py=/usr/bin/python3
need="munged munge unmunge slurmctld slurmd sbatch squeue scontrol scancel sinfo"
missing() { for b in $need; do command -v "$b" >/dev/null 2>&1 || [ -x "/usr/sbin/$b" ] || return 0; done; return 1; }
if missing && [ "$(id -u)" -eq 0 ]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurmctld slurmd slurm-client munge \
    >/dev/null 2>&1 || true
fi
if missing; then echo "skipped: slurm/munge packages missing (slurmctld slurmd slurm-client munge)"; exit 77; fi
if [ "$(id -u)" -ne 0 ] || ! id munge >/dev/null 2>&1; then echo "skipped: needs root and the munge user"; exit 77; fi
"$py" -c "import netCDF4, numpy" 2>/dev/null || { echo "skipped: python3-netcdf4 missing"; exit 77; }
PATH=$PATH:/usr/sbin

rm -rf "$work" && mkdir -p "$work" && chmod 755 "$work"
work=$(cd "$work" && pwd)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  [ -f "$work/munge/munged.pid" ] && kill "$(cat "$work/munge/munged.pid")" 2>/dev/null
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in slurmctld.log slurmd.log; do echo "--- $f"; tail -20 "$work/$f" 2>/dev/null; done; exit 1; }

# munge: own key, socket and state in $work/munge (munged refuses non-traversable parents)
mkdir -p "$work/munge" && chmod 755 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chown -R munge: "$work/munge" && chmod 600 "$work/munge/munge.key"
sock=$work/munge/munge.socket
runuser -u munge -- /usr/sbin/munged --key-file="$work/munge/munge.key" --socket="$sock" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" \
  || fail "munged did not start"
for _ in $(seq 50); do [ -S "$sock" ] && break; sleep 0.1; done
munge -n -S "$sock" | unmunge -S "$sock" | grep -q "STATUS: *Success" || fail "munge credential check"

host=$(hostname -s)
base_port=$((20000 + $$ % 20000))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=wtsimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base_port
SlurmdPort=$((base_port + 1))
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
KillWait=5
MaxArraySize=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 & pids+=($!)
sleep 1
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 & pids+=($!)
for _ in $(seq 100); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o %t | grep -q idle || fail "node not idle"

wait_jobs() {  # wait_jobs SECONDS ID... : until none of the jobs is queued or running
  local deadline=$((SECONDS + $1)); shift
  local list; list=$(IFS=,; echo "$*")
  while [ $SECONDS -lt $deadline ]; do
    [ -z "$(squeue -h -j "$list" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  return 1
}

cd "$work"
sweep=$src/tests/data/sweeps/lumped_speeds.sweep.toml
out=$("$wtsim" sweep slurm "$sweep" --dir "$work/on_slurm" --submit --max-concurrent 2 --time 00:05:00 \
  --collect "$work/chained.nc") || fail "sweep slurm --submit: $out"
echo "$out"
[ "$(ls "$work/on_slurm/slurm/"members_*.sbatch | wc -l)" -eq 2 ] || fail "expected two array chunks (MaxArraySize 5)"
jobs=$(echo "$out" | sed -n 's/^job //p')
collect_job=$(echo "$out" | sed -n 's/^submitted .*collect.sbatch as job \([0-9]*\) .*/\1/p')
[ -n "$jobs" ] && [ -n "$collect_job" ] || fail "no job ids printed"
# shellcheck disable=SC2086
wait_jobs 90 $jobs $collect_job || fail "array and collect jobs did not finish"
"$wtsim" sweep collect "$sweep" --dir "$work/on_slurm" -o slurm.nc | tee collect_slurm.txt
grep -q "collected 6 of 6 members" collect_slurm.txt || fail "slurm members incomplete"
[ -s "$work/chained.nc" ] || fail "the collect job chained with --dependency=afterok wrote nothing"
"$py" - <<'PY' || fail "chained collect differs from collect"
import netCDF4, numpy as np
a, b = netCDF4.Dataset("chained.nc"), netCDF4.Dataset("slurm.nc")
assert set(a.variables) == set(b.variables)
for name in a.variables:
    x, y = np.asarray(a.variables[name][:]), np.asarray(b.variables[name][:])
    assert (x == y).all() if x.dtype.kind in "OUS" else np.array_equal(x.astype(float), y.astype(float), equal_nan=True), name
PY
"$wtsim" sweep run "$sweep" --dir "$work/local" --jobs 2 >/dev/null 2>&1 || fail "sweep run --jobs 2"
"$wtsim" sweep collect "$sweep" --dir "$work/local" -o local.nc >/dev/null || fail "collect local"
"$py" - <<'PY' || fail "slurm and local collections differ"
import netCDF4, numpy as np
a, b = netCDF4.Dataset("slurm.nc"), netCDF4.Dataset("local.nc")
skip = {"run_time", "case_run_time", "case_file"}  # timings and paths differ by design
assert set(a.variables) == set(b.variables)
n = 0
for name in a.variables:
    if name in skip:
        continue
    x, y = a.variables[name][:], b.variables[name][:]
    if x.dtype.kind in "OUS":
        assert (np.asarray(x) == np.asarray(y)).all(), name
    else:
        assert np.array_equal(np.asarray(x, float), np.asarray(y, float), equal_nan=True), name
    n += 1
print(f"slurm.nc == local.nc on {n} variables")
PY

# scancel a member mid-run: 2 long lumped members
cat > long.sweep.toml <<TOML
[sweep]
name = "long"
base = "$src/cases/lumped_quickstart.toml"
[sweep.set]
solver.end_time = 15.0  # about 7 s of run: long enough to be cancelled mid-run
solver.run_in_distance = 0.0
output.rate = 5000.0
output.sync_interval = 0.5
[[sweep.axis]]
key = "wheelset.speed"
values = [60.0, 70.0]
TOML
out=$("$wtsim" sweep slurm long.sweep.toml --dir "$work/long" --submit) || fail "long sweep submit: $out"
job=$(echo "$out" | sed -n 's/^job //p')
for _ in $(seq 100); do squeue -h -t R -j "$job" -o %i | grep -q "_1$" && break; sleep 0.2; done
sleep 1
scancel "${job}_1"
wait_jobs 60 "$job" || fail "cancelled job did not end"
"$wtsim" sweep collect long.sweep.toml --dir "$work/long" -o long1.nc | tee long1.txt
grep -q "collected 1 of 2 members" long1.txt || fail "the cancelled member is not reported as incomplete"
grep -Eq "member 1 .*(interrupted|running|missing)" long1.txt || fail "no status for the cancelled member"
"$wtsim" sweep run long.sweep.toml --dir "$work/long" --jobs 2 2>&1 | tee long_run.txt
grep -q "1 complete (skipped), 1 to run" long_run.txt || fail "sweep run did not resume the cancelled member"
"$wtsim" sweep collect long.sweep.toml --dir "$work/long" -o long2.nc --overwrite | grep -q "collected 2 of 2" \
  || fail "second sweep run did not complete the member"
# growth on Slurm: the driver job runs the loop, the generation's passages are an array job
grow_case=$src/tests/data/growth/small_growth.toml
out=$("$wtsim" grow "$grow_case" -o "$work/grow_slurm.nc" --generations 1 --slurm --submit --time 00:05:00) \
  || fail "grow --slurm --submit: $out"
echo "$out"
driver=$(echo "$out" | sed -n 's/^submitted .*driver.sbatch as job \([0-9]*\)$/\1/p')
[ -n "$driver" ] || fail "no driver job id printed"
"$wtsim" grow "$grow_case" -o "$work/grow_local.nc" --generations 1 --jobs 2 --progress none >/dev/null \
  || fail "grow --jobs 2"
wait_jobs 400 "$driver" || fail "growth driver job did not finish"
cat "$work"/grow_slurm.nc.work/slurm/*-grow_*.out
[ -s "$work/grow_slurm.nc.work/g00001_0.sbatch" ] || fail "the passages were not written as an array job"
grep -q "^#SBATCH --array=0-1$" "$work/grow_slurm.nc.work/g00001_0.sbatch" || fail "2 passages, not one array of 2"
"$py" - <<'PY' || fail "growth on Slurm differs from grow --jobs 2"
import netCDF4, numpy as np
a, b = netCDF4.Dataset("grow_slurm.nc"), netCDF4.Dataset("grow_local.nc")
assert a.getncattr("run_status") == "completed", a.getncattr("run_status")
assert set(a.variables) == set(b.variables)
n = 0
for name in a.variables:
    if name == "passage_wall_time":  # timings differ by design
        continue
    x, y = np.asarray(a.variables[name][:]), np.asarray(b.variables[name][:])
    assert x.shape == y.shape and (x.tobytes() == y.tobytes() if x.dtype.kind not in "OUS" else (x == y).all()), name
    n += 1
assert np.asarray(a.variables["generation_complete"][:]).sum() == 2  # generation 0 and 1
print(f"grow on Slurm == grow --jobs 2 bitwise on {n} variables")
PY

echo "slurm sweep test OK"
