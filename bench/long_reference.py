#!/usr/bin/python3
"""Errors of integrator settings over a whole long run against one fine reference run of the same
case: the 0.2 s Table 2 run of the full model by default (paper resolution, run-in included,
ISO 3095 roughness), which is where the 0.01 s work-precision runs (bench/work_precision.py) do
not say how the errors grow.

usage: bench/long_reference.py [CASE] [--wtsim build/wtsim] [--set key=value ...] [--work-dir DIR]
                               [--setting 'LABEL=key=value;key=value' ...] [--pair 'LABEL A|LABEL B' ...]
                               [-o table.md] [--update-docs docs/performance.md] [--section NAME]

Every run is a whole `wtsim run CASE` with solver.threads = 1 and the case's own end time and
run-in, plus the setting's overrides (bench/work_precision.py's run_case: CPU = user + system of
the child). The first --setting is the reference (default: Dormand-Prince rtol 1e-6 / atol 1e-10
with degree-5 Hermite output); the others are compared with it by `wtsim compare` (rms and max
of the left wheel's vertical, lateral and longitudinal contact force relative to the reference's
dynamic rms). --pair compares two settings with each other (e.g. the explicit and the IMEX run,
to see which one carries their difference). With --work-dir the runs are kept and reused when a
later call asks for the same case and overrides (a settings file next to each run). The table
also gives the right-hand side evaluations (nfe) and CPU time of each run relative to the second
setting (the cases' integrator before the change), the expected gain of the Table 2 row, and the nfe
scaled to the second setting's lateral rms error as an order-5 method's would be (nfe ∝ error^(−1/5)
at a fixed order: the cost at equal accuracy, to compare pairs and controllers run at one
tolerance). --section names the generated block of --update-docs (default long_reference)."""
import argparse
import os
import sys
import tempfile

from work_precision import compare, parse_variant, run_or_reuse, solver_stats
from wtsim_runs import report, update_section

DEFAULT_SETTINGS = [
    "reference: ERK rtol 1e-6 / atol 1e-10=solver.method=\"erk\";solver.erk_table=\"DORMAND_PRINCE_7_4_5\";"
    "solver.step_control=\"adaptive\";solver.relative_tolerance=1e-6;solver.absolute_tolerance=1e-10;"
    "solver.dense_output_degree=5",
]


def nfe(stats):
    return int(next(x for x in stats.split() if x.startswith("nfe=")).split("=")[1])


def run_or_reuse_setting(a, case, label, sets, work):
    """One setting's run in WORK, reused when made before with the same case and overrides (by
    any build: name every key a setting depends on, e.g. solver.dense_output_degree)."""
    out = os.path.join(work, label.split(":")[0].replace(" ", "_").replace("/", "-") + ".nc")
    status, err, cpu, wall = run_or_reuse(a, case, out, sets, reuse=True, key_binary=False)
    if status != 0:
        raise SystemExit(f"{label}: run failed ({status}): {err}")
    print(f"{label}: {cpu:.1f} s CPU, {wall:.1f} s wall", file=sys.stderr)
    return out, cpu, wall


def errors(wtsim, run_file, reference):
    return compare(wtsim, run_file, reference, [(k, f"{k}_force[wheel=left]") for k in ("vertical", "lateral", "longitudinal")])


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", nargs="?", default=os.path.join(root, "cases", "paper", "fig12_random_solid_discrete.toml"))
    p.add_argument("--wtsim", default=os.path.join(root, "build", "wtsim"))
    p.add_argument("--set", action="append", default=[], help="overrides for every run (default: track.rail.f_max=7000)")
    p.add_argument("--setting", action="append", default=[], help="'LABEL=key=value;key=value' (the first one is the reference)")
    p.add_argument("--pair", action="append", default=[], help="'LABEL A|LABEL B': compare A with B")
    p.add_argument("--work-dir", default="")
    p.add_argument("-o", "--output", default="")
    p.add_argument("--update-docs", default="")
    p.add_argument("--section", default="long_reference", help="marker name of the generated block in --update-docs")
    a = p.parse_args()
    sets = a.set or ["track.rail.f_max=7000"]
    settings = [parse_variant(s) for s in (a.setting or DEFAULT_SETTINGS)]
    if len(settings) < 2:
        settings = [parse_variant(s) for s in DEFAULT_SETTINGS] + settings
    lines = [f"Command: `bench/long_reference.py {os.path.relpath(os.path.abspath(a.case), root)}"
             + "".join(f" --set {s}" for s in a.set)
             + "".join(f" --setting '{s}'" for s in a.setting) + "".join(f" --pair '{s}'" for s in a.pair)
             + (f" --section {a.section}" if a.section != "long_reference" else "")
             + f"`; load average at the start {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores (one thread per run; "
             "CPU times are noisy under load, nfe is exact).", ""]
    with tempfile.TemporaryDirectory() as scratch:
        work = a.work_dir or scratch
        os.makedirs(work, exist_ok=True)
        runs = {}
        for label, over in settings:
            out, cpu, wall = run_or_reuse_setting(a, a.case, label, ["solver.threads=1", *sets, *over], work)
            stats, _ = solver_stats(out)
            runs[label] = (out, cpu, wall, stats)
        ref_label = settings[0][0]
        ref = runs[ref_label][0]
        base_label = settings[1][0]
        base_nfe, base_cpu = nfe(runs[base_label][3]), runs[base_label][1]
        ref_cpu = runs[ref_label][1]
        ref_cost = "CPU time not recorded" if ref_cpu != ref_cpu else f"{ref_cpu:.0f} s CPU"  # NaN: registered without
        lines += [f"Reference: {ref_label} ({runs[ref_label][3]}, {ref_cost}). Errors of the "
                  "left wheel's contact forces relative to the reference's dynamic rms; ratios against "
                  f"\"{base_label}\".", "",
                  "| setting | vertical rms / max | lateral rms / max | longitudinal rms / max | nfe | nfe ratio | nfe ratio at equal lateral error | CPU (s) | CPU ratio | statistics |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        base_lateral = errors(a.wtsim, runs[base_label][0], ref)["lateral"][0]
        for label, _ in settings[1:]:
            out, cpu, wall, stats = runs[label]
            e = errors(a.wtsim, out, ref)
            equal_error = nfe(stats) / base_nfe * (e["lateral"][0] / base_lateral) ** 0.2
            lines.append(f"| {label} | " + " | ".join(f"{e[k][0]:.2e} / {e[k][1]:.2e}" for k in ("vertical", "lateral", "longitudinal"))
                         + f" | {nfe(stats)} | {nfe(stats) / base_nfe:.3f} | {equal_error:.3f} | {cpu:.1f} | {cpu / base_cpu:.2f} | {stats} |")
        if a.pair:
            lines += ["", "| run A − run B | vertical rms / max | lateral rms / max | longitudinal rms / max |", "|---|---|---|---|"]
            for pair in a.pair:
                la, lb = pair.split("|")
                e = errors(a.wtsim, runs[la][0], runs[lb][0])
                lines.append(f"| {la} − {lb} | " + " | ".join(f"{e[k][0]:.2e} / {e[k][1]:.2e}" for k in ("vertical", "lateral", "longitudinal")) + " |")
    report(lines, a.output)
    if a.update_docs:
        update_section(a.update_docs, a.section, "\n".join(lines) + "\n", script="long_reference")


if __name__ == "__main__":
    main()
