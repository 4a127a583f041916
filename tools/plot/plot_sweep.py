#!/usr/bin/python3
"""A swept quantity from `wtsim sweep collect ... -o sweep.nc` against the first sweep axis,
with xarray: one line per value of the other axes, the mean over realisations with their
min-max range shaded where seeds were swept.

usage: plot_sweep.py sweep.nc --var normal_contact_force_rms [--band 1000] [--wheel left]
                     [--x speed] [--x-scale 3.6] [--x-label "speed [km/h]"] [-o sweep.png]
"""
import argparse
import itertools
import sys

import numpy as np

from wtsim_plot import save, plt

try:
    import xarray as xr
except ImportError as exc:
    print(f"plot_sweep: {exc}; install python3-xarray (scripts/setup.sh does)", file=sys.stderr)
    sys.exit(77)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--var", required=True, help="summary variable, e.g. normal_contact_force_band_level")
    p.add_argument("--band", type=float, help="nominal 1/3-octave band (Hz) for *_band_level variables")
    p.add_argument("--wheel", default="left", help="wheel for per-wheel variables")
    p.add_argument("--x", help="axis on the horizontal axis (default: the first sweep axis)")
    p.add_argument("--x-scale", type=float, default=1.0, help="multiply the axis values (3.6: m/s -> km/h)")
    p.add_argument("--x-label", default="")
    p.add_argument("-o", "--output", default="sweep.png")
    p.add_argument("--pdf", action="store_true")
    a = p.parse_args()

    ds = xr.open_dataset(a.file)
    if a.var not in ds:
        sys.exit(f"{a.file}: no variable '{a.var}' (variables: {', '.join(sorted(ds.data_vars))})")
    da = ds[a.var]
    if "band" in da.dims:
        if a.band is None:
            sys.exit(f"{a.var} has a band dimension: give --band (Hz), one of {list(ds.band.values)}")
        da = da.sel(band=a.band)
    if "wheel" in da.dims:
        da = da.sel(wheel=a.wheel)
    study = [d for d in da.dims if d != "realization"]
    x = a.x or (study[0] if study else None)
    if x is None:
        sys.exit("nothing to plot against: the sweep has no axis besides realization")
    others = [d for d in study if d != x]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for combo in itertools.product(*[ds[d].values for d in others]):
        sel = dict(zip(others, combo))
        g = da.sel(**sel) if sel else da
        xs = ds[x].values * a.x_scale
        name = ", ".join(f"{k} = {v:g}" if isinstance(v, (float, np.floating)) else f"{k} = {v}" for k, v in sel.items())
        if "realization" in g.dims:
            mean = g.mean("realization")
            line, = ax.plot(xs, mean.values, "o-", ms=3, label=(name + ", " if name else "") + "mean of realisations")
            ax.fill_between(xs, g.min("realization").values, g.max("realization").values, color=line.get_color(),
                            alpha=0.2)
        else:
            ax.plot(xs, g.values, "o-", ms=3, label=name or None)
    ax.set_xlabel(a.x_label or f"{x} [{ds[x].attrs.get('units', '')}]")
    units = da.attrs.get("units", "")
    title = da.attrs.get("long_name", a.var)
    ax.set_ylabel(f"{a.var} [{units}]")
    ax.set_title((title + (f", {a.band:g} Hz band" if a.band else ""))[:100], fontsize=9)
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    save(fig, a.output, a.pdf)


if __name__ == "__main__":
    main()
