#!/usr/bin/python3
"""Overhead of `wtsim sweep` (issue #16): the local pool + task wrapper per member, and
`sweep collect` of many lumped members.

usage: bench/run_sweep_overhead.py [--wtsim build/wtsim] [--members 20] [--repeats 3]
                                   [--collect-members 1000] [--jobs 2] [--work DIR] [-o table.md]

1. Pool + task overhead per member (whole process). A sweep of --members tiny lumped members
   (lumped quickstart, 1 ms simulated, no run-in) is run with `wtsim sweep run --jobs 1`; the same
   resolved members are run as plain sequential `wtsim run CASE --set ...` processes. Both are
   whole-process wall times, interleaved, --repeats pairs; overhead per member =
   (sweep run − sum of plain runs) / members, median over the pairs. It contains the manifest
   check and expansion of the parent, one extra fork/exec, reading the manifest and resolving
   the case again in the task, and the completeness check.
2. Collect: --collect-members lumped members (10 ms simulated at 20 kHz: 201 records of 9
   channels) are run with --jobs, then `wtsim sweep collect` is timed (median of 3). With
   --work DIR of an earlier invocation the complete members are reused (sweep run resumes).
"""
import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

from wtsim_runs import report

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)


def write_sweep(path, base, n, end_time, run_in):
    with open(path, "w") as f:
        f.write(f'[sweep]\nname = "bench"\nbase = "{base}"\n[sweep.set]\nsolver.end_time = {end_time}\n'
                f'solver.run_in_distance = {run_in}\noutput.rate = 20000.0\n'
                f'[[sweep.axis]]\nkey = "wheelset.speed"\nstart = 40.0\nstop = 80.0\nnum = {n}\n')


def timed(cmd, cpu=None):
    """Wall time of the whole process; its CPU time (user + sys) is appended to `cpu` if given."""
    u0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True)
    dt = time.monotonic() - t0
    u1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{r.stdout}\n{r.stderr}")
    if cpu is not None:
        cpu.append(u1.ru_utime - u0.ru_utime + u1.ru_stime - u0.ru_stime)
    return dt


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", default=os.path.join(SRC, "build", "wtsim"))
    p.add_argument("--members", type=int, default=20)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--collect-members", type=int, default=1000)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--work", default="", help="work directory (default: a new temporary one)")
    p.add_argument("-o", "--output", default="")
    a = p.parse_args()
    base = os.path.join(SRC, "cases", "lumped_quickstart.toml")
    work = a.work or tempfile.mkdtemp(prefix="wtsim_sweep_bench_")
    os.makedirs(work, exist_ok=True)
    lines = ["| quantity | value | command |", "|---|---|---|"]

    sweep = os.path.join(work, "tiny.sweep.toml")
    write_sweep(sweep, base, a.members, 0.001, 0.0)
    manifest = os.path.join(work, "tiny.json")
    timed([a.wtsim, "sweep", "plan", sweep, "--no-calibrate", "--dir", os.path.join(work, "x"), "-o", manifest])
    members = json.load(open(manifest))["members"]
    overheads, sweeps, plains = [], [], []
    for r in range(a.repeats):
        d = os.path.join(work, f"pool{r}")
        shutil.rmtree(d, ignore_errors=True)
        t_sweep = timed([a.wtsim, "sweep", "run", sweep, "--dir", d, "--jobs", "1"])
        t_plain = 0.0
        for m in members:
            cmd = [a.wtsim, "run", base, "--progress", "none", "--overwrite", "-o", os.path.join(work, "plain.nc")]
            for s in m["overrides"]:
                cmd += ["--set", s]
            t_plain += timed(cmd)
        sweeps.append(t_sweep)
        plains.append(t_plain)
        overheads.append((t_sweep - t_plain) / len(members))
    lines.append(f"| pool + task overhead per member (median of {a.repeats} pairs) | "
                 f"{statistics.median(overheads) * 1e3:.0f} ms | sweep run --jobs 1 of {len(members)} members "
                 f"({statistics.median(sweeps):.2f} s) vs {len(members)} plain `wtsim run` "
                 f"({statistics.median(plains):.2f} s) |")

    big = os.path.join(work, "big.sweep.toml")
    write_sweep(big, base, a.collect_members, 0.01, 0.0)
    d = os.path.join(work, "big")
    reused = os.path.isdir(os.path.join(d, "members"))
    t_run = timed([a.wtsim, "sweep", "run", big, "--dir", d, "--jobs", str(a.jobs)])
    cpu = []
    t_collect = statistics.median(
        timed([a.wtsim, "sweep", "collect", big, "--dir", d, "-o", os.path.join(work, "big.nc"), "--overwrite"], cpu)
        for _ in range(3))
    load = os.getloadavg()[0]
    if reused:
        lines.append(f"| sweep run of {a.collect_members} complete lumped members (all skipped) | {t_run:.1f} s | "
                     f"resume check of {work} |")
    else:
        lines.append(f"| sweep run of {a.collect_members} lumped members (10 ms, 201 records) | {t_run:.1f} s | "
                     f"--jobs {a.jobs} ({t_run / a.collect_members * 1e3:.0f} ms per member) |")
    lines.append(f"| sweep collect of {a.collect_members} lumped members (median of 3) | {t_collect:.2f} s wall, "
                 f"{statistics.median(cpu):.2f} s CPU | min/max/rms of every channel, band levels of the contact "
                 f"force, contact-loss counts; load average {load:.1f} on {os.cpu_count()} cores |")
    report(lines, a.output)


if __name__ == "__main__":
    main()
