#!/usr/bin/python3
"""Growth performance (docs/performance.md "Corrugation growth"):
  1. one passage with and without the wear accumulation: the same resolved passage case run
     alternately as `wtsim run` (no wear) and `wtsim grow-passage` (wear sampled at every record),
     median wall time of --repeat pairs and the ratio;
  2. a growth run of cases/growth/a_pinned_pinned_discrete_300.toml (rigid wheelset + Timoshenko
     rails, 4 passages per generation over the 6 m section): seconds per generation, from which
     the 100-generation time is projected;
  3. the full model (flexible wheelset + solid rails) for one generation of the same case.

usage: bench/run_growth.py [--wtsim build/wtsim] [--generations 2] [--repeat 3] [--jobs 2]
                           [--skip-full] [-o growth_bench.md]
Runs are whole processes; modal bases come from the cache (the first run builds them)."""
import argparse
import glob
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import netCDF4

from wtsim_runs import report


def cpu_children():
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return u.ru_utime + u.ru_stime


def run(cmd, cpu=None):
    """Wall seconds of the whole process; appends its CPU seconds (user + system, children
    included) to `cpu` if given — the figure that a loaded machine does not inflate."""
    t0, c0 = time.monotonic(), cpu_children()
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout}\n{r.stderr}")
    if cpu is not None:
        cpu.append(cpu_children() - c0)
    return time.monotonic() - t0


def grow(wtsim, case, out, generations, jobs, sets=()):
    cmd = [wtsim, "grow", case, "-o", out, "--generations", str(generations), "--jobs", str(jobs),
           "--progress", "none", "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    cpu = []
    wall = run(cmd, cpu)
    with netCDF4.Dataset(out) as ds:
        passage_wall = ds.variables["passage_wall_time"][1:, :]
        done = int((ds.variables["generation_complete"][:] == 1.0).sum()) - 1
    return wall, done, passage_wall, cpu[0]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", default=os.path.join(root, "build", "wtsim"))
    p.add_argument("--generations", type=int, default=2)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--skip-full", action="store_true")
    p.add_argument("-o", "--output", default="")
    a = p.parse_args()
    case = os.path.join(root, "cases", "growth", "a_pinned_pinned_discrete_300.toml")
    tmp = tempfile.mkdtemp(prefix="wtsim_growth_bench_")
    lines = ["| quantity | value |", "|---|---|"]

    # 2. growth run of case (a); its passage cases serve for 1.
    out = os.path.join(tmp, "a.nc")
    wall, done, pw, cpu = grow(a.wtsim, case, out, a.generations, a.jobs)
    per_gen = wall / max(done, 1)
    lines.append(f"| case (a), rigid wheelset + Timoshenko rails, 4 passages/generation, 6 m section, "
                 f"--jobs {a.jobs}: wall time per generation | {per_gen:.1f} s (mean of {done}) |")
    lines.append(f"| ... one passage (median over the generations' passages) | "
                 f"{statistics.median(pw.ravel()):.1f} s |")
    lines.append(f"| ... projected 100 generations | {100 * per_gen / 60:.1f} min |")
    lines.append(f"| ... CPU time per generation (all passages, user + system) | {cpu / max(done, 1):.1f} s |")
    lines.append(f"| ... projected 100 generations on {a.jobs} idle cores (CPU time / {a.jobs}) | "
                 f"{100 * cpu / max(done, 1) / a.jobs / 60:.1f} min |")

    # 1. passage with and without wear
    passage = sorted(glob.glob(os.path.join(out + ".work", "g00001_p1.toml")))[0]
    with_wear, without = [], []
    for _ in range(a.repeat):  # alternating, so that a drifting machine load hits both alike
        run([a.wtsim, "run", passage, "--progress", "none", "--overwrite", "-o", os.path.join(tmp, "plain.nc")],
            without)
        run([a.wtsim, "grow-passage", passage, "--wear", os.path.join(tmp, "w.nc"), "--output",
             os.path.join(tmp, "r.nc")], with_wear)
    mw, mo = statistics.median(with_wear), statistics.median(without)  # CPU seconds
    lines.append(f"| one passage of (a) without wear accumulation (`wtsim run`), CPU, median of {a.repeat} | {mo:.2f} s |")
    lines.append(f"| the same with wear accumulation (`wtsim grow-passage`), CPU, median of {a.repeat} | {mw:.2f} s |")
    lines.append(f"| wear accumulation overhead | {100 * (mw / mo - 1):+.1f} % |")

    # 3. full model
    if not a.skip_full:
        wall, done, pw, cpu = grow(a.wtsim, case, os.path.join(tmp, "full.nc"), 1, a.jobs,
                                   ["wheelset.model=flexible", "track.rail.section=solid"])
        lines.append(f"| case (a) with the full model (flexible wheelset + solid rails): one generation | "
                     f"{wall:.1f} s wall, {cpu:.1f} s CPU (passages {statistics.median(pw.ravel()):.1f} s wall each) |")
    lines.append("")
    lines.append(f"Command: `bench/run_growth.py --generations {a.generations} --repeat {a.repeat} --jobs {a.jobs}`"
                 f"{' --skip-full' if a.skip_full else ''}; machine load varies (shared 2-core VM).")
    report(lines, a.output)


if __name__ == "__main__":
    main()
