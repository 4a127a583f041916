#!/usr/bin/python3
"""Reproduces the paper's figures into a folder: Fig. 4 (track receptance, mid-span and above
sleeper), Fig. 5 (rail modes: dispersion and section shapes), Fig. 7 (strip study), Fig. 8
(contact patch, 60 kN, 0.1 % creepage), and from runs of cases/paper/: Figs. 9-11 (contact forces
under sinusoidal corrugation: contact and track options, rigid vs flexible wheelset), Figs. 12-13
(contact forces under ISO 3095 random roughness), Fig. 14 (their 1/3-octave spectra) and
Figs. 16-18 (1/3-octave spectra of the rail normal velocity at railhead, web, foot).

usage: paper_figures.py --wtsim build/wtsim [-o figures/] [--quick] [--reuse] [--skip-runs]

--quick: coarse models and a few ms of simulated time (for tests), not the paper's resolution.
--reuse: keep run files already in the folder (e.g. after an interrupted driver run).
The full runs (0.05 s sinusoid cases, 0.2 s random cases) take some minutes on 2 cores.
"""
import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.join(os.path.dirname(os.path.dirname(HERE)), "cases", "paper")
QUICK_RUN = ["track.rail.f_max=2500", "track.window_length=12", "track.rail.mesh_size_head=0.012",
             "track.rail.mesh_size=0.016", "wheelset.f_max=2000", "solver.end_time=0.004",
             "solver.run_in_distance=0", "output.rate=20000"]


def run(cmd):
    print("+", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def plot(script, *args):
    run([sys.executable, os.path.join(HERE, script), *args])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--wtsim", required=True, help="path of the wtsim executable")
    p.add_argument("-o", "--output", default="figures")
    p.add_argument("--quick", action="store_true", help="coarse models (for tests), not the paper's resolution")
    p.add_argument("--reuse", action="store_true", help="keep run files already in the output folder")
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


def coupled_figures(a, out):
    """Figs. 9-18 from runs of cases/paper/."""
    def case_run(name):
        path = out(name + ".nc")
        if not (a.reuse and os.path.exists(path)):
            sets = [x for s in (QUICK_RUN if a.quick else []) for x in ("--set", s)]
            run([a.wtsim, "run", os.path.join(CASES, name + ".toml"), *sets, "--progress", "none", "--overwrite",
                 "-o", path])
        return path

    def spectrum(run_file, var, name):
        path = out(name)
        run([a.wtsim, "spectrum", run_file, "--var", var, "--select", "wheel=left", "--bands", "third-octave",
             "--fmin", "50", "--fmax", "8000", "--overwrite", "-o", path])
        return path

    sin_cases = ["fig09_timoshenko_discrete_ekp", "fig09_timoshenko_discrete_hertz", "fig09_solid_continuous_ekp",
                 "fig09_solid_discrete_ekp"]
    runs = {n: case_run(n) for n in sin_cases}
    zoom = "0.002:0.004" if a.quick else "0.02:0.04"
    for var, fig in (("vertical_force", "fig9"), ("lateral_force", "fig10")):
        plot("plot_time_history.py", runs["fig09_timoshenko_discrete_ekp"], runs["fig09_timoshenko_discrete_hertz"],
             "--var", var, "--select", "wheel=left", "--zoom", zoom, "-o", out(f"{fig}a_contact_models.png"))
        plot("plot_time_history.py", runs["fig09_timoshenko_discrete_ekp"], runs["fig09_solid_continuous_ekp"],
             runs["fig09_solid_discrete_ekp"], "--var", var, "--select", "wheel=left", "--zoom", zoom,
             "-o", out(f"{fig}b_track_models.png"))
    f11 = [case_run("fig11_rigid_wheelset"), case_run("fig11_flexible_wheelset")]
    for var, panel in (("vertical_force", "a"), ("lateral_force", "b")):
        plot("plot_time_history.py", *f11, "--var", var, "--select", "wheel=left", "--zoom", zoom,
             "-o", out(f"fig11{panel}_wheelset_models.png"))
    rnd = [case_run(n) for n in ("fig12_random_timoshenko_discrete", "fig12_random_solid_continuous",
                                 "fig12_random_solid_discrete")]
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
    with open(out("numbers.md"), "w") as f:  # the numbers docs/results.md quotes
        subprocess.run([sys.executable, os.path.join(HERE, "paper_numbers.py"), a.output], check=True, stdout=f)


if __name__ == "__main__":
    main()
