#!/usr/bin/python3
"""Reproduces the paper's figures into a folder: Fig. 4 (track receptance, mid-span and above
sleeper), Fig. 5 (rail modes: dispersion and section shapes), Fig. 7 (strip study), Fig. 8
(contact patch, 60 kN, 0.1 % creepage), and from runs of cases/paper/: Figs. 9-11 (contact forces
under sinusoidal corrugation: contact and track options, rigid vs flexible wheelset), Figs. 12-13
(contact forces under ISO 3095 random roughness), Fig. 14 (their 1/3-octave spectra) and
Figs. 16-18 (1/3-octave spectra of the rail normal velocity at railhead, web, foot).

Besides the cases as they are, it runs their variants for docs/results.md: the 48.6 um corrugation
read as the amplitude (the cases read it as peak to peak) and Fig. 11 at wtsim's own counterpart of
the paper's 1570 Hz wheelset mode; then paper_numbers.py writes the numbers (paper_numbers.md) and,
with --page, the results page.

usage: paper_figures.py --wtsim build/wtsim [-o figures/] [--quick] [--reuse] [--jobs 2] [--table2]
                        [--page docs/results.md]

--quick: coarse models and a few ms of simulated time (for tests), not the paper's resolution.
--reuse: keep run files already in the folder (e.g. after an interrupted driver run).
The full runs (14 sinusoid runs of 0.05 s, 3 random runs of 0.2 s; 3 more with --table2) take
about 25 minutes on 2 idle cores.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import threading
import time

import paper_numbers

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.join(os.path.dirname(os.path.dirname(HERE)), "cases", "paper")
QUICK_RUN = ["track.rail.f_max=2500", "track.window_length=12", "track.rail.mesh_size_head=0.012",
             "track.rail.mesh_size=0.016", "wheelset.f_max=2000", "solver.end_time=0.004",
             "solver.run_in_distance=0", "output.rate=20000"]


def run(cmd, stdout=None):
    """Runs cmd (output discarded, or written to the file `stdout`); a failure stops the driver."""
    print("+", " ".join(cmd), flush=True)
    if stdout is None:
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    else:
        with open(stdout, "w") as f:
            subprocess.run(cmd, check=True, stdout=f)


def plot(script, *args):
    run([sys.executable, os.path.join(HERE, script), *args])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", required=True, help="path of the wtsim executable")
    p.add_argument("-o", "--output", default="figures")
    p.add_argument("--quick", action="store_true", help="coarse models (for tests), not the paper's resolution")
    p.add_argument("--reuse", action="store_true", help="keep run files already in the output folder")
    p.add_argument("--jobs", type=int, default=1, choices=[1, 2],
                   help="runs at a time (2: one solver thread each)")
    p.add_argument("--threads", default="", help="solver.threads of every run (default: 1 with --jobs 2, else 0)")
    p.add_argument("--table2", action="store_true",
                   help="also run the three rigid-wheelset random cases of Table 2 (their wall times)")
    p.add_argument("--skip", default=[], action="append", help="a run not to make (its name), repeatable")
    p.add_argument("--page", default="", help="write the results page here (docs/results.md) from the numbers")
    a = p.parse_args()
    os.makedirs(a.output, exist_ok=True)
    out = lambda name: os.path.join(a.output, name)  # noqa: E731
    rail = ["--set", "track.rail.f_max=2500", "--set", "track.window_length=12", "--set",
            "track.rail.mesh_size_head=0.012", "--set", "track.rail.mesh_size=0.016"] if a.quick else \
           ["--set", "track.rail.f_max=7000"]
    freqs = "50:2000:60" if a.quick else "20:7000:400"
    for pos in ("mid-span", "above-sleeper"):
        run([a.wtsim, "receptance", *rail, "--position", pos, "--f", freqs, "--overwrite", "-o", out(f"fig4_{pos}.nc")])
    plot("plot_receptance.py", out("fig4_mid-span.nc"), out("fig4_above-sleeper.nc"), "-o", out("fig4_receptance.png"))
    run([a.wtsim, "modes", "--component", "rail", *rail, "--overwrite", "-o", out("fig5_modes.nc")])
    plot("plot_modes.py", out("fig5_modes.nc"), "--fmin", "1000", "-o", out("fig5_rail_modes.png"))
    run([a.wtsim, "contact", "--strip-study", "--overwrite", "-o", out("fig7_strips.nc")])
    plot("plot_strip_study.py", out("fig7_strips.nc"), "-o", out("fig7_strip_study.png"))
    run([a.wtsim, "contact", "--load", "60e3", "--creepage", "0.001,0.001,0", "--strips", "19", "--overwrite",
         "--patch", out("fig8_patch.nc")])
    plot("plot_contact_patch.py", out("fig8_patch.nc"), "-o", out("fig8_contact_patch.png"))
    coupled_figures(a, out)
    numbers = [sys.executable, os.path.join(HERE, "paper_numbers.py"), a.output]
    run(numbers + (["--page", a.page] if a.page else []), stdout=out("paper_numbers.md"))


SIN_CASES = ["fig09_timoshenko_discrete_ekp", "fig09_timoshenko_discrete_hertz", "fig09_solid_continuous_ekp",
             "fig09_solid_discrete_ekp", "fig11_rigid_wheelset", "fig11_flexible_wheelset"]
RANDOM_CASES = ["fig12_random_timoshenko_discrete", "fig12_random_solid_continuous", "fig12_random_solid_discrete"]
ISO_NONE_RUN = "fig12_random_solid_discrete__iso_none"
RIGID_TABLE2_CASES = ["table2_rigid_timoshenko_discrete", "table2_rigid_solid_continuous", "table2_rigid_solid_discrete"]


def case_value(name, key):
    """A value the case file sets (cases/paper keep one key per line: `key = value  # comment`)."""
    with open(os.path.join(CASES, name + ".toml")) as f:
        for line in f:
            left = line.split("#", 1)[0]
            if "=" in left and left.split("=", 1)[0].strip() == key:
                return float(left.split("=", 1)[1])
    raise KeyError(f"{name}.toml does not set {key}")


def run_plan(a, out):
    """(output name, case, overrides) of every coupled run, in two stages: the cases as they are,
    then the variants: the other reading of the 48.6 um corrugation (as the amplitude a: depth 2a
    = 97.2 um) and Fig. 11 at wtsim's own counterpart of the paper's 1570 Hz wheelset mode."""
    base = [(n, n, []) for n in SIN_CASES + RANDOM_CASES]
    if a.table2:
        base += [(n, n, []) for n in RIGID_TABLE2_CASES]

    def variants():
        v = [(n + "__as_amplitude", n,
              [f"excitation.sinusoid.peak_to_peak={2 * case_value(n, 'sinusoid.peak_to_peak'):.6g}"])
             for n in SIN_CASES]
        mode = paper_numbers.wheelset_counterpart(out(paper_numbers.MODES_JSON))
        speed = paper_numbers.run_speed(out("fig11_flexible_wheelset.nc"))
        v += [(n + "__wtsim_mode", n, [f"excitation.sinusoid.wavelength={speed / mode['backward']:.6g}"])
              for n in ("fig11_rigid_wheelset", "fig11_flexible_wheelset")]
        # the full model without the ISO 3095 bands beyond 0.4 m (the 0.5 / 0.63 m bands sit near sleeper passing)
        v.append((ISO_NONE_RUN, "fig12_random_solid_discrete", ["excitation.random.iso3095_extrapolation=none"]))
        return v
    return base, variants


def run_all(a, out, plan):
    """Runs the plan's missing files (all with --reuse unset), `a.jobs` at a time; each run's wall
    time, CPU time and the load average at its start and end go to runs.json (Table 2 reads it)."""
    log_path = out(paper_numbers.RUN_LOG)
    lock = threading.Lock()
    threads = a.threads or ("1" if a.jobs > 1 else "0")  # two jobs on two cores: one thread each

    def one(item):
        name, case, sets = item
        path = out(name + ".nc")
        if (a.reuse and os.path.exists(path)) or name in a.skip:
            return
        sets = [*sets, *(QUICK_RUN if a.quick else []), "solver.threads=" + threads]
        cmd = [a.wtsim, "run", os.path.join(CASES, case + ".toml"), *[x for s in sets for x in ("--set", s)],
               "--progress", "none", "--overwrite", "-o", path]
        print("+", " ".join(cmd), flush=True)
        entry = {"started_utc": time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime()), "load_start": os.getloadavg()[0],
                 "overrides": sets}
        t0 = time.monotonic()
        proc = subprocess.Popen(["nice", "-n", "10", *cmd], stdout=subprocess.DEVNULL)
        _, status, usage = os.wait4(proc.pid, 0)  # this process's CPU time, not that of other jobs
        proc.returncode = os.waitstatus_to_exitcode(status)
        if proc.returncode != 0:
            raise subprocess.CalledProcessError(proc.returncode, cmd)
        entry.update(wall_s=time.monotonic() - t0, process_cpu_s=usage.ru_utime + usage.ru_stime,
                     load_end=os.getloadavg()[0])
        with lock:  # re-read: another driver on the same folder may have added runs
            log = json.load(open(log_path)) if os.path.exists(log_path) else {}
            log[name] = entry
            with open(log_path, "w") as f:
                json.dump(log, f, indent=1)

    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(one, plan))  # re-raises a failed run


def coupled_figures(a, out):
    """Figs. 9-18 from runs of cases/paper/, and the numbers docs/results.md quotes."""
    run([a.wtsim, "modes", os.path.join(CASES, "fig11_flexible_wheelset.toml"), "--component", "wheelset",
         *[x for s in (QUICK_RUN if a.quick else []) for x in ("--set", s)], "--json"],
        stdout=out(paper_numbers.MODES_JSON))
    for choice in paper_numbers.ROUGHNESS_CHOICES:  # ISO 3095 beyond 0.4 m: the realised roughness per choice
        run([a.wtsim, "roughness", os.path.join(CASES, "fig12_random_solid_discrete.toml"), "--set",
             f"excitation.random.iso3095_extrapolation={choice}", "--overwrite", "-o", out(f"fig12_roughness_{choice}.nc")])
    base, variants = run_plan(a, out)
    run_all(a, out, base)
    run_all(a, out, variants())
    runs = {n: out(n + ".nc") for n in SIN_CASES + RANDOM_CASES}

    def spectrum(run_file, var, name):
        path = out(name)
        run([a.wtsim, "spectrum", run_file, "--var", var, "--select", "wheel=left", "--bands", "third-octave",
             "--fmin", "50", "--fmax", "8000", "--overwrite", "-o", path])
        return path

    zoom = "0.002:0.004" if a.quick else "0.02:0.04"
    for var, fig in (("vertical_force", "fig9"), ("lateral_force", "fig10")):
        plot("plot_time_history.py", runs["fig09_timoshenko_discrete_ekp"], runs["fig09_timoshenko_discrete_hertz"],
             "--var", var, "--select", "wheel=left", "--zoom", zoom, "-o", out(f"{fig}a_contact_models.png"))
        plot("plot_time_history.py", runs["fig09_timoshenko_discrete_ekp"], runs["fig09_solid_continuous_ekp"],
             runs["fig09_solid_discrete_ekp"], "--var", var, "--select", "wheel=left", "--zoom", zoom,
             "-o", out(f"{fig}b_track_models.png"))
    f11 = [runs["fig11_rigid_wheelset"], runs["fig11_flexible_wheelset"]]
    f11_mode = [out("fig11_rigid_wheelset__wtsim_mode.nc"), out("fig11_flexible_wheelset__wtsim_mode.nc")]
    for var, panel in (("vertical_force", "a"), ("lateral_force", "b")):
        plot("plot_time_history.py", *f11, "--var", var, "--select", "wheel=left", "--zoom", zoom,
             "-o", out(f"fig11{panel}_wheelset_models.png"))
        plot("plot_time_history.py", *f11_mode, "--var", var, "--select", "wheel=left", "--zoom", zoom,
             "-o", out(f"fig11{panel}_wheelset_models_wtsim_mode.png"))
    rnd = [runs[n] for n in RANDOM_CASES]
    zoom = "0.002:0.004" if a.quick else "0.1:0.12"
    plot("plot_time_history.py", *rnd, "--var", "vertical_force", "--select", "wheel=left", "--zoom", zoom,
         "-o", out("fig12_vertical_force_random.png"))
    plot("plot_time_history.py", *rnd, "--var", "lateral_force", "--select", "wheel=left", "--zoom", zoom,
         "-o", out("fig13_lateral_force_random.png"))
    for var, fig in (("vertical_force", "fig14_vertical"), ("lateral_force", "fig14_lateral"),
                     ("rail_normal_velocity_railhead", "fig16_railhead"), ("rail_normal_velocity_web", "fig17_web"),
                     ("rail_normal_velocity_foot", "fig18_foot")):
        specs = [spectrum(r, var, f"{fig}_{os.path.basename(r)[:-3]}_spectrum.nc") for r in rnd]
        plot("plot_spectrum.py", *specs, "--title", var, "-o", out(f"{fig}_spectrum.png"))
        if var in ("vertical_force", "lateral_force"):
            spectrum(out(ISO_NONE_RUN + ".nc"), var, f"{fig}_{ISO_NONE_RUN}_spectrum.nc")


if __name__ == "__main__":
    main()
