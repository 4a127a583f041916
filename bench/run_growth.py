#!/usr/bin/python3
"""Growth performance (docs/performance.md "Corrugation growth"):
  1. one passage with and without the wear accumulation: the same resolved passage case run
     alternately as `wtsim run` (no wear) and `wtsim grow-passage` (wear sampled at every record),
     median wall time of --repeat pairs and the ratio;
  2. a growth run of cases/growth/a_pinned_pinned_discrete_300.toml (rigid wheelset + Timoshenko
     rails, 4 passages per generation over the 6 m section): seconds per generation, from which
     the 100-generation time is projected;
  3. the full model (flexible wheelset + solid rails, EKP + FASTSIM) for one generation of the
     same case: wall and CPU seconds per passage and per generation, 100 generations projected;
  4. the kill-safe update of the growth file over 100 generations of case (a)'s size, through
     the writer of `wtsim grow` without passages (build/bench/bench_growth_file).

usage: bench/run_growth.py [--wtsim build/wtsim] [--generations 2] [--repeat 3] [--jobs 2]
                           [--parts generations,wear,full,file] [--skip-full] [-o growth_bench.md]
                           [--docs docs/performance.md]
--docs replaces the marked block of each part that ran (`<!-- run_growth_PART: begin ... -->`).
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

from wtsim_runs import report, update_section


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


def load_average():
    return os.getloadavg()[0]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", default=os.path.join(root, "build", "wtsim"))
    p.add_argument("--file-bench", default="", help="bench_growth_file executable (default: next to --wtsim)")
    p.add_argument("--generations", type=int, default=2)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--parts", default="generations,wear,full,file")
    p.add_argument("--skip-full", action="store_true", help="the same as leaving 'full' out of --parts")
    p.add_argument("-o", "--output", default="")
    p.add_argument("--docs", default="", help="page with the run_growth_PART markers (docs/performance.md)")
    a = p.parse_args()
    parts = [x for x in a.parts.split(",") if x and not (x == "full" and a.skip_full)]
    case = os.path.join(root, "cases", "growth", "a_pinned_pinned_discrete_300.toml")
    tmp = tempfile.mkdtemp(prefix="wtsim_growth_bench_")
    blocks = {}
    command = f"`bench/run_growth.py --parts {','.join(parts)} --generations {a.generations} --repeat {a.repeat} --jobs {a.jobs}`"
    load0 = load_average()

    def block(lines):
        return ["| quantity | value |", "|---|---|"] + lines + [
            "", f"Command: {command}; load average {load0:.1f} at the start, {load_average():.1f} at the end "
            f"(shared 2-core VM: only the CPU figures are comparable between runs)."]

    # 2. growth run of case (a); its passage cases serve for 1.
    out = os.path.join(tmp, "a.nc")
    if "generations" in parts or "wear" in parts:
        wall, done, pw, cpu = grow(a.wtsim, case, out, a.generations if "generations" in parts else 1, a.jobs)
        per_gen = wall / max(done, 1)
    if "generations" in parts:
        blocks["generations"] = block([
            f"| case (a), rigid wheelset + Timoshenko rails, 4 passages/generation, 6 m section, "
            f"--jobs {a.jobs}: wall time per generation | {per_gen:.1f} s (mean of {done}) |",
            f"| ... one passage (median over the generations' passages) | {statistics.median(pw.ravel()):.1f} s |",
            f"| ... projected 100 generations | {100 * per_gen / 60:.1f} min |",
            f"| ... CPU time per generation (all passages, user + system) | {cpu / max(done, 1):.1f} s |",
            f"| ... projected 100 generations on {a.jobs} idle cores (CPU time / {a.jobs}) | "
            f"{100 * cpu / max(done, 1) / a.jobs / 60:.1f} min |"])

    # 1. passage with and without wear
    if "wear" in parts:
        passage = sorted(glob.glob(os.path.join(out + ".work", "g00001_p1.toml")))[0]
        with_wear, without = [], []
        for _ in range(a.repeat):  # alternating, so that a drifting machine load hits both alike
            run([a.wtsim, "run", passage, "--progress", "none", "--overwrite", "-o", os.path.join(tmp, "plain.nc")],
                without)
            run([a.wtsim, "grow-passage", passage, "--wear", os.path.join(tmp, "w.nc"), "--output",
                 os.path.join(tmp, "r.nc")], with_wear)
        mw, mo = statistics.median(with_wear), statistics.median(without)  # CPU seconds
        blocks["wear"] = block([
            f"| one passage of (a) without wear accumulation (`wtsim run`), CPU, median of {a.repeat} | {mo:.2f} s |",
            f"| the same with wear accumulation (`wtsim grow-passage`), CPU, median of {a.repeat} | {mw:.2f} s |",
            f"| wear accumulation overhead | {100 * (mw / mo - 1):+.1f} % |"])

    # 3. full model: flexible wheelset + solid (SAFE) rails, EKP + FASTSIM
    if "full" in parts:
        wall, done, pw, cpu = grow(a.wtsim, case, os.path.join(tmp, "full.nc"), 1, a.jobs,
                                   ["wheelset.model=flexible", "track.rail.section=solid", "contact.normal=ekp"])
        passages = pw.size
        blocks["full"] = block([
            f"| case (a) with the full model (flexible wheelset + solid rails, EKP + FASTSIM), one generation of "
            f"{passages} passages, --jobs {a.jobs}: wall time | {wall:.1f} s |",
            f"| ... CPU time of the generation (all passages, user + system) | {cpu:.1f} s |",
            f"| ... CPU time per passage | {cpu / passages:.1f} s |",
            f"| ... wall time per passage (median, as the passages report it) | {statistics.median(pw.ravel()):.1f} s |",
            f"| ... projected 100 generations on {a.jobs} idle cores (CPU time / {a.jobs}) | "
            f"{100 * cpu / a.jobs / 3600:.1f} h |"])

    # 4. growth file update over 100 generations of case (a)'s size
    if "file" in parts:
        exe = a.file_bench or os.path.join(os.path.dirname(os.path.abspath(a.wtsim)), "bench", "bench_growth_file")
        t0, c0 = time.monotonic(), cpu_children()
        blocks0 = resource.getrusage(resource.RUSAGE_CHILDREN).ru_oublock  # 512-byte blocks written
        r = subprocess.run([exe, "--generations", "100", "--dir", os.path.join(tmp, "file")], capture_output=True,
                           text=True)
        if r.returncode != 0:
            sys.exit(f"failed ({r.returncode}): {exe}\n{r.stdout}\n{r.stderr}")
        total = r.stdout.strip().splitlines()[-1]  # "total: N appends T s (largest, mean), file M MB, ..."
        blocks["file"] = block([
            f"| growth file of case (a)'s size (12000 × 40 cells, both rails), 101 appends through the writer of "
            f"`wtsim grow` | {total.removeprefix('total: ')} |",
            f"| ... CPU time (user + system) | {cpu_children() - c0:.1f} s |",
            f"| ... bytes written to storage (getrusage ru_oublock × 512) | "
            f"{512e-9 * (resource.getrusage(resource.RUSAGE_CHILDREN).ru_oublock - blocks0):.1f} GB |"])

    lines = []
    for name in ("generations", "wear", "full", "file"):
        if name in blocks:
            lines += [f"**{name}**", ""] + blocks[name] + [""]
            if a.docs:
                update_section(a.docs, f"run_growth_{name}", "\n".join(blocks[name]) + "\n", script="run_growth")
    report(lines, a.output)


if __name__ == "__main__":
    main()
