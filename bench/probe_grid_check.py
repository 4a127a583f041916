#!/usr/bin/python3
"""Parts of the lateral potential force −dU/dΔy at the static start of the paper's solid-rail case
(cases/paper/table2_rigid_solid_continuous.toml, no roughness, point reference + potential force)
for contact probe grid steps of 0.5, 1 and 2 mm (issue #15, finding 3: a part that changes with the
grid step is a discretisation artefact). The Timoshenko counterpart is the ctest
"coupled model: lateral potential force parts do not depend on the probe grid step".

usage: probe_grid_check.py --wtsim build/wtsim [--case CASE] [--workdir DIR] [--update docs/verification.md]
"""
import argparse
import os
import subprocess

import netCDF4

from wtsim_runs import update_section

HERE = os.path.dirname(os.path.abspath(__file__))
PARTS = ["lateral_potential_force_stiffness", "lateral_potential_force_rail_gradient",
         "lateral_potential_force_wheel_gradient", "lateral_potential_force_turning", "lateral_potential_force"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--wtsim", default="build/wtsim")
    ap.add_argument("--case", default=os.path.join(HERE, "..", "cases", "paper", "table2_rigid_solid_continuous.toml"))
    ap.add_argument("--workdir", default=".")
    ap.add_argument("--update", help="replace the generated section of this markdown file")
    a = ap.parse_args()
    rows = []
    for step in (0.5e-3, 1e-3, 2e-3):
        out = os.path.join(a.workdir, f"probe_grid_{step * 1e3:g}mm.nc")
        subprocess.run([a.wtsim, "run", a.case, "--set", "solver.end_time=2e-5", "--set", "solver.run_in_distance=0",
                        "--set", 'excitation.type="none"', "--set", 'contact.reference="point"', "--set",
                        "contact.lateral_potential_force=true", "--set", f"contact.probe_grid_step={step!r}", "-o", out,
                        "--overwrite"], check=True, capture_output=True)
        with netCDF4.Dataset(out) as d:
            rows.append((step, [float(d[p][0, 0]) for p in PARTS]))
    lines = [f"Left wheel at t = 0 (static start), `{os.path.basename(a.case)}` with `excitation.type = \"none\"`, "
             "`contact.reference = \"point\"`, `contact.lateral_potential_force = true`:", "",
             "| probe grid step, mm | " + " | ".join(p.replace("lateral_potential_force", "F_dy") for p in PARTS) + " |",
             "|---|" + "---|" * len(PARTS)]
    for step, v in rows:
        lines.append(f"| {step * 1e3:g} | " + " | ".join(f"{x:.4g}" for x in v) + " |")
    ref = rows[1][1]
    spread = [max(abs(r[1][i] - ref[i]) for r in rows) / max(abs(ref[i]), 1e-300) for i in range(len(PARTS))]
    lines.append("| largest change vs 1 mm | " + " | ".join(f"{100 * s:.2f} %" for s in spread) + " |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.update:
        update_section(a.update, "probe_grid_check", text)


if __name__ == "__main__":
    main()
