#!/usr/bin/python3
"""Paper Table 2 side by side: wall time of a 0.2 s run with ISO 3095 random roughness for the six
wheelset x track combinations of cases/paper/, on this machine, against the paper's CPU minutes.

usage: bench/run_table2.py [--wtsim build/wtsim] [--end-time 0.2] [--resolution cases|paper]
                           [--threads 0|1|2] [--set key=value ...] [-o table.md]

--resolution paper runs the rails to 7 kHz as the paper does (its Table 2 models: ~1000 rail modes
and 200 wheelset modes to 7 kHz, 19 strips; here 2550 SAFE / 1763 Timoshenko modes per rail and
278 wheelset modes), which is what the issue's <= 60 s target for the full model refers to;
--resolution cases (default) keeps the cases' 10 kHz rails (docs/performance.md says why).

Each case runs once as a whole process (modal bases from the cache: run `wtsim check` on the
cases first, or let the first run build them; build time is reported separately by wtsim).
The wall time of the integration is the `wall_time_s` attribute of the output (model build,
static start and output included)."""
import argparse
import os
import sys
import tempfile

import netCDF4

from wtsim_runs import report, timed_run

# (case file, paper label, paper CPU minutes) — paper Table 2
CASES = [
    ("table2_rigid_timoshenko_discrete", "Rigid wheelset + Timoshenko beam track", 11),
    ("fig12_random_timoshenko_discrete", "Flexible wheelset + Timoshenko beam track", 23),
    ("table2_rigid_solid_continuous", "Rigid wheelset + 3D continuous supported track", 10),
    ("fig12_random_solid_continuous", "Flexible wheelset + 3D continuous supported track", 21),
    ("table2_rigid_solid_discrete", "Rigid wheelset + 3D discrete supported track", 31),
    ("fig12_random_solid_discrete", "Flexible wheelset + 3D discrete supported track", 43),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", default=os.path.join(root, "build", "wtsim"))
    p.add_argument("--end-time", default="0.2")
    p.add_argument("--resolution", choices=["cases", "paper"], default="cases",
                   help="paper: rails to 7 kHz as in the paper's Table 2 models")
    p.add_argument("--threads", default="0", help="solver.threads for every run (0: all, at most 2)")
    p.add_argument("--set", action="append", default=[], help="extra case overrides for every run")
    p.add_argument("--only", default="", help="comma-separated case names")
    p.add_argument("-o", "--output", default="")
    p.add_argument("--keep", default="", help="keep the run files in this folder (e.g. for paper_figures.py --reuse)")
    a = p.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        tmp = a.keep or scratch
        os.makedirs(tmp, exist_ok=True)
        for name, label, minutes in CASES:
            if a.only and name not in a.only.split(","):
                continue
            case = os.path.join(root, "cases", "paper", name + ".toml")
            out = os.path.join(tmp, name + ".nc")
            sets = ["solver.end_time=" + a.end_time, "solver.threads=" + a.threads]
            if a.resolution == "paper":
                sets.append("track.rail.f_max=7000")
            r, wall = timed_run(a.wtsim, case, out, sets + a.set)
            if r.returncode != 0:
                print(r.stderr, file=sys.stderr)
                rows.append((label, minutes, float("nan"), "failed", ""))
                continue
            with netCDF4.Dataset(out) as ds:
                stats = ds.getncattr("solver_stats")
                model = ds.getncattr("model")
            rows.append((label, minutes, wall, stats, model))
            print(f"{label}: {wall:.1f} s ({minutes * 60 / wall:.0f}x faster than the paper)", file=sys.stderr)
    lines = ["| model options | paper CPU time (min) | wtsim wall time (s) | speed-up | model | solver statistics |",
             "|---|---|---|---|---|---|"]
    for label, minutes, wall, stats, model in rows:
        lines.append(f"| {label} | {minutes} | {wall:.1f} | {minutes * 60 / wall:.0f}x | {model} | {stats} |")
    report(lines, a.output)

if __name__ == "__main__":
    main()
