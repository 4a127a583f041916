#!/usr/bin/python3
"""Every number docs/results.md sets next to the paper's statements, from the files that
paper_figures.py leaves in its folder, with each verdict recomputed from the numbers against the
criterion written beside it. Prints the table of all numbers; with --page it also fills the page
template (tools/plot/results_template.md: ${name} placeholders) and writes the page.

usage: paper_numbers.py FIGURE_FOLDER [--page docs/results.md] [--template T]
"""
import argparse
import json
import os
import string
import sys
import time
import tomllib

import netCDF4
import numpy as np

import rail_cut_on

HERE = os.path.dirname(os.path.abspath(__file__))
MODES_JSON = "fig11_wheelset_modes.json"
RUN_LOG = "runs.json"
ROUGHNESS_CHOICES = ("flat", "none", "slope")

# The paper's numbers (the seed text): quoted, not results.
PAPER = dict(web_bending_hz=1530, foot_rocking_hz=2576, foot_flapping_hz="3078/3098", strips_converged=15,
             strips_chosen=19, sinusoid_um=48.6, f9_hz=1389, f11_hz=1570, f11_lateral_ratio=2.5,
             solid_above_1k_db=(2.5, 4.5),
             table2_min={"table2_rigid_timoshenko_discrete": 11, "fig12_random_timoshenko_discrete": 23,
                         "table2_rigid_solid_continuous": 10, "fig12_random_solid_continuous": 21,
                         "table2_rigid_solid_discrete": 31, "fig12_random_solid_discrete": 43})
SETTLE_S = 0.005  # s, after the rolling start: statistics of the sinusoid runs from here on


def wheelset_counterpart(modes_json):
    """wtsim's counterpart of the paper's "4th backward wheelset bending mode" (1570 Hz): the
    lowest wheel mode with n = 4 nodal diameters whose web bends out of plane ("wheel axial"),
    taken in the fixed frame as its backward wave."""
    with open(modes_json) as f:
        modes = json.load(f)["modes"]
    four = [m for m in modes if m["n"] == 4 and m["type"] == "wheel axial" and m.get("backward")]
    return min(four, key=lambda m: m["frequency"])


def run_speed(run_file):
    with netCDF4.Dataset(run_file) as ds:
        return float(ds["wheelset_speed"][...])


class Folder:
    def __init__(self, path):
        self.path = path

    def file(self, name):
        return os.path.join(self.path, name)

    def has(self, name):
        return os.path.exists(self.file(name + ".nc"))

    def series(self, name, var, wheel=0):
        """(t, x, V, d) of run `name`, left wheel, from SETTLE_S on (20 % of a shorter record)."""
        with netCDF4.Dataset(self.file(name + ".nc")) as ds:
            t = np.asarray(ds["time"][:])
            x = np.asarray(ds[var][:, wheel])
            V = float(ds["wheelset_speed"][...])
            d = float(ds["track_sleeper_spacing"][...])
        keep = t >= min(SETTLE_S, 0.2 * t[-1])
        return t[keep], x[keep], V, d

    def attr(self, name, key):
        with netCDF4.Dataset(self.file(name + ".nc")) as ds:
            return ds.getncattr(key)

    def bands(self, name):
        with netCDF4.Dataset(self.file(name)) as ds:
            return np.asarray(ds["nominal_frequency"][:]), np.asarray(ds["level"][:])


def component(t, x, f):
    """Amplitude of the Fourier component at f over a whole number of periods."""
    periods = int((t[-1] - t[0]) * f)
    if periods < 1:
        return float("nan")
    n = np.searchsorted(t, t[0] + periods / f)
    t, x = t[:n], x[:n] - np.mean(x[:n])
    return 2.0 * abs(np.mean(x * np.exp(-2j * np.pi * f * t)))


def contact_losses(folder, name):
    """Contact losses of the left wheel over the whole run (the run's event counts)."""
    for item in folder.attr(name, "event_counts").split(";"):
        if item.strip().startswith("left wheel: contact loss"):
            return int(item.split(":")[-1])
    return 0


def verdict(agrees, partly=False):
    return "agrees" if agrees else ("partly" if partly else "**differs**")


def local_peak(f, m, lo, hi):
    """Frequency and value of the largest |H| in [lo, hi]."""
    sel = (f >= lo) & (f <= hi)
    i = np.argmax(m[sel])
    return f[sel][i], m[sel][i]


def figs_4_to_8(F, n):
    # Fig. 4: receptance peaks (mid-span) and decay rates against the ISO 3095 lower limits
    with netCDF4.Dataset(F.file("fig4_mid-span.nc")) as ds:
        f = np.asarray(ds["frequency"][:])
        m = np.asarray(ds["receptance_magnitude"][:])
        bands = np.asarray(ds["band"][:])
        decay = {d: np.asarray(ds[f"decay_rate_{d}"][:]) for d in ("vertical", "lateral")}
        limit = {d: np.asarray(ds[f"iso3095_limit_{d}"][:]) for d in ("vertical", "lateral")}
        n["fig4_f_max"] = f"{float(f[-1]):.0f}"
    with netCDF4.Dataset(F.file("fig4_above-sleeper.nc")) as ds:
        m_above = np.asarray(ds["receptance_magnitude"][:])
    for key, lo, hi in (("ballast", 40, 200), ("pad", 200, 800), ("pp", 800, 1500)):
        fp, _ = local_peak(f, m, lo, hi)
        n[f"fig4_{key}_hz"] = f"{fp:.0f}"
    fpp, mpp = local_peak(f, m, 800, 1500)
    n["fig4_pp_above_db"] = f"{20 * np.log10(m_above[np.argmin(abs(f - fpp))] / mpp):+.1f}"
    below = [f"{d} {b:.0f} Hz ({r:.1f} vs {lim:.1f} dB/m)" for d in ("vertical", "lateral")
             for b, r, lim in zip(bands, decay[d], limit[d]) if r < lim]
    n["fig4_decay_below"] = "; ".join(below) if below else "none"
    n["fig4_decay_verdict"] = verdict(not below, partly=len(below) <= 2)
    # Fig. 5: section branch cut-ons (tools/plot/rail_cut_on.py)
    rows, _ = rail_cut_on.branches(F.file("fig5_modes.nc"))
    cut = [r for r in rows if r["f0"] >= 1.0]
    first = lambda text: next((r["f0"] for r in cut if text in r["label"]), float("nan"))  # noqa: E731
    n["fig5_web1_hz"] = f"{first('web bending: head and foot roll in opposition'):.0f}"
    n["fig5_web2_hz"] = f"{first('web bending: head and foot roll together'):.0f}"
    n["fig5_shear_hz"] = f"{first('vertical shear'):.0f}"
    n["fig5_flap_hz"] = f"{first('foot flapping'):.0f}"
    web_dev = first("web bending: head and foot roll in opposition") / PAPER["web_bending_hz"] - 1
    mid = [f"{r['f0']:.0f} Hz ({r['label']})" for r in cut if 2000 <= r["f0"] <= 3500]
    n["fig5_cut_2k_35k"] = "; ".join(mid) if mid else "none"
    n["fig5_web_dev"] = f"{100 * web_dev:+.0f} %"
    n["fig5_web_verdict"] = verdict(abs(web_dev) <= 0.15)
    # Fig. 7: strip study
    with netCDF4.Dataset(F.file("fig7_strips.nc")) as ds:
        s = np.asarray(ds["strips"][:])
        w = np.asarray(ds["wear_number_per_area"][:])
    ref = w[np.argmax(s)]
    n["fig7_strips_max"] = f"{s.max():.0f}"
    n["fig7_dev_from_15"] = f"{100 * np.max(np.abs(w[s >= PAPER['strips_converged']] / ref - 1)):.2f} %"
    n["fig7_spread_all"] = f"{100 * (w.max() - w.min()) / abs(ref):.1f} %"
    n["fig7_range"] = f"{s.min():.0f}–{s.max():.0f}"
    n["fig7_dev_19"] = f"{100 * abs(w[s == PAPER['strips_chosen']][0] / ref - 1):.2f} %"
    n["fig7_verdict"] = verdict(np.max(np.abs(w[s >= PAPER["strips_converged"]] / ref - 1)) <= 0.01)
    # Fig. 8: patch shape and the place of the pressure maximum
    with netCDF4.Dataset(F.file("fig8_patch.nc")) as ds:
        ss = np.asarray(ds["strip_s"][:])
        width = np.asarray(ds["strip_width"][:])
        length = np.asarray(ds["strip_x_leading"][:]) - np.asarray(ds["strip_x_trailing"][:])
        cs = np.asarray(ds["cell_s"][:])
        p = np.asarray(ds["pressure"][:])
    s_lo, s_hi = ss[0] - width[0] / 2, ss[-1] + width[-1] / 2
    centre, half = 0.5 * (s_lo + s_hi), 0.5 * (s_hi - s_lo)
    ellipse = length.max() * np.sqrt(np.clip(1 - ((ss - centre) / half) ** 2, 0, None))
    n["fig8_size"] = f"{1e3 * length.max():.1f} × {1e3 * (s_hi - s_lo):.1f} mm"
    n["fig8_s_range"] = f"{1e3 * s_lo:+.1f} … {1e3 * s_hi:+.1f} mm"
    n["fig8_pmax"] = f"{p.max() / 1e6:.0f} MPa"
    n["fig8_ellipse_dev"] = f"{100 * np.max(np.abs(length - ellipse)) / length.max():.0f} %"
    where = (cs[np.argmax(p)] - centre) / half
    n["fig8_pmax_at"] = f"{1e3 * cs[np.argmax(p)]:+.1f} mm ({where:+.2f} of the half-width from the patch centre)"
    n["fig8_verdict"] = verdict(abs(where) >= 0.7, partly=abs(where) >= 0.2)


def excitation_numbers(F, n):
    """Finding 5: the 48.6 um corrugation as depth 2a (the cases) and as amplitude a."""
    pairs = [("fig09_timoshenko_discrete_ekp", "fig12_random_timoshenko_discrete", "Timoshenko, discrete"),
             ("fig09_solid_discrete_ekp", "fig12_random_solid_discrete", "solid, discrete"),
             ("fig09_solid_continuous_ekp", "fig12_random_solid_continuous", "solid, continuous")]
    rows, ok = [], {"": [], "__as_amplitude": []}
    ratio = {"": [], "__as_amplitude": []}
    for sin, rnd, label in pairs:
        _, xr, _, _ = F.series(rnd, "vertical_force")
        _, lr, _, _ = F.series(rnd, "lateral_force")
        for suffix, reading in (("", "depth 2a (cases)"), ("__as_amplitude", "amplitude a")):
            _, x, _, _ = F.series(sin + suffix, "vertical_force")
            _, lat, _, _ = F.series(sin + suffix, "lateral_force")
            losses = contact_losses(F, sin + suffix)
            r_v, r_l = np.std(xr) / np.std(x), np.std(lr) / np.std(lat)
            ok[suffix].append(losses == 0)
            ratio[suffix].append(r_v)
            rows.append(f"| {label} | {reading} | {x.min() / 1e3:.1f} … {x.max() / 1e3:.1f} | {losses} | "
                        f"{np.std(x) / 1e3:.1f} | {np.std(xr) / 1e3:.1f} | {r_v:.2f} | {r_l:.2f} |")
    n["exc_table"] = "\n".join(rows)
    reproduced = {}
    for suffix, key in (("", "depth"), ("__as_amplitude", "amp")):
        no_loss, larger = all(ok[suffix]), all(r > 1 for r in ratio[suffix])
        n[f"exc_{key}_noloss"] = verdict(no_loss)
        n[f"exc_{key}_random_larger"] = verdict(larger)
        reproduced[key] = int(no_loss) + int(larger)
    better = ("read as the depth reproduces more of the two statements" if reproduced["depth"] > reproduced["amp"] else
              "read as the amplitude would reproduce more of them: the cases' reading should change"
              if reproduced["amp"] > reproduced["depth"] else "reproduces as many statements read either way")
    random_smaller = not any(r > 1 for r in ratio[""] + ratio["__as_amplitude"])
    n["exc_summary"] = (f"The 48.6 µm {better} (depth {reproduced['depth']}, amplitude {reproduced['amp']} of 2). " + (
        "Neither reading makes the random fluctuation larger than the harmonic one: the ISO 3095 limit "
        "roughness drives a smaller force than the corrugation. " if random_smaller else ""))
    # the depth that would make the random and harmonic fluctuations equal, if the force scales
    # linearly with the corrugation (true without contact loss): 2a x ratio
    n["exc_summary"] += (f"With the force linear in the corrugation (no contact loss), the random and the harmonic "
                         f"vertical fluctuations would be equal at a depth of about "
                         f"{PAPER['sinusoid_um'] * np.mean(ratio['']):.0f} µm (mean over the three tracks).")
    # ISO 3095 beyond 0.4 m: the realised roughness rms and the 0.5 / 0.63 m band levels per choice
    out = []
    for choice in ROUGHNESS_CHOICES:
        with netCDF4.Dataset(F.file(f"fig12_roughness_{choice}.nc")) as ds:
            r = np.asarray(ds["roughness"][:])
            lam = np.asarray(ds["wavelength"][:])
            target = np.asarray(ds["target_level"][:])
        def level(w):
            x = target[np.argmin(abs(lam - w))]
            return f"{x:.1f}" if np.isfinite(x) else "not realised"
        longest = lam[np.isfinite(target)].max()
        out.append(f"| `{choice}` | {level(0.5)} | {level(0.63)} | {longest:.2f} | {1e6 * np.std(r):.1f} |")
    n["iso_table"] = "\n".join(out)
    # the full model with and without the bands beyond 0.4 m: force band levels near sleeper passing
    flat, none = "fig12_random_solid_discrete", "fig12_random_solid_discrete__iso_none"
    parts = []
    for fig, var, label in (("fig14_vertical", "vertical_force", "vertical"), ("fig14_lateral", "lateral_force", "lateral")):
        f, a = F.bands(f"{fig}_{flat}_spectrum.nc")
        _, b = F.bands(f"{fig}_{none}_spectrum.nc")
        sel = (f >= 100) & (f <= 200)
        rms = np.std(F.series(flat, var)[1]) / np.std(F.series(none, var)[1])
        parts.append(f"{label} force: 125 / 160 Hz bands {a[f == 125][0] - b[f == 125][0]:+.1f} / "
                     f"{a[f == 160][0] - b[f == 160][0]:+.1f} dB (largest difference 100–200 Hz "
                     f"{np.max(np.abs(a[sel] - b[sel])):.1f} dB), dynamic rms × {rms:.2f}")
    n["iso_effect"] = "; ".join(parts)


def figs_9_10(F, n):
    st = {}
    for name in ("fig09_timoshenko_discrete_ekp", "fig09_timoshenko_discrete_hertz", "fig09_solid_continuous_ekp",
                 "fig09_solid_discrete_ekp"):
        for var in ("vertical_force", "lateral_force"):
            t, x, V, d = F.series(name, var)
            st[name, var] = dict(rms=np.std(x), min=x.min(), max=x.max(), sleeper=component(t, x, V / d),
                                 corr=component(t, x, V / 0.06), V=V, d=d)
    T, H, C, S = ("fig09_timoshenko_discrete_ekp", "fig09_timoshenko_discrete_hertz", "fig09_solid_continuous_ekp",
                  "fig09_solid_discrete_ekp")
    v, lat = "vertical_force", "lateral_force"
    n["f9_sleeper_hz"] = f"{st[T, v]['V'] / st[T, v]['d']:.1f}"
    k = lambda x: f"{x / 1e3:.1f}"  # noqa: E731
    # 9a: Hertz vs EKP vertical, criterion |difference of the dynamic rms| <= 10 %
    dv = st[T, v]["rms"] / st[H, v]["rms"] - 1
    n["f9a_here"] = (f"dynamic rms {k(st[H, v]['rms'])} kN (Hertz) vs {k(st[T, v]['rms'])} kN (EKP), "
                     f"{100 * dv:+.1f} %; {PAPER['f9_hz']} Hz component {k(st[H, v]['corr'])} vs {k(st[T, v]['corr'])} kN")
    n["f9a_verdict"] = verdict(abs(dv) <= 0.10)
    # 10a: lateral, EKP larger than Hertz: criterion EKP rms >= 1.05 x Hertz (partly: larger at all)
    dl = st[T, lat]["rms"] / st[H, lat]["rms"] - 1
    n["f10a_here"] = (f"dynamic rms {st[T, lat]['rms']:.0f} (EKP) vs {st[H, lat]['rms']:.0f} N (Hertz), {100 * dl:+.1f} %; "
                      f"range {st[T, lat]['min']:.0f} … {st[T, lat]['max']:.0f} vs {st[H, lat]['min']:.0f} … "
                      f"{st[H, lat]['max']:.0f} N")
    n["f10a_verdict"] = verdict(dl >= 0.05, partly=dl > 0)
    # 9b: sleeper-passing component on discrete support: criterion >= 5 x the continuous one
    n["f9b_sleeper_here"] = (f"component at V/d: {st[T, v]['sleeper']:.0f} N (Timoshenko), {st[S, v]['sleeper']:.0f} N "
                             f"(solid, discrete), {st[C, v]['sleeper']:.0f} N (continuous)")
    n["f9b_sleeper_verdict"] = verdict(min(st[T, v]["sleeper"], st[S, v]["sleeper"]) >= 5 * st[C, v]["sleeper"])
    # 9b: continuous significantly smaller: criterion rms <= 0.9 x the smaller discrete rms
    dc = st[C, v]["rms"] / min(st[T, v]["rms"], st[S, v]["rms"]) - 1
    n["f9b_cont_here"] = (f"dynamic rms {k(st[C, v]['rms'])} kN (continuous) vs {k(st[S, v]['rms'])} (solid discrete), "
                          f"{k(st[T, v]['rms'])} kN (Timoshenko), {100 * dc:+.1f} % vs the smaller; range "
                          f"{k(st[C, v]['min'])} … {k(st[C, v]['max'])} vs {k(st[S, v]['min'])} … {k(st[S, v]['max'])} kN")
    n["f9b_cont_verdict"] = verdict(dc <= -0.10, partly=dc < 0)
    # 9b: Timoshenko slightly higher than solid discrete: criterion 0 < difference <= 20 %
    dt = st[T, v]["rms"] / st[S, v]["rms"] - 1
    n["f9b_timo_here"] = f"dynamic rms {k(st[T, v]['rms'])} vs {k(st[S, v]['rms'])} kN, {100 * dt:+.1f} %"
    n["f9b_timo_verdict"] = verdict(0 < dt <= 0.20)
    # 10b: continuous lower lateral: criterion rms below both discrete
    n["f10b_cont_here"] = (f"dynamic rms {st[C, lat]['rms']:.0f} N (continuous) vs {st[S, lat]['rms']:.0f} (solid discrete), "
                           f"{st[T, lat]['rms']:.0f} N (Timoshenko)")
    n["f10b_cont_verdict"] = verdict(st[C, lat]["rms"] < min(st[S, lat]["rms"], st[T, lat]["rms"]))
    # 10b: solid discrete larger lateral than Timoshenko: criterion solid rms > Timoshenko rms
    ds_ = st[S, lat]["rms"] / st[T, lat]["rms"] - 1
    n["f10b_solid_here"] = (f"dynamic rms {st[S, lat]['rms']:.0f} vs {st[T, lat]['rms']:.0f} N ({100 * ds_:+.1f} %); "
                            f"range {st[S, lat]['min']:.0f} … {st[S, lat]['max']:.0f} vs {st[T, lat]['min']:.0f} … "
                            f"{st[T, lat]['max']:.0f} N")
    n["f10b_solid_verdict"] = verdict(ds_ > 0)
    n["f9_losses"] = ", ".join(f"{contact_losses(F, x)}" for x in (T, H, C, S))
    n["f9_lateral_mean"] = f"{np.mean(F.series(T, lat)[1]):.0f}"
    n["f9_lateral_rms"] = f"{st[T, lat]['rms']:.0f}"


def fig11(F, n):
    """Finding 6: the paper's metric (maximum amplitude, flexible / rigid) at 1572 Hz and at wtsim's own mode."""
    mode = wheelset_counterpart(F.file(MODES_JSON))
    with open(F.file(MODES_JSON)) as f:
        modes = json.load(f)["modes"]
    n["f11_mode"] = (f"n = 4 wheel axial (web bending with 4 nodal diameters), {mode['frequency']:.0f} Hz at rest, "
                     f"backward / forward {mode['backward']:.0f} / {mode['forward']:.0f} Hz at speed")
    near = []  # every fixed-frame frequency within 10 % of the paper's 1570 Hz
    for m in modes:
        for branch in ("backward", "forward"):
            fb = m.get(branch)
            if fb and abs(fb / PAPER["f11_hz"] - 1) <= 0.10:
                near.append((fb, f"{fb:.0f} Hz (n = {m['n']} {m['type']}, {m['symmetry']}, {branch})"))
    n["f11_near"] = "; ".join(x[1] for x in sorted(set(near)))
    n["f11_mode_hz"] = f"{mode['backward']:.0f}"
    n["f11_mode_dev"] = f"{100 * (mode['backward'] / PAPER['f11_hz'] - 1):+.0f} %"
    for suffix, key in (("", "paper"), ("__wtsim_mode", "own")):
        amp = {}
        for wheelset in ("rigid", "flexible"):
            name = f"fig11_{wheelset}_wheelset{suffix}"
            wavelength = tomllib.loads(F.attr(name, "case_toml"))["excitation"]["sinusoid"]["wavelength"]
            for var in ("vertical_force", "lateral_force"):
                t, x, V, _ = F.series(name, var)
                amp[wheelset, var] = dict(max=np.max(np.abs(x - np.mean(x))), half_pp=(x.max() - x.min()) / 2,
                                          comp=component(t, x, V / wavelength), f=V / wavelength)
        n[f"f11_{key}_hz"] = f"{amp['rigid', 'lateral_force']['f']:.0f}"
        for var, short in (("vertical_force", "v"), ("lateral_force", "l")):
            r, fl = amp["rigid", var], amp["flexible", var]
            ratio = fl["max"] / r["max"]
            n[f"f11_{key}_{short}_ratio"] = f"{ratio:.2f}"
            n[f"f11_{key}_{short}"] = (f"max \\|F − mean\\| {fl['max']:.0f} vs {r['max']:.0f} N (**{ratio:.2f} ×**); half peak to "
                                        f"peak {fl['half_pp'] / r['half_pp']:.2f} ×; component at {r['f']:.0f} Hz "
                                        f"{fl['comp']:.0f} vs {r['comp']:.0f} N ({fl['comp'] / r['comp']:.2f} ×)")
            if short == "l":  # "nearly 2.5 times": criterion 2.0-3.0
                n[f"f11_{key}_l_verdict"] = verdict(2.0 <= ratio <= 3.0, partly=ratio > 1.25)
            else:  # "similar": criterion within ±20 %
                n[f"f11_{key}_v_verdict"] = verdict(abs(ratio - 1) <= 0.20)


def mean_db(f, a, b, lo, hi, absolute=False):
    sel = (f >= lo) & (f <= hi)
    d = a[sel] - b[sel]
    return float(np.mean(np.abs(d)) if absolute else np.mean(d))


def spectra(F, n):
    T, C, S = "fig12_random_timoshenko_discrete", "fig12_random_solid_continuous", "fig12_random_solid_discrete"
    L = {}
    for fig, var in (("fig14_vertical", "v"), ("fig14_lateral", "l"), ("fig16_railhead", "head"),
                     ("fig17_web", "web"), ("fig18_foot", "foot")):
        for name in (T, C, S):
            f, L[var, name] = F.bands(f"{fig}_{name}_spectrum.nc")
    # Fig. 14: sleeper-passing peak near 140 Hz on discrete support: criterion the 125 or 160 Hz band of
    # both discrete models >= 3 dB above the continuous one (partly: >= 1 dB)
    for var in ("v", "l"):
        ex = [max(L[var, m][f == b][0] - L[var, C][f == b][0] for b in (125, 160)) for m in (T, S)]
        n[f"f14_{var}_sleeper"] = f"{min(ex):+.1f} / {max(ex):+.1f}"
        n[f"f14_{var}_sleeper_verdict"] = verdict(min(ex) >= 3, partly=min(ex) >= 1)
    # vertical pinned-pinned peak near 1 kHz: criterion the 1 or 1.25 kHz band is a local maximum of both
    # discrete spectra and >= 1 dB above the continuous one
    def pp(name):
        i = [j for j, b in enumerate(f) if b in (1000, 1250)]
        return any(L["v", name][j] > L["v", name][j - 1] and L["v", name][j] > L["v", name][j + 1] for j in i)
    pp_ex = min(max(L["v", m][f == b][0] - L["v", C][f == b][0] for b in (1000, 1250)) for m in (T, S))
    n["f14_pp"] = (f"local maximum at 1–1.25 kHz: Timoshenko {'yes' if pp(T) else 'no'}, solid discrete "
                   f"{'yes' if pp(S) else 'no'}; at least {pp_ex:+.1f} dB above the continuous model there")
    n["f14_pp_verdict"] = verdict(pp(T) and pp(S) and pp_ex >= 1, partly=pp_ex >= 1)
    # vertical Timoshenko ≈ solid discrete to 2 kHz (mean |difference| <= 1 dB), different above (>= 1 dB)
    lo, hi = mean_db(f, L["v", S], L["v", T], 100, 2000, True), mean_db(f, L["v", S], L["v", T], 2500, 5000, True)
    n["f14_v_timo"] = f"mean \\|difference\\| 100 Hz–2 kHz {lo:.1f} dB, 2.5–5 kHz {hi:.1f} dB"
    n["f14_v_timo_verdict"] = verdict(lo <= 1 and hi >= 1, partly=lo <= 1)
    # lateral Timoshenko clearly lower above 1 kHz than both solid models: criterion >= 3 dB (partly > 0)
    dl = min(mean_db(f, L["l", m], L["l", T], 1250, 5000) for m in (S, C))
    n["f14_l_timo"] = (f"solid discrete − Timoshenko {mean_db(f, L['l', S], L['l', T], 1250, 5000):+.1f} dB, solid continuous − "
                       f"Timoshenko {mean_db(f, L['l', C], L['l', T], 1250, 5000):+.1f} dB (mean 1.25–5 kHz)")
    n["f14_l_timo_verdict"] = verdict(dl >= 3, partly=dl > 0)
    # continuous vs discrete solid: different to mid frequencies (>= 1 dB), agreement above 2 kHz (<= 1 dB)
    parts, high_agrees, low_differs = [], True, True
    for var, label in (("v", "vertical"), ("l", "lateral")):
        lo = mean_db(f, L[var, S], L[var, C], 100, 1250, True)
        hi = mean_db(f, L[var, S], L[var, C], 2000, 5000, True)
        parts.append(f"{label}: mean \\|difference\\| 100 Hz–1.25 kHz {lo:.1f} dB, 2–5 kHz {hi:.1f} dB")
        high_agrees, low_differs = high_agrees and hi <= 1, low_differs and lo >= 1
    n["f14_cont"] = "; ".join(parts)
    n["f14_cont_verdict"] = verdict(high_agrees and low_differs, partly=high_agrees)
    # Figs. 16-18: rail normal velocity at the three points
    lo_t, hi_t, lo_c, hi_c = [], [], [], []
    for var in ("head", "web", "foot"):
        lo_t.append(mean_db(f, L[var, S], L[var, T], 100, 1000))
        hi_t.append(mean_db(f, L[var, S], L[var, T], 1250, 5000))
        lo_c.append(mean_db(f, L[var, S], L[var, C], 100, 1250))
        hi_c.append(mean_db(f, L[var, S], L[var, C], 2000, 5000))
    fmt = lambda xs: " / ".join(f"{x:+.1f}" for x in xs)  # noqa: E731
    n["f16_low"], n["f16_high"], n["f16_cont_low"], n["f16_cont_high"] = fmt(lo_t), fmt(hi_t), fmt(lo_c), fmt(hi_c)
    n["f16_low_verdict"] = verdict(all(abs(x) <= 1.5 for x in lo_t), partly=sum(abs(x) <= 1.5 for x in lo_t) >= 2)
    lo_db, hi_db = PAPER["solid_above_1k_db"]
    inside = [lo_db <= x <= hi_db for x in hi_t]
    n["f16_high_verdict"] = verdict(all(inside), partly=any(inside)) + " (in the range at: " + (
        ", ".join(p for p, ok in zip(("railhead", "web", "foot"), inside) if ok) or "none") + ")"
    n["f16_cont_low_verdict"] = verdict(all(abs(x) >= 1 for x in lo_c), partly=any(abs(x) >= 1 for x in lo_c))
    n["f16_cont_high_verdict"] = verdict(all(abs(x) <= 1 for x in hi_c), partly=sum(abs(x) <= 1 for x in hi_c) >= 2)


def table2(F, n):
    """Wall times of the random runs (the run files' wall_time_s) with the load they ran under (runs.json)."""
    log = json.load(open(F.file(RUN_LOG))) if os.path.exists(F.file(RUN_LOG)) else {}
    labels = {"table2_rigid_timoshenko_discrete": "Rigid wheelset + Timoshenko beam track",
              "fig12_random_timoshenko_discrete": "Flexible wheelset + Timoshenko beam track",
              "table2_rigid_solid_continuous": "Rigid wheelset + 3D continuous supported track",
              "fig12_random_solid_continuous": "Flexible wheelset + 3D continuous supported track",
              "table2_rigid_solid_discrete": "Rigid wheelset + 3D discrete supported track",
              "fig12_random_solid_discrete": "Flexible wheelset + 3D discrete supported track"}
    rows = []
    for name, label in labels.items():
        minutes = PAPER["table2_min"][name]
        if not F.has(name):
            rows.append(f"| {label} | {minutes} | not run (`paper_figures.py --table2`) | | | |")
            continue
        wall = float(F.attr(name, "wall_time_s"))
        started = F.attr(name, "start_time_utc")
        e = log.get(name, {})
        threads = tomllib.loads(F.attr(name, "case_toml"))["solver"]["threads"]
        threads = "up to 2" if threads == 0 else str(threads)  # solver.threads = 0: all cores, at most 2
        # process_cpu_s: the run's own CPU time (os.wait4); older logs summed every job's children
        load = (f"{e['load_start']:.1f} → {e['load_end']:.1f}" if "load_end" in e else "not recorded") + (
            f", CPU {e['process_cpu_s']:.0f} s" if "process_cpu_s" in e else ", CPU time not recorded")
        rows.append(f"| {label} | {minutes} | {wall:.0f} | {minutes * 60 / wall:.0f} × | {started}, {threads} thread(s) | "
                    f"{load} |")
    n["table2"] = "\n".join(rows)


def common(F, n):
    with netCDF4.Dataset(F.file("fig12_random_solid_discrete.nc")) as ds:
        n["model_full"] = ds.getncattr("model")
        case = tomllib.loads(ds.getncattr("case_toml"))  # the resolved case the run used

    def value(section, key):
        table = case
        for part in section.split("."):
            table = table[part]
        v = table[key]
        return str(v).lower() if isinstance(v, bool) else str(v)
    for section, key in (("contact", "reference"), ("contact", "lateral_potential_force"), ("track.rail", "cant"),
                         ("solver", "start"), ("excitation.random", "iso3095_extrapolation")):
        n[f"case_{key}"] = value(section, key)
    n["settle_ms"] = f"{1e3 * SETTLE_S:.0f}"
    n["integrator"] = integrator_text(value)
    n["run_in_m"] = value("solver", "run_in_distance")
    n["speed_kmh"] = f"{3.6 * float(value('wheelset', 'speed')):.0f}"
    n["friction"] = value("contact", "friction_coefficient")
    speed = float(value("wheelset", "speed"))
    n["iso_f_050"], n["iso_f_063"] = f"{speed / 0.5:.0f}", f"{speed / 0.63:.0f}"
    n.update(PAPER_web=PAPER["web_bending_hz"], PAPER_rocking=PAPER["foot_rocking_hz"], PAPER_flap=PAPER["foot_flapping_hz"],
             PAPER_strips=PAPER["strips_converged"], PAPER_f11=PAPER["f11_hz"], PAPER_solid_lo=PAPER["solid_above_1k_db"][0],
             PAPER_solid_hi=PAPER["solid_above_1k_db"][1])
    n["generated_utc"] = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    n["source"] = F.attr("fig12_random_solid_discrete", "source")


def integrator_text(value):
    """The time integration of the run, in words, from its resolved [solver] table."""
    method, fixed = value("solver", "method"), value("solver", "step_control") == "fixed"
    if method == "erk":
        steps = (f"fixed {1e6 * float(value('solver', 'fixed_step')):.0f} µs steps" if fixed else
                 f"adaptive steps (relative tolerance {float(value('solver', 'relative_tolerance')):g}, absolute "
                 f"{float(value('solver', 'absolute_tolerance')):g})")
        return f"explicit Runge–Kutta {value('solver', 'erk_table')} with {steps}"
    if method == "imex-ark":
        steps = (f"fixed {1e6 * float(value('solver', 'fixed_step')):.0f} µs steps" if fixed else
                 f"adaptive steps (relative tolerance {float(value('solver', 'relative_tolerance')):g})")
        return f"IMEX {value('solver', 'imex_table')} with {steps}"
    return f"{method} (relative tolerance {float(value('solver', 'relative_tolerance')):g})"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("folder")
    p.add_argument("--page", default="", help="write the results page here")
    p.add_argument("--template", default=os.path.join(HERE, "results_template.md"))
    a = p.parse_args()
    F = Folder(a.folder)
    n = {}
    for step in (figs_4_to_8, excitation_numbers, figs_9_10, fig11, spectra, table2, common):
        step(F, n)
    print("| name | value |\n|---|---|")
    for k, v in n.items():
        if "\n" not in str(v):
            print(f"| {k} | {v} |")
    if a.page:
        with open(a.template) as f:
            page = string.Template(f.read()).substitute(n)  # a placeholder without a number is an error
        with open(a.page, "w") as f:
            f.write(page)
        print(f"wrote {a.page}", file=sys.stderr)


if __name__ == "__main__":
    main()
