#!/usr/bin/python3
"""Accuracy against cost of the time integration: contact forces of one case run with fixed steps
and with adaptive tolerances, compared with a fine fixed-step reference run.

usage: bench/run_accuracy.py [--case cases/paper/fig12_random_solid_discrete.toml] [--end-time 0.01]
                             [--reference-step 2.5e-6] [-o table.md]

Error measures over the records: rms and max of the difference of the vertical and the lateral
contact force (track axes, left wheel) to the reference, relative to the rms of the reference's
dynamic part (its deviation from the mean)."""
import argparse
import os
import sys
import tempfile

import netCDF4
import numpy as np

from wtsim_runs import report, timed_run

# the case's own integration settings are overridden by every run (default table ARK436L2SA)
RUNS = [
    ("fixed 2e-5 s", ["solver.step_control=\"fixed\"", "solver.fixed_step=2e-5"]),
    ("fixed 1e-5 s", ["solver.step_control=\"fixed\"", "solver.fixed_step=1e-5"]),
    ("fixed 5e-6 s", ["solver.step_control=\"fixed\"", "solver.fixed_step=5e-6"]),
    ("ARK548L2SA fixed 2e-5 s", ["solver.imex_table=\"ARK548L2SA\"", "solver.step_control=\"fixed\"", "solver.fixed_step=2e-5"]),
    ("ARK324L2SA fixed 5e-6 s", ["solver.imex_table=\"ARK324L2SA\"", "solver.step_control=\"fixed\"", "solver.fixed_step=5e-6"]),
    ("rail f_max 7 kHz, fixed 1e-5 s", ["track.rail.f_max=7000", "solver.step_control=\"fixed\"", "solver.fixed_step=1e-5"]),
    ("adaptive rtol 1e-3", ["solver.step_control=\"adaptive\"", "solver.relative_tolerance=1e-3", "solver.absolute_tolerance=1e-7"]),
    ("adaptive rtol 1e-4", ["solver.step_control=\"adaptive\"", "solver.relative_tolerance=1e-4", "solver.absolute_tolerance=1e-8"]),
    ("adaptive rtol 1e-5", ["solver.step_control=\"adaptive\"", "solver.relative_tolerance=1e-5", "solver.absolute_tolerance=1e-9"]),
    ("adaptive rtol 1e-6", ["solver.step_control=\"adaptive\"", "solver.relative_tolerance=1e-6", "solver.absolute_tolerance=1e-10"]),
    # the contact's stiffness and creep damping implicit (solver.implicit_contact): steps by accuracy
    ("implicit contact, fixed 2.5e-6 s (splitting check)", ["solver.implicit_contact=true", "solver.step_control=\"fixed\"",
                                                           "solver.fixed_step=2.5e-6"]),
    ("implicit contact, fixed 2e-5 s", ["solver.implicit_contact=true", "solver.step_control=\"fixed\"", "solver.fixed_step=2e-5"]),
    ("implicit contact, ARK548L2SA fixed 2e-5 s", ["solver.implicit_contact=true", "solver.imex_table=\"ARK548L2SA\"",
                                                   "solver.step_control=\"fixed\"", "solver.fixed_step=2e-5"]),
    ("implicit contact, adaptive rtol 1e-3", ["solver.implicit_contact=true", "solver.step_control=\"adaptive\"",
                                              "solver.relative_tolerance=1e-3", "solver.absolute_tolerance=1e-7"]),
    ("implicit contact, adaptive rtol 1e-4", ["solver.implicit_contact=true", "solver.step_control=\"adaptive\"",
                                              "solver.relative_tolerance=1e-4", "solver.absolute_tolerance=1e-8"]),
]


def run(wtsim, case, end_time, sets, out, extra):
    r, wall = timed_run(wtsim, case, out, ["solver.end_time=" + end_time, "solver.run_in_distance=0",
                                           "solver.imex_table=\"ARK436L2SA\"", *extra, *sets])
    if r.returncode != 0:
        raise SystemExit(r.stderr)
    with netCDF4.Dataset(out) as ds:
        fz = np.asarray(ds["vertical_force"][:, 0])
        fy = np.asarray(ds["lateral_force"][:, 0])
        stats = ds.getncattr("solver_stats")
    return wall, fz, fy, stats


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", default=os.path.join(root, "build", "wtsim"))
    p.add_argument("--case", default=os.path.join(root, "cases", "paper", "fig12_random_solid_discrete.toml"))
    p.add_argument("--end-time", default="0.01")
    p.add_argument("--reference-step", default="2.5e-6")
    p.add_argument("--set", action="append", default=[], help="extra case overrides for every run (e.g. track.rail.f_max=7000)")
    p.add_argument("--only", default="", help="run only the rows whose label contains one of these comma-separated texts")
    p.add_argument("-o", "--output", default="")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        ref_wall, rz, ry, ref_stats = run(a.wtsim, a.case, a.end_time,
                                          ["solver.step_control=\"fixed\"", "solver.fixed_step=" + a.reference_step],
                                          os.path.join(tmp, "ref.nc"), a.set)
        sz, sy = np.std(rz), np.std(ry)
        lines = [f"Reference: fixed {a.reference_step} s, {ref_wall:.1f} s wall ({ref_stats}); dynamic rms "
                 f"vertical {sz:.0f} N, lateral {sy:.0f} N.", "",
                 "| integration | wall time (s) | vertical rms err | vertical max err | lateral rms err | lateral max err | statistics |",
                 "|---|---|---|---|---|---|---|"]
        for label, sets in RUNS:
            if a.only and not any(part in label for part in a.only.split(",")):
                continue
            wall, fz, fy, stats = run(a.wtsim, a.case, a.end_time, sets, os.path.join(tmp, "r.nc"), a.set)
            ez, ey = fz - rz, fy - ry
            lines.append(f"| {label} | {wall:.1f} | {np.sqrt(np.mean(ez**2)) / sz:.2e} | {np.max(np.abs(ez)) / sz:.2e} | "
                         f"{np.sqrt(np.mean(ey**2)) / sy:.2e} | {np.max(np.abs(ey)) / sy:.2e} | {stats} |")
            print(lines[-1], file=sys.stderr)
    report(lines, a.output)

if __name__ == "__main__":
    main()
