#!/usr/bin/python3
"""Steadiness of the start without excitation (issue #15 finding 8).

usage: bench/run_drift.py [--wtsim build/wtsim] [--end-time 0.06] [--variants rolling,static-upright]
                          [-o table.md]

The clean reproduction of the issue: flexible wheelset, Timoshenko rails on continuous support,
EKP + FASTSIM, no roughness, no run-in, fixed 10 us steps, output every 0.1 ms. Without
excitation the moving-frame problem is time-invariant, so every contact force should stay at its
t = 0 value. Variants (overrides of that case):

  rolling          the defaults: solver.start = "rolling", track.rail.cant = "profile" (1:40)
  static-upright   solver.start = "static", track.rail.cant = "0" (the model before issue #15)
  static           solver.start = "static", canted rail
  upright          rolling start, upright rail

Printed per variant (left wheel; the right one is its mirror image): the longitudinal force at
t = 0, the normal force range max|N - N0| / N0 over [0, 5 ms] and over the whole run, the lateral
force (track Y) at 0, 10, 20, 40 ms and the end, its largest change |Fy - Fy0| / N0, the relative
lateral shift at 0 and at the end, and the static_start report.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import netCDF4
import numpy as np

CASE = """[case]
name = "drift"
description = "issue 15 drift reproduction: continuous support, Timoshenko rails, no roughness, no run-in"
[wheelset]
model = "flexible"
[track]
model = "flexible"
rail.section = "timoshenko"
support = "continuous"
[contact]
normal = "ekp"
[excitation]
type = "none"
[solver]
method = "imex-ark"
step_control = "fixed"
imex_table = "ARK436L2SA"
fixed_step = 1e-5
run_in_distance = 0.0
[output]
rate = 10000.0
"""

VARIANTS = {
    "rolling": [],
    "static-upright": ['solver.start="static"', 'track.rail.cant="0"'],
    "static": ['solver.start="static"'],
    "upright": ['track.rail.cant="0"'],
}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--wtsim", default="build/wtsim")
    ap.add_argument("--end-time", default="0.06")
    ap.add_argument("--variants", default="rolling,static-upright")
    ap.add_argument("-o", "--output")
    a = ap.parse_args(argv)
    lines = ["| variant | F_x(0) (N) | max\\|N−N0\\|/N0 0–5 ms / all | F_y at 0 / 10 / 20 / 40 ms / end (N) | max\\|F_y−F_y0\\|/N0 | Δy 0 / end (µm) | start |",
             "|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        case = os.path.join(tmp, "drift.toml")
        with open(case, "w") as fh:
            fh.write(CASE)
        for name in a.variants.split(","):
            out = os.path.join(tmp, name + ".nc")
            cmd = [a.wtsim, "run", case, "-o", out, "--overwrite", "--progress", "none", "--set",
                   "solver.end_time=" + a.end_time]
            for s in VARIANTS[name]:
                cmd += ["--set", s]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                raise SystemExit(r.stderr)
            with netCDF4.Dataset(out) as ds:
                t = np.asarray(ds["time"][:])
                N = np.asarray(ds["normal_contact_force"][:, 0])
                Fy = np.asarray(ds["lateral_force"][:, 0])
                Fx = np.asarray(ds["longitudinal_force"][:, 0])
                dy = np.asarray(ds["lateral_shift"][:, 0])
                start = str(ds.getncattr("static_start"))
            early = t <= 0.005 + 1e-9
            at = [Fy[np.argmin(np.abs(t - x))] for x in (0.0, 0.01, 0.02, 0.04)] + [Fy[-1]]
            lines.append(f"| {name} | {Fx[0]:.4g} | {np.max(np.abs(N[early] - N[0])) / N[0]:.2e} / "
                         f"{np.max(np.abs(N - N[0])) / N[0]:.2e} | " + " / ".join(f"{v:.1f}" for v in at) +
                         f" | {np.max(np.abs(Fy - Fy[0])) / N[0]:.2e} | {dy[0] * 1e6:.1f} / {dy[-1] * 1e6:.1f} | {start} |")
    text = f"end time {a.end_time} s, left wheel\n\n" + "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if a.output:
        with open(a.output, "w") as fh:
            fh.write(text)


if __name__ == "__main__":
    main()
