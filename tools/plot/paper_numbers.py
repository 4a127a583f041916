#!/usr/bin/python3
"""The numbers docs/results.md sets next to the paper's statements, from the run and spectrum
files that paper_figures.py leaves in its folder.

usage: paper_numbers.py FIGURE_FOLDER
"""
import os
import sys

import netCDF4
import numpy as np


def load(folder, name, var, wheel=0):
    with netCDF4.Dataset(os.path.join(folder, name + ".nc")) as ds:
        t = np.asarray(ds["time"][:])
        x = np.asarray(ds[var][:, wheel])
        V = float(ds["wheelset_speed"][...])
        d = float(ds["track_sleeper_spacing"][...])
    return t, x, V, d


def component(t, x, f, skip=0.0):
    """Amplitude of the Fourier component at f over a whole number of periods after `skip` s."""
    keep = t >= min(skip, 0.2 * t[-1])
    t, x = t[keep], x[keep]
    periods = int((t[-1] - t[0]) * f)
    if periods < 1:
        return float("nan")
    n = np.searchsorted(t, t[0] + periods / f)
    t, x = t[:n], x[:n] - np.mean(x[:n])
    return 2.0 * abs(np.mean(x * np.exp(-2j * np.pi * f * t)))


def bands(folder, name):
    with netCDF4.Dataset(os.path.join(folder, name)) as ds:
        return np.asarray(ds["nominal_frequency"][:]), np.asarray(ds["level"][:])


def main():
    folder = sys.argv[1]
    rows = []
    # Figs. 9/10: contact and track options under the 0.06 m corrugation
    sin = ["fig09_timoshenko_discrete_ekp", "fig09_timoshenko_discrete_hertz", "fig09_solid_continuous_ekp",
           "fig09_solid_discrete_ekp"]
    for name in sin:
        for var in ("vertical_force", "lateral_force"):
            t, x, V, d = load(folder, name, var)
            rows.append((name, var, f"min {x.min():.0f} N, max {x.max():.0f} N, dynamic rms {np.std(x):.0f} N, "
                         f"component at V/d = {V / d:.1f} Hz: {component(t, x, V / d):.0f} N, at V/0.06 m: "
                         f"{component(t, x, V / 0.06):.0f} N"))
    # Fig. 11: wheelset options at 1570 Hz
    amp = {}
    for name in ("fig11_rigid_wheelset", "fig11_flexible_wheelset"):
        for var in ("vertical_force", "lateral_force"):
            t, x, V, d = load(folder, name, var)
            a = component(t, x, V / 0.053, skip=0.01)
            amp[(name, var)] = a
            w = x[t >= min(0.01, 0.2 * t[-1])]  # after the start transient
            rows.append((name, var, f"dynamic rms {np.std(w):.0f} N, max |F - mean| "
                         f"{np.max(np.abs(w - np.mean(w))):.0f} N, component at "
                         f"{V / 0.053:.0f} Hz: {a:.0f} N"))
    for var in ("vertical_force", "lateral_force"):
        rows.append(("fig11 flexible / rigid", var,
                     f"{amp[('fig11_flexible_wheelset', var)] / amp[('fig11_rigid_wheelset', var)]:.2f} (at 1572 Hz)"))
    # Figs. 12-18: random roughness, band levels
    rnd = ["fig12_random_timoshenko_discrete", "fig12_random_solid_continuous", "fig12_random_solid_discrete"]
    for fig, var in (("fig14_vertical", "vertical_force"), ("fig14_lateral", "lateral_force"),
                     ("fig16_railhead", "rail_normal_velocity_railhead"), ("fig17_web", "rail_normal_velocity_web"),
                     ("fig18_foot", "rail_normal_velocity_foot")):
        lev = {}
        for name in rnd:
            f, L = bands(folder, f"{fig}_{name}_spectrum.nc")
            lev[name] = L
            peak = lambda lo, hi: f[(f >= lo) & (f <= hi)][np.argmax(L[(f >= lo) & (f <= hi)])]  # noqa: E731
            rows.append((name, var, f"band levels 125/160 Hz: {L[f == 125][0]:.1f}/{L[f == 160][0]:.1f} dB, "
                         f"largest band 630-1600 Hz at {peak(630, 1600):.0f} Hz"))
        hi = (f > 1000) & (f <= 5000)
        lo = (f >= 100) & (f <= 1000)
        dsd = lev["fig12_random_solid_discrete"]
        rows.append((f"{fig}: solid discrete - Timoshenko", var,
                     f"mean over bands 1.25-5 kHz {np.mean(dsd[hi] - lev['fig12_random_timoshenko_discrete'][hi]):+.1f} dB, "
                     f"100 Hz-1 kHz {np.mean(dsd[lo] - lev['fig12_random_timoshenko_discrete'][lo]):+.1f} dB"))
        rows.append((f"{fig}: solid discrete - solid continuous", var,
                     f"mean over bands 2-5 kHz {np.mean(dsd[(f >= 2000) & (f <= 5000)] - lev['fig12_random_solid_continuous'][(f >= 2000) & (f <= 5000)]):+.1f} dB, "
                     f"100 Hz-1.25 kHz {np.mean(dsd[(f >= 100) & (f <= 1250)] - lev['fig12_random_solid_continuous'][(f >= 100) & (f <= 1250)]):+.1f} dB"))
    print("| run | quantity | result |\n|---|---|---|")
    for r in rows:
        print(f"| {r[0]} | {r[1]} | {r[2]} |")


if __name__ == "__main__":
    main()
