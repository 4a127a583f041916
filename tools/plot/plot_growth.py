#!/usr/bin/python3
"""Plots of a `wtsim grow` file (docs/growth.md):
  <stem>_spectra.png   one-third-octave roughness spectra of chosen generations with the ISO 3095 limit
  <stem>_rate.png      growth rate per band (dB per 1e5 axles, mean over generations 1..G) vs wavelength,
                       with the wavelengths V/f of the pinned-pinned, P2 and sleeper-passing frequencies
  <stem>_profile.png   r(X) on the contact line at chosen generations
  <stem>_wear.png      wear-depth map (X, s) of one passage (a passage's _wear.nc file, optional)

usage: plot_growth.py growth.nc [-o STEM] [--generations 0,10,50] [--wear g00001_p1_wear.nc]
                      [--pinned-pinned-hz 1068] [--p2-hz 80] [--pdf]
The default pinned-pinned frequency is the Timoshenko UIC60 value of docs/support.md (1068 Hz);
the P2 frequency depends on the unsprung mass and track stiffness: give the one of your track.
"""
import argparse

import numpy as np

from wtsim_plot import open_dataset, variable, save, plt


def parse_case_value(case_toml, section, key, default):
    current = None
    for line in case_toml.splitlines():
        line = line.strip()
        if line.startswith("["):
            current = line.strip("[]")
        elif current == section and line.split("=")[0].strip() == key:
            return float(line.split("=", 1)[1])
    return default


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("-o", "--output", default="growth")
    p.add_argument("--generations", default="", help="comma-separated generations (default: first, middle, last)")
    p.add_argument("--wear", default="", help="a passage wear file for the (X, s) map")
    p.add_argument("--pinned-pinned-hz", type=float, default=1068.0)
    p.add_argument("--p2-hz", type=float, default=80.0)
    p.add_argument("--pdf", action="store_true")
    a = p.parse_args()
    ds = open_dataset(a.file)
    done = int(np.sum(np.asarray(variable(ds, "generation_complete")[:]) == 1.0))
    gens = [int(g) for g in a.generations.split(",")] if a.generations else sorted({0, done // 2, done - 1})
    gens = [g for g in gens if 0 <= g < done]
    wl = np.asarray(variable(ds, "wavelength")[:])
    level = np.asarray(variable(ds, "roughness_level")[:])
    iso = np.ma.masked_equal(np.asarray(variable(ds, "iso3095_limit")[:]), -999.0)
    axles = np.asarray(variable(ds, "cumulative_axles")[:])

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for g in gens:
        ax.semilogx(wl * 1e3, level[g], "o-", ms=3, label=f"generation {g} ({axles[g]:.3g} axles)")
    ax.semilogx(wl * 1e3, iso, "k--", label="ISO 3095 limit")
    ax.invert_xaxis()
    ax.set_xlabel("wavelength [mm]")
    ax.set_ylabel("roughness level [dB re 1 um]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title(getattr(ds, "case_name", ""))
    save(fig, a.output + "_spectra.png", a.pdf)

    speeds = np.unique(np.asarray(variable(ds, "passage_speed")[1:done]).ravel()) if done > 1 else []
    rate = np.asarray(variable(ds, "growth_rate")[1:done]) if done > 1 else np.zeros((1, len(wl)))
    # bands the initial roughness does not populate (below -40 dB re 1 um, e.g. shorter than the
    # realised ISO 3095 range) grow from numerical dust: their rates are meaningless, not shown
    shown = level[0] > -40.0
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.semilogx(wl[shown] * 1e3, rate.mean(axis=0)[shown], "o-", ms=3, label="mean over generations")
    ax.axhline(0.0, color="k", lw=0.6)
    bay = parse_case_value(getattr(ds, "case_toml", ""), "track", "sleeper_spacing", 0.6)
    for v in speeds:
        for f, name, style in ((a.pinned_pinned_hz, "pinned-pinned", "r:"), (a.p2_hz, "P2", "g:"),
                               (v / bay, "sleeper passing", "b:")):
            ax.axvline(v / f * 1e3, ls=style[1:], color=style[0], lw=1)
            ax.text(v / f * 1e3, ax.get_ylim()[1], f" {name} {v * 3.6:.0f} km/h", rotation=90, va="top", fontsize=7)
    ax.invert_xaxis()
    ax.set_xlabel("wavelength [mm]")
    ax.set_ylabel("growth rate [dB per 1e5 axles]")
    ax.grid(alpha=0.3, which="both")
    save(fig, a.output + "_rate.png", a.pdf)

    x = np.asarray(variable(ds, "x")[:])
    r = np.asarray(variable(ds, "roughness")[:])
    fig, ax = plt.subplots(figsize=(9, 4))
    for g in gens:
        ax.plot(x, r[g] * 1e6, lw=0.7, label=f"generation {g}")
    ax.set_xlabel("X [m]")
    ax.set_ylabel("r on the contact line [um]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, a.output + "_profile.png", a.pdf)

    if a.wear:
        w = open_dataset(a.wear)
        depth = np.asarray(variable(w, "wear_depth")[:])
        wx, ws = np.asarray(variable(w, "x")[:]), np.asarray(variable(w, "s")[:])
        fig, ax = plt.subplots(figsize=(9, 3.5))
        m = ax.pcolormesh(wx, ws * 1e3, depth.T * 1e9, shading="nearest")
        fig.colorbar(m, ax=ax, label="worn depth [nm]")
        ax.set_xlabel("X [m]")
        ax.set_ylabel("s [mm]")
        ax.set_title("wear depth of one passage")
        save(fig, a.output + "_wear.png", a.pdf)


if __name__ == "__main__":
    main()
