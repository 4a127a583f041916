#!/usr/bin/python3
"""Set-up cost (model build from the modal cache + static / rolling start) of the full model and
its variants: `wtsim run` of 2 output steps per variant, after one warm-up run that fills the
cache; the set-up CPU time is the output's `setup_cpu_time_s` (median of --repeat runs), the
static start's work its `static_start` summary, and with --callgrind the instruction count of the
whole process (valgrind --tool=callgrind, one run). Writes a Markdown table (stdout, --output,
or --update docs/performance.md between the run_setup markers).

  /usr/bin/python3 bench/run_setup.py [--wtsim build/wtsim] [--repeat 3] [--callgrind] [--only LABEL ...]
"""
import argparse
import os
import re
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
    ("continuous support", ["track.support=continuous"]),
    ("rigid wheelset", ["wheelset.model=rigid"]),
    ("Hertz normal contact", ["contact.normal=hertz"]),
]


def instructions(wtsim, out, sets):
    """Instruction count of one whole `wtsim run` under callgrind."""
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out + ".cg", wtsim, "run", CASE,
           "--progress", "none", "--overwrite", "-o", out]
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    os.remove(out + ".cg")
    m = re.search(r"Collected : (\d+)", r.stderr)
    if r.returncode != 0 or not m:
        sys.exit("callgrind run failed:\n" + r.stderr[-2000:])
    return int(m.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--wtsim", default="build/wtsim")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--callgrind", action="store_true")
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--output", default="")
    ap.add_argument("--update", default="", help="page whose run_setup section is replaced")
    a = ap.parse_args()
    load = os.getloadavg()[0]
    lines = [f"Command: `bench/run_setup.py{' --callgrind' if a.callgrind else ''} --repeat {a.repeat}`; case "
             f"`{CASE}` with `{' '.join('--set ' + s for s in BASE)}`; load average at the start {load:.1f} "
             f"on {os.cpu_count()} cores (CPU times: median of {a.repeat} runs after a warm-up run that fills the cache).",
             "",
             "| variant | set-up CPU (s) | instructions (whole run) | static start |",
             "|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "s.nc")
        for label, extra in VARIANTS:
            if a.only and label not in a.only:
                continue
            sets = BASE + extra
            r, _ = timed_run(a.wtsim, CASE, out, sets)  # warm-up: fills the modal cache
            if r.returncode != 0:
                sys.exit(f"{label}: wtsim run failed:\n{r.stderr[-2000:]}")
            cpu = []
            for _ in range(a.repeat):
                r, _ = timed_run(a.wtsim, CASE, out, sets)
                if r.returncode != 0:
                    sys.exit(f"{label}: wtsim run failed:\n{r.stderr[-2000:]}")
                with netCDF4.Dataset(out) as d:
                    cpu.append(float(d.getncattr("setup_cpu_time_s")))
                    start = d.getncattr("static_start")
            count = f"{instructions(a.wtsim, out, sets) / 1e9:.2f}e9" if a.callgrind else "-"
            work = re.search(r"(\d+ Newton iterations, \d+ residual evaluations)", start)
            lines.append(f"| {label} | {statistics.median(cpu):.2f} | {count} | {work.group(1) if work else start} |")
    text = "\n".join(lines) + "\n"
    if a.update:
        update_section(a.update, "run_setup", text)
    report(lines, a.output)


if __name__ == "__main__":
    main()
