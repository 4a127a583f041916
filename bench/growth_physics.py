#!/usr/bin/python3
"""Growth physics side by side (docs/growth.md "Physics, side by side"): runs the growth cases on
discrete and continuous support at 300 and 150 km/h (rigid wheelset + Timoshenko rails, EKP +
FASTSIM, the same ISO 3095 initial roughness, no traction) for a few generations, and writes

  * per configuration and one-third-octave band: the growth rate of the loop (the file's
    growth_rate, band levels g-1 -> g), the same rate from the cross-spectrum of the wear with the
    roughness (below) with its standard error, and the rate over mid-span vs above the sleepers;
  * the transfer roughness -> normal force, -> longitudinal creepage, -> wear-number (T gamma at
    the contact point) and -> wear depth (magnitude and phase), and the position in the patch
    where the wear falls (the lag of the deposited wear behind the patch wear rate at the contact point);
  * figures: growth-rate maps over wavelength x position in the sleeper bay, growth rate vs
    wavelength with the pinned-pinned and sleeper-passing wavelengths V/f marked.

Method (growth-rate map). With r(X) the contact-line roughness a generation saw and w_p(X) the
contact-line wear depth of one axle of passage p (the lateral average of the passage's wear map
with the lateral weights of the loop), dr/dN = -sum_p a_p w_p / sum_p a_p per axle. A Gabor
(Gaussian-windowed Fourier) transform at wavenumber k = 2 pi / lambda,
    C_f(X; k) = sum_X' f(X') exp(-(X'-X)^2 / (2 sigma^2)) exp(-i k X')  with sigma = Q lambda,
gives the local complex amplitudes R and W, and the local relative growth rate per axle
    s(lambda, X) = -Re(W conj(R)) / |R|^2,
i.e. the part of the wear in anti-phase with the roughness (the part in quadrature only shifts
it). Averaging over X in a bin of xi = X mod d (d the sleeper spacing),
    s(lambda, xi) = -sum Re(W conj(R)) / sum |R|^2,
and converting to level, 20/ln(10) * s * 1e5 dB per 1e5 axles, gives the map. Sleepers
(pads) are at X = n d, i.e. xi = 0. The window width sigma = Q lambda sets the resolution: a
band of relative width 1/(2 pi Q) in wavenumber (Q = 0.8: +-20 %, about a third octave) and
sigma in position, so the bay (0.6 m) is resolved only for lambda well below d / (2 Q).
The section ends (3 sigma) are dropped. The standard error of the bay-mean rate is the scatter
of the per-bay estimates over sqrt(number of bays).

usage: bench/growth_physics.py [--wtsim build/wtsim] [--generations 1] [--bays 20] [--passages 1]
                               [--jobs 2] [--work DIR] [--figures docs/figures] [-o out.md]
                               [--update docs/growth.md] [--analyse-only]
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import netCDF4

from wtsim_runs import report, update_section  # noqa: E402

PINNED_PINNED_HZ = 1068.0  # vertical pinned-pinned of the Timoshenko UIC60 track, docs/support.md
Q = 0.8                    # Gabor window width in wavelengths
DB_PER_NEPER = 20.0 / math.log(10.0)
AXLES_PER_RATE = 1e5


def configurations(root):
    a = os.path.join(root, "cases", "growth", "a_pinned_pinned_discrete_300.toml")
    b = os.path.join(root, "cases", "growth", "b_continuous_300.toml")
    return [("discrete 300 km/h", "d300", a, 250.0 / 3.0),
            ("continuous 300 km/h", "c300", b, 250.0 / 3.0),
            ("discrete 150 km/h", "d150", a, 125.0 / 3.0),
            ("continuous 150 km/h", "c150", b, 125.0 / 3.0)]


def variant(case_path, speed, bays, passages, bay):
    """The case with EKP contact (both supports alike; case (b) already uses it), the section
    1 m .. 1 m + bays * d, one traffic entry of `passages` passages at `speed`, passage outputs kept."""
    text = open(case_path).read().split("[[growth.traffic]]")[0]
    out = []
    for line in text.splitlines():
        key = line.split("=")[0].strip()
        if key == "normal":
            line = 'normal = "ekp"'
        elif key == "section_end":
            line = f"section_end = {1.0 + bays * bay!r}"
        elif key == "speed":
            line = f"speed = {speed!r}"
        elif key == "keep_passage_outputs":
            continue
        out.append(line)
        if line.strip() == "[growth]":
            out.append("keep_passage_outputs = true")
    out += ["", "[[growth.traffic]]", f"speed = {speed!r}", "axle_load = 120e3", "axles = 1e4",
            f"passages = {passages}", ""]
    return "\n".join(out)


def gabor(f, dx, wavelength, x):
    """C_f(X; k) on the grid (FFT convolution of f with the Gaussian-windowed e^{ikx}), demodulated
    by e^{-ikX} so that the phase is referred to the absolute X."""
    k = 2.0 * math.pi / wavelength
    sigma = Q * wavelength
    half = int(math.ceil(4.0 * sigma / dx))
    u = np.arange(-half, half + 1) * dx
    kernel = np.exp(-0.5 * (u / sigma) ** 2) * np.exp(1j * k * u)
    kernel /= np.sum(np.exp(-0.5 * (u / sigma) ** 2))
    n = len(f) + len(kernel) - 1
    nfft = 1 << (n - 1).bit_length()
    c = np.fft.ifft(np.fft.fft(f, nfft) * np.fft.fft(kernel[::-1].conj(), nfft))[half:half + len(f)]
    return c * np.exp(-1j * k * x)


def analyse(label, growth_path, bay, speed):
    ds = netCDF4.Dataset(growth_path)
    done = int(np.sum(np.asarray(ds.variables["generation_complete"][:]) == 1.0))
    if done < 2:
        sys.exit(f"{growth_path}: no complete generation after the initial one")
    x = np.asarray(ds.variables["x"][:])
    dx = float(x[1] - x[0])
    bands = np.asarray(ds.variables["wavelength"][:])
    level0 = np.asarray(ds.variables["roughness_level"][0])
    file_rate = np.asarray(ds.variables["growth_rate"][1:done]).mean(axis=0)
    work = growth_path + ".work"
    keep = (bands >= 0.016) & (bands <= 0.25) & (level0 > -40.0)
    wl = bands[keep]
    nbin = 10
    edges = np.linspace(0.0, 1.0, nbin + 1)
    acc = {name: np.zeros((len(wl),), complex) for name in ("force", "creep", "tgamma", "wear", "patch")}
    norm_r = np.zeros(len(wl))
    norm_a = np.zeros(len(wl))
    map_num, map_den = np.zeros((len(wl), nbin)), np.zeros((len(wl), nbin))
    nbays = int(round((x[-1] - x[0]) / bay))
    bay_num, bay_den = np.zeros((len(wl), nbays)), np.zeros((len(wl), nbays))
    semi_axis = []
    for g in range(1, done):
        r = np.asarray(ds.variables["roughness"][g - 1])
        weight = np.asarray(ds.variables["lateral_weight"][g])
        weight = weight / weight.sum()
        axles = np.asarray(ds.variables["passage_axles"][g])
        for p in range(len(axles)):
            stem = os.path.join(work, f"g{g:05d}_p{p + 1}")
            with netCDF4.Dataset(stem + "_wear.nc") as w:
                wear = np.asarray(w.variables["wear_depth"][:]) @ weight
                # the patch's total wear per distance at the contact point X: the wear-depth
                # field W(X) is its image after the deposit, so the phase of W/A is where in the
                # patch the wear falls
                rate_at_contact = np.interp(x, np.asarray(w.variables["sample_x"][:]),
                                            np.asarray(w.variables["patch_wear_rate"][:]))
            with netCDF4.Dataset(stem + "_run.nc") as run:
                xr = np.asarray(run.variables["wheel_position"][:])
                ch = {n: np.interp(x, xr, np.asarray(run.variables[n][:, 0]))
                      for n in ("normal_contact_force", "longitudinal_creepage", "wear_number",
                                "roughness_at_contact", "contact_semi_axis_longitudinal")}
            semi_axis.append(ch["contact_semi_axis_longitudinal"].mean())
            share = axles[p] / axles.sum()
            for i, lam in enumerate(wl):
                R = gabor(r - r.mean(), dx, lam, x)
                W = gabor(wear - wear.mean(), dx, lam, x)
                F = gabor(ch["normal_contact_force"] - ch["normal_contact_force"].mean(), dx, lam, x)
                C = gabor(ch["longitudinal_creepage"] - ch["longitudinal_creepage"].mean(), dx, lam, x)
                T = gabor(ch["wear_number"] - ch["wear_number"].mean(), dx, lam, x)
                A = gabor(rate_at_contact - rate_at_contact.mean(), dx, lam, x)
                inner = (x > x[0] + 3 * Q * lam) & (x < x[-1] - 3 * Q * lam)
                Ri, Wi = R[inner], W[inner]
                acc["force"][i] += share * np.sum(F[inner] * Ri.conj())
                acc["creep"][i] += share * np.sum(C[inner] * Ri.conj())
                acc["tgamma"][i] += share * np.sum(T[inner] * Ri.conj())
                acc["wear"][i] += share * np.sum(Wi * Ri.conj())
                acc["patch"][i] += share * np.sum(Wi * A[inner].conj())
                norm_r[i] += share * np.sum(np.abs(Ri) ** 2)
                norm_a[i] += share * np.sum(np.abs(A[inner]) ** 2)
                xi = np.mod(x[inner], bay) / bay
                cross = -np.real(Wi * Ri.conj())
                b = np.clip(np.digitize(xi, edges) - 1, 0, nbin - 1)
                np.add.at(map_num[i], b, share * cross)
                np.add.at(map_den[i], b, share * np.abs(Ri) ** 2)
                nb = np.clip(((x[inner] - x[0]) // bay).astype(int), 0, nbays - 1)
                np.add.at(bay_num[i], nb, share * cross)
                np.add.at(bay_den[i], nb, share * np.abs(Ri) ** 2)
    to_db = DB_PER_NEPER * AXLES_PER_RATE
    rate_map = to_db * map_num / map_den
    rate = to_db * map_num.sum(axis=1) / map_den.sum(axis=1)
    per_bay = np.where(bay_den > 0, to_db * bay_num / np.where(bay_den > 0, bay_den, 1.0), np.nan)
    counted = np.sum(np.isfinite(per_bay), axis=1)
    stderr = np.nanstd(per_bay, axis=1, ddof=1) / np.sqrt(counted)
    centre = (edges[:-1] + edges[1:]) / 2
    mid = (centre > 0.3) & (centre < 0.7)
    rate_mid = to_db * map_num[:, mid].sum(axis=1) / map_den[:, mid].sum(axis=1)
    rate_sleeper = to_db * map_num[:, ~mid].sum(axis=1) / map_den[:, ~mid].sum(axis=1)
    h = {k: v / norm_r for k, v in acc.items() if k != "patch"}
    patch = acc["patch"] / norm_a  # wear depth per patch wear rate at the contact point
    lag = np.angle(patch) / (2 * math.pi / wl)  # m: + = the wear falls behind the contact point
    return dict(label=label, speed=speed, wl=wl, file_rate=file_rate[keep], rate=rate, stderr=stderr,
                rate_mid=rate_mid, rate_sleeper=rate_sleeper, rate_map=rate_map, centre=centre, h=h,
                lag=lag, semi_axis=float(np.mean(semi_axis)), generations=done - 1,
                axles=float(np.asarray(ds.variables["cumulative_axles"][done - 1])))


def table(res):
    lines = [f"**{res['label']}** ({res['generations']} generation(s), {res['axles']:.3g} axles; "
             f"pinned-pinned {PINNED_PINNED_HZ:.0f} Hz at lambda = {res['speed'] / PINNED_PINNED_HZ * 1e3:.1f} mm, "
             f"sleeper passing at 600 mm; patch semi-axis a = {res['semi_axis'] * 1e3:.2f} mm)", "",
             "| lambda mm | f Hz | loop dB/1e5 | cross dB/1e5 | +- | mid-span | over sleepers | "
             "F/r kN/um, deg | xi/r 1e-6/um, deg | Tg/r N/um, deg | w/r nm/um, deg | wear lag mm |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for i, lam in enumerate(res["wl"]):
        h = {k: v[i] for k, v in res["h"].items()}

        def mp(z, scale):
            return f"{abs(z) * scale:.3g}, {math.degrees(np.angle(z)):+.0f}"
        lines.append(
            f"| {lam * 1e3:.1f} | {res['speed'] / lam:.0f} | {res['file_rate'][i]:+.2f} | {res['rate'][i]:+.2f} | "
            f"{res['stderr'][i]:.2f} | {res['rate_mid'][i]:+.2f} | {res['rate_sleeper'][i]:+.2f} | "
            f"{mp(h['force'], 1e-3 * 1e-6)} | {mp(h['creep'], 1e6 * 1e-6)} | {mp(h['tgamma'], 1e-6)} | "
            f"{mp(h['wear'], 1e9 * 1e-6)} | {res['lag'][i] * 1e3:+.2f} |")
    return lines


def figures(results, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True, sharey=True, constrained_layout=True)
    vmax = max(np.nanmax(np.abs(r["rate_map"])) for r in results)
    for ax, res in zip(axes.ravel(), results):
        m = ax.pcolormesh(res["centre"], res["wl"] * 1e3, res["rate_map"], shading="nearest", cmap="RdBu_r",
                          vmin=-vmax, vmax=vmax)
        ax.axhline(res["speed"] / PINNED_PINNED_HZ * 1e3, color="k", ls=":", lw=1)
        ax.set_yscale("log")
        ax.set_title(res["label"] + " (dotted: V / pinned-pinned)", fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("position in the sleeper bay X mod d / d (sleeper at 0)")
    for ax in axes[:, 0]:
        ax.set_ylabel("wavelength [mm]")
    fig.colorbar(m, ax=axes, label="growth rate [dB per 1e5 axles]")
    path = os.path.join(out_dir, "growth_rate_map.png")
    fig.savefig(path, dpi=130)
    print(f"wrote {path}")
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for res, style in zip(results, ("r-o", "b-o", "r--s", "b--s")):
        ax.semilogx(res["wl"] * 1e3, res["rate"], style, ms=3, label=res["label"] + " (cross-spectrum)")
        ax.semilogx(res["wl"] * 1e3, res["file_rate"], style[0] + ":", lw=0.8)
        ax.axvline(res["speed"] / PINNED_PINNED_HZ * 1e3, color=style[0], ls=style[1:-1], lw=0.6)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("wavelength [mm] (vertical lines: pinned-pinned V / 1068 Hz)")
    ax.set_ylabel("growth rate [dB per 1e5 axles]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    path = os.path.join(out_dir, "growth_rate_side_by_side.png")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    print(f"wrote {path}")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", default=os.path.join(root, "build", "wtsim"))
    p.add_argument("--generations", type=int, default=1)
    p.add_argument("--bays", type=int, default=20, help="growth section length in sleeper bays")
    p.add_argument("--passages", type=int, default=1, help="passages per generation")
    p.add_argument("--jobs", type=int, default=2, help="configurations run at a time")
    p.add_argument("--work", default="", help="directory for the cases and growth files (default: a temporary one)")
    p.add_argument("--only", default="", help="comma-separated configuration tags (d300,c300,d150,c150)")
    p.add_argument("--analyse-only", action="store_true", help="reuse the growth files in --work")
    p.add_argument("--figures", default="")
    p.add_argument("--update", default="", help="Markdown page whose growth_physics section is replaced")
    p.add_argument("-o", "--output", default="")
    a = p.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="wtsim_growth_physics_")
    os.makedirs(work, exist_ok=True)
    bay = 0.6
    chosen = [c for c in configurations(root) if not a.only or c[1] in a.only.split(",")]
    if not a.analyse_only:
        # the configurations run side by side (one passage process each at a time)
        pending, running = list(chosen), []
        while pending or running:
            while pending and len(running) < a.jobs:
                label, tag, case, speed = pending.pop(0)
                case_path = os.path.join(work, tag + ".toml")
                with open(case_path, "w") as f:
                    f.write(variant(case, speed, a.bays, a.passages, bay))
                cmd = [a.wtsim, "grow", case_path, "-o", os.path.join(work, tag + ".nc"), "--generations",
                       str(a.generations), "--jobs", "1", "--progress", "none", "--overwrite"]
                running.append((cmd, subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)))
            cmd, proc = running.pop(0)
            log = proc.communicate()[0]
            if proc.returncode != 0:
                sys.exit(f"failed ({proc.returncode}): {' '.join(cmd)}\n{log}")
    results = [analyse(label, os.path.join(work, tag + ".nc"), bay, speed) for label, tag, _, speed in chosen]
    lines = []
    for res in results:
        lines += table(res) + [""]
    lines.append(f"Command: `bench/growth_physics.py --generations {a.generations} --bays {a.bays} "
                 f"--passages {a.passages}` (rigid wheelset, Timoshenko rails to 7 kHz, EKP + FASTSIM, USFD wear, "
                 f"120 kN, no traction, ISO 3095 seed 3; window Q = {Q}).")
    text = "\n".join(lines) + "\n"
    report(lines, a.output)
    if a.update:
        update_section(a.update, "growth_physics", text)
    if a.figures:
        figures(results, a.figures)


if __name__ == "__main__":
    main()
