#!/usr/bin/python3
"""Convergence of the contact forces with the modal truncation frequency f_max (issue #8).

usage: bench/run_fmax.py [--end-time 0.01] [--rail-ladder 4000,5000,7000,10000,14000]
                         [--wheelset-ladder 3000,5000,7000,10000,14000] [--band-wavelength-min 0.04]
                         [--models solid,timoshenko,timoshenko-continuous]
                         [--ladders rail,rail-band,wheelset,wheelset-band] [-o table.md]

For the full model (cases/paper/fig12_random_solid_discrete.toml: flexible wheelset, SAFE rails on
discrete supports) and its Timoshenko twin (fig12_random_timoshenko_discrete.toml), each run is a
short window of the case (fixed 10 us steps, the case's run-in) with one override:

  rail             track.rail.f_max = F               (roughness band of the case, 0.01-0.63 m)
  rail-band        track.rail.f_max = F with excitation.random.wavelength_min = --band-wavelength-min,
                   so that the roughness ends well below every rung (separates "excitation above
                   f_max" from the quasi-static residual of the truncated rail modes)
  wheelset         wheelset.f_max = F                 (rails at the case's 10 kHz; -band: shorter band)

Every run of a ladder is compared with its finest rung: rms and max over the records of the
difference of the vertical and the lateral contact force (track axes, both wheels), relative to
the rms of the reference's dynamic part. Local order between neighbouring rungs
p_i = log(e_i / e_{i+1}) / log(F_{i+1} / F_i) (biased high next to the reference, whose own error
is not zero). For the rail ladders the same local order is given for the theory's quantity: the
static residual flexibility ΔR(F -> F_ref) = sum over the rail modes F < f <= F_ref of phi^2 / w^2
at the contact point (build/bench/bench_fmax_residual); if the force error is that residual in
series with the contact, e ~ ΔR / R_eff, the two orders agree and ΔR / e (an effective
compliance, m/N) is the same on every rung.

Models (--models): solid, timoshenko (the two cases), timoshenko-continuous (the Timoshenko case
with track.support = "continuous": no pads, which separates the pad-force representation)."""
import argparse
import math
import os
import subprocess
import sys
import tempfile

import netCDF4
import numpy as np

from wtsim_runs import report, timed_run

CHANNELS = [("vertical_force", 0, "vert L"), ("vertical_force", 1, "vert R"),
            ("lateral_force", 0, "lat L"), ("lateral_force", 1, "lat R")]


def run(wtsim, case, end_time, sets, out):
    r, wall = timed_run(wtsim, case, out, ["solver.end_time=" + end_time, *sets])
    if r.returncode != 0:
        raise SystemExit(r.stderr)
    with netCDF4.Dataset(out) as ds:
        forces = [np.asarray(ds[var][:, wheel]) for var, wheel, _ in CHANNELS]
        # attributes like "1136 per rail": the leading integer
        rail_modes = int(str(ds.getncattr("rail_mode_count")).split()[0])
        wheel_modes = int(str(ds.getncattr("wheelset_mode_count")).split()[0])
    return wall, forces, rail_modes, wheel_modes


def rail_residual(tool, case, f_ref, rungs):
    """{F: (ΔR_vertical, ΔR_lateral)} (m/N) of the rail modes F < f <= F_ref at the contact point
    (crown, 0.2 mm inside), from build/bench/bench_fmax_residual (the case's rail, cached basis)."""
    if not os.path.exists(tool):
        return {}
    r = subprocess.run([tool, case, f"{f_ref:g}", ",".join(f"{f:g}" for f in rungs)], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(r.stderr)
    out = {}
    for line in r.stdout.splitlines():
        if not line.startswith("#"):
            v = line.split()
            out[float(v[0])] = (float(v[2]), float(v[3]))
    return out


def ladder(label, wtsim, case, end_time, key, rungs, extra, tmp, sets=()):
    """Runs one ladder (finest rung = reference) and returns its Markdown lines."""
    results = []
    for f in rungs:
        wall, forces, nr, nw = run(wtsim, case, end_time, [f"{key}={f:g}", *sets, *extra], os.path.join(tmp, f"r{f:g}.nc"))
        results.append((f, wall, forces, nr, nw))
        print(f"{label}: {key} = {f:g} Hz, {nr} rail / {nw} wheelset modes, {wall:.1f} s", file=sys.stderr)
    f_ref, _, ref, _, _ = results[-1]
    # the free rail's quasi-static residual between each rung and the reference (rail ladders)
    residual = rail_residual(os.path.join(os.path.dirname(wtsim), "bench", "bench_fmax_residual"), case, f_ref,
                             [r[0] for r in results[:-1]]) if key == "track.rail.f_max" else {}
    scale = [np.std(x) for x in ref]
    lines = [f"**{label}** — `{key}` varied; reference {f_ref:g} Hz; dynamic rms of the reference: "
             + ", ".join(f"{name} {s:.0f} N" for (_, _, name), s in zip(CHANNELS, scale)) + ".", "",
             "| f_max (Hz) | rail modes | wheelset modes | wall (s) | "
             + " | ".join(f"{name} rms / max" for _, _, name in CHANNELS)
             + (" | ΔR_vert / ΔR_lat (m/N) | ΔR_vert / vert rms err (m/N)" if residual else "") + " |",
             "|---|---|---|---|" + "---|" * len(CHANNELS) + ("---|---|" if residual else "")]
    rms_err = []  # per run below the reference: [channel] -> rms error
    for f, wall, forces, nr, nw in results[:-1]:
        cells, errs = [], []
        for x, r, s in zip(forces, ref, scale):
            d = x - r
            errs.append(np.sqrt(np.mean(d ** 2)) / s)
            cells.append(f"{errs[-1]:.2e} / {np.max(np.abs(d)) / s:.2e}")
        rms_err.append(errs)
        if residual:
            dv, dl = residual[f]
            cells += [f"{dv:.2e} / {dl:.2e}", f"{dv / errs[0]:.2e}"]
        lines.append(f"| {f:g} | {nr} | {nw} | {wall:.1f} | " + " | ".join(cells) + " |")
    f0, wall0, _, nr0, nw0 = results[-1]
    lines.append(f"| {f0:g} (reference) | {nr0} | {nw0} | {wall0:.1f} | " + " | ".join("—" for _ in CHANNELS) + (" | 0 | —" if residual else "") + " |")
    lines.append("")
    fs = [r[0] for r in results[:-1]]
    e = np.asarray(rms_err)
    local = [" / ".join(f"{math.log(e[i, c] / e[i + 1, c]) / math.log(fs[i + 1] / fs[i]):.2f}"
                        for i in range(len(fs) - 1)) for c in range(len(CHANNELS))]
    lines.append("| order of the rms error | " + " | ".join(name for _, _, name in CHANNELS) + " |")
    lines.append("|---|" + "---|" * len(CHANNELS))
    lines.append(f"| local p between rungs ({' / '.join(f'{a:g}-{b:g}' for a, b in zip(fs, fs[1:]))}) | "
                 + " | ".join(local) + " |")
    if residual:  # the same local order of the quasi-static residual ΔR(F -> F_ref) at the contact point
        for name, col in (("vertical", 0), ("lateral", 1)):
            dr = [residual[f][col] for f in fs]
            lines.append(f"| same for ΔR_{name[:4]}(F -> F_ref) of the rail at the contact | "
                         + " / ".join(f"{math.log(dr[i] / dr[i + 1]) / math.log(fs[i + 1] / fs[i]):.2f}"
                                      for i in range(len(fs) - 1)) + " | | | |")
    lines.append("")
    return lines


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", default=os.path.join(root, "build", "wtsim"))
    p.add_argument("--end-time", default="0.01")
    p.add_argument("--models", default="solid,timoshenko,timoshenko-continuous")
    p.add_argument("--rail-ladder", default="4000,5000,7000,10000,14000")
    p.add_argument("--wheelset-ladder", default="3000,5000,7000,10000,14000")
    p.add_argument("--band-wavelength-min", default="0.04", help="m, shortest roughness band of the *-band ladders")
    p.add_argument("--ladders", default="rail,rail-band,wheelset",
                   help="any of rail, rail-band, wheelset, wheelset-band")
    p.add_argument("-o", "--output", default="")
    a = p.parse_args()
    cases = {"solid": ("Full model (SAFE rails, discrete supports)", "fig12_random_solid_discrete.toml", []),
             "timoshenko": ("Timoshenko rails, discrete supports", "fig12_random_timoshenko_discrete.toml", []),
             "timoshenko-continuous": ("Timoshenko rails, continuous support", "fig12_random_timoshenko_discrete.toml",
                                       ["track.support=\"continuous\""])}
    rail = [float(x) for x in a.rail_ladder.split(",")]
    wheel = [float(x) for x in a.wheelset_ladder.split(",")]
    lines = [f"Window {a.end_time} s after the case's run-in, fixed 10 us ARK436L2SA steps (the cases' settings).", ""]
    with tempfile.TemporaryDirectory() as tmp:
        for m in a.models.split(","):
            title, file, sets = cases[m]
            case = os.path.join(root, "cases", "paper", file)
            band = [f"excitation.random.wavelength_min={a.band_wavelength_min}"]
            for which in a.ladders.split(","):
                key, rungs = ("wheelset.f_max", wheel) if which.startswith("wheelset") else ("track.rail.f_max", rail)
                if key == "wheelset.f_max" and sets:
                    continue  # the wheelset ladders only on the two cases themselves
                extra, span = (band, f"{a.band_wavelength_min}-0.63 m") if which.endswith("band") else ([], "0.01-0.63 m")
                lines += ladder(f"{title}, {'wheelset' if key.startswith('wheelset') else 'rail'} f_max, roughness {span}", a.wtsim, case, a.end_time,
                                key, rungs, extra, tmp, sets)
    report(lines, a.output)


if __name__ == "__main__":
    main()
