#!/usr/bin/python3
"""Set-up cost (model build from the modal cache + static / rolling start) of the full model and
its variants: `wtsim run` of 2 output steps per variant, after one warm-up run that fills the
cache. Per variant: the set-up CPU time (the output's `setup_cpu_time_s`, median of --repeat
runs), the part of it in the model build (`setup_model_build_cpu_time_s`, where the build writes
it), the whole process's system CPU time and minor page faults (first touches of memory, cache
reads), the static start's work
(its `static_start` summary), and with --callgrind the instruction counts (valgrind
--tool=callgrind, one run) of the whole process, of the model build (`io::build_model`) and of
the start (`CoupledModel::static_equilibrium`). With --baseline OLD_WTSIM every run of this build
is paired with one of OLD_WTSIM (alternating, same load), and the table shows both, old → new.
Writes a Markdown table (stdout, --output, or --update docs/performance.md between the
run_setup markers).

  /usr/bin/python3 bench/run_setup.py [--wtsim build/wtsim] [--baseline OLD] [--repeat 3] [--callgrind] [--only LABEL ...]
"""
import argparse
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile

import netCDF4

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wtsim_runs import report, timed_run, update_section  # noqa: E402

CASE = "cases/paper/fig12_random_solid_discrete.toml"
BASE = ["track.rail.f_max=7000", "solver.run_in_distance=0", "solver.end_time=2e-5", "solver.threads=1"]
VARIANTS = [
    ("full model, rolling start", []),
    ("full model, static start", ["solver.start=static"]),
    ("flexible wheelset, continuous support", ["track.support=continuous"]),
    ("rigid wheelset, continuous support", ["wheelset.model=rigid", "track.support=continuous"]),
    ("rigid wheelset, discrete support", ["wheelset.model=rigid"]),
    ("rigid wheelset, Timoshenko rails", ["wheelset.model=rigid", "track.rail.section=timoshenko"]),
    ("Hertz normal contact", ["contact.normal=hertz"]),
]
PARTS = [("build", r"wtsim::io::build_model\("), ("start", r"CoupledModel::static_equilibrium\(double\)")]


def instructions(wtsim, out, sets):
    """Instruction counts (whole process, model build, start) of one `wtsim run` under callgrind."""
    cg = out + ".cg"
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + cg, wtsim, "run", CASE,
           "--progress", "none", "--overwrite", "-o", out]
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    m = re.search(r"Collected : (\d+)", r.stderr)
    if r.returncode != 0 or not m:
        sys.exit("callgrind run failed:\n" + r.stderr[-2000:])
    annotated = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", cg],
                               capture_output=True, text=True).stdout
    os.remove(cg)
    counts = {"total": int(m.group(1))}
    for name, pattern in PARTS:
        for line in annotated.splitlines():
            if re.search(pattern, line):
                counts[name] = int(line.split()[0].replace(",", ""))
                break
    return counts


def one_run(wtsim, out, sets, label):
    """(set-up CPU s, model build CPU s or None, process system CPU s, minor page faults, static start summary)"""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    r, _ = timed_run(wtsim, CASE, out, sets)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        sys.exit(f"{label}: {wtsim} run failed:\n{r.stderr[-2000:]}")
    with netCDF4.Dataset(out) as d:
        names = d.ncattrs()
        build = float(d.getncattr("setup_model_build_cpu_time_s")) if "setup_model_build_cpu_time_s" in names else None
        return (float(d.getncattr("setup_cpu_time_s")), build, after.ru_stime - before.ru_stime,
                after.ru_minflt - before.ru_minflt, d.getncattr("static_start"))


def measure(binaries, sets, label, repeat, callgrind, tmp):
    """Per binary: medians over `repeat` alternating runs, and the callgrind counts."""
    outs = [os.path.join(tmp, f"s{i}.nc") for i in range(len(binaries))]
    for b, o in zip(binaries, outs):
        one_run(b, o, sets, label)  # warm-up: fills the modal cache
    runs = [[] for _ in binaries]
    for _ in range(repeat):
        for i, (b, o) in enumerate(zip(binaries, outs)):
            runs[i].append(one_run(b, o, sets, label))
    results = []
    for i, b in enumerate(binaries):
        builds = [x[1] for x in runs[i] if x[1] is not None]
        work = re.search(r"(\d+) Newton iterations, (\d+) residual evaluations", runs[i][-1][4])
        results.append({
            "setup": statistics.median(x[0] for x in runs[i]),
            "build": statistics.median(builds) if builds else None,
            "sys": statistics.median(x[2] for x in runs[i]),
            "faults": statistics.median(x[3] for x in runs[i]),
            "work": f"{work.group(1)} / {work.group(2)}" if work else runs[i][-1][4],
            "counts": instructions(b, outs[i], sets) if callgrind else {},
        })
    return results


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--wtsim", default="build/wtsim")
    ap.add_argument("--baseline", default="", help="an older wtsim, run alternately with --wtsim")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--callgrind", action="store_true")
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--output", default="")
    ap.add_argument("--update", default="", help="page whose run_setup section is replaced")
    a = ap.parse_args()
    binaries = [a.baseline, a.wtsim] if a.baseline else [a.wtsim]
    load = os.getloadavg()[0]
    paired = " (old → new: --baseline, runs alternating)" if a.baseline else ""
    lines = [f"Command: `bench/run_setup.py{' --callgrind' if a.callgrind else ''}{' --baseline OLD' if a.baseline else ''} "
             f"--repeat {a.repeat}`; case `{CASE}` with `{' '.join('--set ' + s for s in BASE)}`; load average at the "
             f"start {load:.1f} on {os.cpu_count()} cores. CPU times: medians of {a.repeat} runs after a warm-up run "
             f"that fills the cache{paired}; instructions: one callgrind run each.",
             "",
             "| variant | set-up CPU (s) | of which model build (s) | process system CPU (s) | page faults (k) | "
             "instructions: whole run | model build | static start | Newton iterations / residual evaluations |",
             "|---|---|---|---|---|---|---|---|---|"]

    def cell(values, fmt):
        shown = ["-" if v is None else fmt(v) for v in values]
        return " → ".join(shown)

    giga = lambda v: f"{v / 1e9:.2f}e9"  # noqa: E731
    with tempfile.TemporaryDirectory() as tmp:
        for label, extra in VARIANTS:
            if a.only and label not in a.only:
                continue
            res = measure(binaries, BASE + extra, label, a.repeat, a.callgrind, tmp)
            counts = lambda k: cell([r["counts"].get(k) for r in res], giga)  # noqa: E731
            lines.append(f"| {label} | {cell([r['setup'] for r in res], lambda v: f'{v:.2f}')} | "
                         f"{cell([r['build'] for r in res], lambda v: f'{v:.2f}')} | "
                         f"{cell([r['sys'] for r in res], lambda v: f'{v:.2f}')} | "
                         f"{cell([r['faults'] for r in res], lambda v: f'{v / 1e3:.1f}')} | {counts('total')} | {counts('build')} | "
                         f"{counts('start')} | {cell([r['work'] for r in res], str)} |")
    text = "\n".join(lines) + "\n"
    if a.update:
        update_section(a.update, "run_setup", text)
    report(lines, a.output)


if __name__ == "__main__":
    main()
