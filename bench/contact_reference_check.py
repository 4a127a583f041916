#!/usr/bin/python3
"""Static check of the lateral contact resultant against the full 3D half-space reference
(issue #15, finding 4): Fy/Fz of the frictionless normal contact, right wheel, S1002/UIC60 1:40,
Fz_track = 60 kN, over the reference's wheelset shifts, for the contact references "point" and
"patch", each without and with the lateral potential force.

Sign conventions: the reference gives the force on the rail with y to the right (the right rail's
field side) and z down; `wtsim contact` gives the force on the wheel with Y to the left and Z up.
The two flips cancel: Fy_ref / Fz_ref = lateral_force_track / vertical_force_track. The
reference shift y_ws > 0 moves the right wheel's flange toward its rail = `--side right --shift`.

Errors per variant: rms of Fy − Fy_ref in N and relative to the rms of Fy_ref; the largest
|Fy − Fy_ref| / Fy_ref over the shifts (Fy_ref = Fz tan|γ_ref|, i.e. relative to N·tan γ of the
reference); its shift. Also Fy/Fz at a second load (--second-load, default 30 kN) at the shifts
of --load-shifts, to show the load dependence of each variant (the point coupling's is zero).

usage: contact_reference_check.py --wtsim build/wtsim [--reference CSV] [--update docs/verification.md]
"""
import argparse
import csv
import json
import math
import os
import subprocess

from wtsim_runs import update_section

HERE = os.path.dirname(os.path.abspath(__file__))
# ../shared/reference beside the main checkout (/work/main) or beside the worktrees' folder (/work/wt/NAME)
CANDIDATES = [os.path.join(HERE, "..", *up, "shared", "reference", "contact_lateral_normal_60kN.csv")
              for up in (("..",), ("..", ".."))]
DEFAULT_CSV = next((os.path.normpath(c) for c in CANDIDATES if os.path.exists(c)), os.path.normpath(CANDIDATES[0]))


def contact(wtsim, shift_mm, reference, vertical_load, normal_energy="model"):
    out = subprocess.run([wtsim, "contact", "--side", "right", "--shift", repr(shift_mm * 1e-3), "--vertical-load",
                          repr(vertical_load), "--reference", reference, "--potential-force", "false", "--zero-roll",
                          "--normal-energy", normal_energy, "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def variants(wtsim, shift_mm, vertical_load):
    """Fy/Fz of the four variants at one shift (frictionless: Fy is the normal resultant)."""
    r = {}
    for reference in ("point", "patch"):
        j = contact(wtsim, shift_mm, reference, vertical_load)
        fz = j["vertical_force_track"]
        r[(reference, False)] = j["lateral_force_track"] / fz
        r[(reference, True)] = (j["lateral_force_track"] + j["lateral_potential_force"]) / fz
        r[(reference, "angle")] = j["contact_angle_" + reference]
        r[(reference, "offset")] = j["reference_offset_patch"] if reference == "patch" else 0.0
    # strip-law energy (contact.normal_energy): N along the geometric normal plus its own −dU/dΔy,
    # always included; frictionless, so the reference does not enter
    j = contact(wtsim, shift_mm, "point", vertical_load, "strip_law")
    r[("strip_law", True)] = j["lateral_force_track"] / j["vertical_force_track"]
    return r


def name(v):
    if v[0] == "strip_law":
        return "strip-law energy (N + its −dU/dΔy)"
    return f"{v[0]}{' + potential force' if v[1] else ''}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--wtsim", default="build/wtsim")
    ap.add_argument("--reference", default=DEFAULT_CSV)
    ap.add_argument("--second-load", type=float, default=30e3, help="N, vertical load of the load-dependence rows")
    ap.add_argument("--load-shifts", default="-2,0,0.5,1,2,4", help="mm, shifts of the load-dependence rows")
    ap.add_argument("--update", help="replace the generated section of this markdown file")
    a = ap.parse_args()

    with open(a.reference) as f:
        ref = [row for row in csv.DictReader(f)]
    keys = [("point", False), ("point", True), ("patch", False), ("patch", True), ("strip_law", True)]
    rows = []
    for row in ref:
        y = float(row["y_ws_mm"])
        fz = float(row["Fz_track_N"])
        rows.append((y, float(row["Fy_over_Fz"]), fz, float(row["geo_tan_gamma"]), variants(a.wtsim, y, fz)))

    lines = []
    lines.append("Fy/Fz of the frictionless contact (right wheel, S1002/UIC60 1:40, Fz_track = 60 kN) against the "
                 "exact half-space reference (`../shared/reference/contact_lateral_normal_60kN.csv`), "
                 f"{len(rows)} shifts from {rows[0][0]:g} to {rows[-1][0]:g} mm:")
    lines.append("")
    lines.append("| variant | rms error, N | rms error / rms Fy_ref | max \\|error\\| / Fy_ref (= N tan γ_ref) | at shift, mm "
                 "| shifts within 10 % | target met |")
    lines.append("|---|---|---|---|---|---|---|")
    ref_rms = math.sqrt(sum((r[1] * r[2]) ** 2 for r in rows) / len(rows))
    summary = {}
    for k in keys:
        err = [(r[4][k] - r[1]) * r[2] for r in rows]
        rel = [abs(e) / (r[1] * r[2]) for e, r in zip(err, rows)]
        rms = math.sqrt(sum(e * e for e in err) / len(err))
        worst = max(range(len(rel)), key=lambda i: rel[i])
        within = sum(1 for x in rel if x <= 0.10)
        summary[k] = (rms / ref_rms, rel[worst])
        lines.append(f"| {name(k)} | {rms:.0f} | {100 * rms / ref_rms:.1f} % | {100 * rel[worst]:.1f} % "
                     f"| {rows[worst][0]:g} | {within}/{len(rows)} | "
                     f"{'yes' if rms <= 0.05 * ref_rms and within == len(rows) else 'no'} |")
    lines.append("")
    lines.append(f"(rms of Fy_ref: {ref_rms:.0f} N; target: rms ≤ 5 % of it and every shift within 10 %.)")
    lines.append("")
    lines.append("Per shift (Fy/Fz; the error in % of the reference):")
    lines.append("")
    lines.append("| shift, mm | reference | rigid point (geo tan γ) | " + " | ".join(name(k) for k in keys) +
                 " | γ_patch − γ_point, mrad | s_ref, mm |")
    lines.append("|---|---|---|" + "---|" * len(keys) + "---|---|")
    for y, q, fz, geo, v in rows:
        cells = " | ".join(f"{v[k]:.4f} ({100 * (v[k] / q - 1):+.0f} %)" for k in keys)
        lines.append(f"| {y:g} | {q:.4f} | {geo:.4f} | {cells} | "
                     f"{1e3 * (v[('patch', 'angle')] - v[('point', 'angle')]):.2f} | {1e3 * v[('patch', 'offset')]:.2f} |")
    lines.append("")
    load = a.second_load
    lines.append(f"Load dependence: Fy/Fz at {load / 1e3:g} kN and 60 kN (the reference has 60 kN only; the elastic "
                 "resultant changes with the patch size, the rigid point's cannot):")
    lines.append("")
    lines.append("| shift, mm | " + " | ".join(f"{name(k)}: {load / 1e3:g} kN / 60 kN" for k in keys) + " |")
    lines.append("|---|" + "---|" * len(keys))
    for y in (float(x) for x in a.load_shifts.split(",")):
        lo, hi = variants(a.wtsim, y, load), variants(a.wtsim, y, 60e3)
        lines.append(f"| {y:g} | " + " | ".join(f"{lo[k]:.4f} / {hi[k]:.4f}" for k in keys) + " |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.update:
        update_section(a.update, "contact_reference_check", text)
    return summary


if __name__ == "__main__":
    main()
