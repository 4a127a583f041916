#!/usr/bin/python3
"""Load dependence of the lateral contact resultant (issue #15, finding 4): Fy/Fz of the
frictionless normal contact, right wheel, S1002/UIC60 1:40, at several vertical loads and shifts,
for the coupled model's references ("point", "patch", EKP normal problem) and the strip-law energy
(calibrated at each load), and N at the half-space solution's approach, against the repo's exact
half-space normal solver (`wtsim contact --normal halfspace`, model/contact/halfspace_normal.hpp)
with the patch-resultant direction. At 60 kN the half-space solver is itself checked against the
CONTACT reference (`../shared/reference/contact_lateral_normal_60kN.csv`) where it has the shift.

Conventions as bench/contact_reference_check.py (force on the wheel, Y left, Z up; --side right
--shift y_ws; roll held at zero).

usage: contact_load_check.py --wtsim build/wtsim [--update docs/verification.md]
"""
import argparse
import csv
import json
import math
import subprocess

from contact_reference_check import DEFAULT_CSV
from wtsim_runs import update_section


def contact(wtsim, shift_mm, normal, reference, cell, normal_energy="model", load=None, approach=None,
            calibration=None):
    cmd = [wtsim, "contact", "--side", "right", "--shift", repr(shift_mm * 1e-3), "--normal", normal, "--reference",
           reference, "--potential-force", "false", "--zero-roll", "--json", "--normal-energy", normal_energy]
    cmd += ["--vertical-load", repr(load)] if approach is None else ["--approach", repr(approach)]
    if calibration is not None:
        cmd += ["--strip-law-calibration-load", repr(calibration)]
    if normal == "halfspace":
        cmd += ["--halfspace-cell", repr(cell)]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def fy_over_fz(j):
    return j["lateral_force_track"] / j["vertical_force_track"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--wtsim", default="build/wtsim")
    ap.add_argument("--reference", default=DEFAULT_CSV)
    ap.add_argument("--loads", default="30e3,60e3,90e3", help="N, vertical loads")
    ap.add_argument("--shifts", default="-2,-1,0,0.3,0.5,1,2,4", help="mm (one-region contacts)")
    ap.add_argument("--cell", type=float, default=4e-4,
                    help="m, half-space cell (0.4 mm: Fy/Fz within 1e-5 of 0.2 mm at 0 mm, 60 kN)")
    ap.add_argument("--update", help="replace the generated section of this markdown file")
    ap.add_argument("--contact-page", help="also replace the strip-law summary section of this page (docs/contact.md)")
    a = ap.parse_args()
    loads = [float(x) for x in a.loads.split(",")]
    shifts = [float(x) for x in a.shifts.split(",")]
    with open(a.reference) as f:
        contact_ref = {float(r["y_ws_mm"]): float(r["Fy_over_Fz"]) for r in csv.DictReader(f)}

    res = {}  # (shift, load) -> dict
    normal = {}  # (shift, load) -> N of EKP and of the strip law at the half-space solution's approach / its N
    for y in shifts:
        for load in loads:
            hs = contact(a.wtsim, y, "halfspace", "patch", a.cell, load=load)
            res[(y, load)] = {
                "halfspace": fy_over_fz(hs),
                "patch": fy_over_fz(contact(a.wtsim, y, "ekp", "patch", a.cell, load=load)),
                "point": fy_over_fz(contact(a.wtsim, y, "ekp", "point", a.cell, load=load)),
                "strip_law": fy_over_fz(contact(a.wtsim, y, "ekp", "point", a.cell, "strip_law", load=load)),
            }
            # the same approach δ (the table gap's, shared by all three) → N; the strip law
            # calibrated at this load on the centred row, as in the rows above
            d, n_hs = hs["approach"], hs["normal_force"]
            normal[(y, load)] = {
                "approach": d,
                "ekp": contact(a.wtsim, y, "ekp", "point", a.cell, approach=d)["normal_force"] / n_hs - 1,
                "strip_law": contact(a.wtsim, y, "ekp", "point", a.cell, "strip_law", approach=d,
                                     calibration=load)["normal_force"] / n_hs - 1,
            }

    kn = lambda load: f"{load / 1e3:g} kN"
    lines = [f"Fy/Fz (right wheel, S1002/UIC60 1:40, frictionless, roll 0) against the exact half-space solver "
             f"(`wtsim contact --normal halfspace`, {a.cell * 1e3:g} mm cells, patch-resultant direction); "
             "error of each variant in % of the half-space value:", ""]
    lines.append("| shift, mm | " + " | ".join(f"{kn(l)}: half-space | {kn(l)}: patch | {kn(l)}: point | {kn(l)}: strip law" for l in loads) +
                 " | 60 kN: CONTACT reference (half-space error) |")
    lines.append("|---|" + "---|---|---|---|" * len(loads) + "---|")
    for y in shifts:
        cells = []
        for l in loads:
            r = res[(y, l)]
            h = r["halfspace"]
            cells.append(f"{h:.4f} | {r['patch']:.4f} ({100 * (r['patch'] / h - 1):+.1f} %) | "
                         f"{r['point']:.4f} ({100 * (r['point'] / h - 1):+.1f} %) | "
                         f"{r['strip_law']:.4f} ({100 * (r['strip_law'] / h - 1):+.1f} %)")
        ref60 = contact_ref.get(y)
        h60 = res.get((y, 60e3), {}).get("halfspace")
        last = f"{ref60:.4f} ({100 * (h60 / ref60 - 1):+.1f} %)" if ref60 is not None and h60 is not None else "–"
        lines.append(f"| {y:g} | " + " | ".join(cells) + f" | {last} |")
    summary = ["Strip-law energy against the exact half-space solver (`bench/contact_load_check.py`, "
               f"{a.cell * 1e3:g} mm cells, shifts {a.shifts} mm, right wheel, frictionless, roll 0, calibrated at "
               "each load):", "", "| load | Fy/Fz: rms error / rms | Fy/Fz: max error | N at the half-space δ: max error |",
               "|---|---|---|---|"]
    lines += ["", "Per load over these shifts: rms of Fy − Fy_halfspace in % of the rms of Fy_halfspace, and the "
              "largest |error| / Fy_halfspace:", "",
              "| load | patch: rms | patch: max | point: rms | point: max | strip law: rms | strip law: max |",
              "|---|---|---|---|---|---|---|"]
    for l in loads:
        row = [kn(l)]
        for v in ("patch", "point", "strip_law"):
            err = [(res[(y, l)][v] - res[(y, l)]["halfspace"]) * l for y in shifts]
            ref_rms = math.sqrt(sum((res[(y, l)]["halfspace"] * l) ** 2 for y in shifts) / len(shifts))
            rms = math.sqrt(sum(e * e for e in err) / len(err))
            worst = max(abs(e) / (res[(y, l)]["halfspace"] * l) for e, y in zip(err, shifts))
            row += [f"{100 * rms / ref_rms:.1f} %", f"{100 * worst:.1f} %"]
        lines.append("| " + " | ".join(row) + " |")
        n_worst = max(abs(normal[(y, l)]["strip_law"]) for y in shifts)
        summary.append(f"| {kn(l)} | {row[-2]} | {row[-1]} | {100 * n_worst:.1f} % |")
    lo, hi = loads[0], loads[-1]
    lines += ["", f"Load dependence: change of Fy/Fz from {kn(lo)} to {kn(hi)}:", "",
              "| shift, mm | half-space | patch | point | strip law |", "|---|---|---|---|---|"]
    for y in shifts:
        d = {v: res[(y, hi)][v] - res[(y, lo)][v] for v in ("halfspace", "patch", "point", "strip_law")}
        lines.append(f"| {y:g} | {d['halfspace']:+.4f} | {d['patch']:+.4f} | {d['point']:+.4f} | {d['strip_law']:+.4f} |")
    lines += ["", "Normal force at the half-space solution's approach δ (same table gap, same δ definition): "
              "N of EKP and of the strip-law energy (calibrated at the row's load on the centred row) against the "
              "half-space N, in %:", "",
              "| shift, mm | " + " | ".join(f"{kn(l)}: δ, µm | {kn(l)}: EKP | {kn(l)}: strip law" for l in loads) + " |",
              "|---|" + "---|---|---|" * len(loads)]
    for y in shifts:
        cells = [f"{1e6 * normal[(y, l)]['approach']:.1f} | {100 * normal[(y, l)]['ekp']:+.1f} % | "
                 f"{100 * normal[(y, l)]['strip_law']:+.1f} %" for l in loads]
        lines.append(f"| {y:g} | " + " | ".join(cells) + " |")
    worst = {v: max(abs(normal[k][v]) for k in normal) for v in ("ekp", "strip_law")}
    lines += ["", f"Largest |N / N_halfspace − 1| over these shifts and loads: EKP {100 * worst['ekp']:.1f} %, "
              f"strip law {100 * worst['strip_law']:.1f} %."]
    text = "\n".join(lines) + "\n"
    print(text)
    if a.update:
        update_section(a.update, "contact_load_check", text)
    if a.contact_page:
        update_section(a.contact_page, "strip_law_summary", "\n".join(summary) + "\n", script="contact_load_check")


if __name__ == "__main__":
    main()
