#!/usr/bin/python3
"""Work-precision diagram of the time integrators on a case: error of the contact forces against a
fine fixed-step reference run (`wtsim compare`) versus the CPU time of each whole `wtsim run`.

usage: bench/work_precision.py CASE [CASE ...] [--wtsim build/wtsim] [--end-time 0.01]
                               [--reference-step 2.5e-6] [--set key=value ...] [--only FAMILIES]
                               [--plot-dir docs/figures] [-o table.md] [--update-docs docs/performance.md]
                               [--tolerances 1e-3,1e-4,1e-5] [--atol-per-rtol 1e-4] [--fixed-steps 2e-5,1e-5,5e-6]
                               [--reference-rtol 1e-6] [--work-dir DIR]
                               [--variant 'LABEL=key=value;key=value' ...] [--baseline-variant LABEL]
                               [--reference-file REF.nc] [--run-in]

Integrators (the solver keys that exist; the case's own solver settings are overridden):
  IMEX fixed     solver.method = imex-ark, ARK436L2SA, fixed steps 20 / 10 / 5 us
  IMEX adaptive  imex-ark, ARK436L2SA, relative tolerance 1e-3 / 1e-4 / 1e-5 (absolute = 1e-4 x relative)
  ERK            erk (Dormand-Prince 5(4)), relative tolerance 1e-3 / 1e-4 / 1e-5
  CVODE          cvode-bdf (KLU on the linear part), relative tolerance 1e-3 / 1e-4 / 1e-5
  (--only may also name "ERK fixed" (Dormand-Prince at the --fixed-steps: its stability limit) and
  "ERK Verner", "ERK Cash-Karp", "ERK Fehlberg 4(5)", "ERK Bogacki-Shampine"; --tolerances and
  --atol-per-rtol set the adaptive families' tolerances, --reference-rtol replaces the IMEX
  reference by an ERK one at that rtol and atol 1e-4 x rtol, --work-dir keeps the runs and reuses
  every run (reference or not) made before with the same case, overrides and binary.)
--variant adds a run with exactly the given overrides (family "variant"; e.g. a dense output or
tolerance setting: 'Hermite 3=solver.dense_output_degree=3'); with --baseline-variant every variant is
also compared with that variant's output (column "vs baseline": on the same step sequence this is
the dense output's own interpolation difference). --reference-file compares with a run made
before (e.g. one long fine run reused by several calls; its solver_stats are quoted).
--run-in keeps the case's solver.run_in_distance (default: 0, start at the static start).
The reference is imex-ark ARK436L2SA with fixed steps of --reference-step. Every run starts at
t = 0 from the static start (solver.run_in_distance = 0) and uses one thread (solver.threads = 1),
so that its CPU time (user + system of the child process, model build and output included) is the
cost measure; wall time is reported too. Errors: rms and max of the left wheel's vertical and
lateral contact force (vertical_force, lateral_force) relative to the reference's dynamic rms, as
`wtsim compare --json` reports them. A run that fails (step limit, too much work) is listed with
its exit status instead of a point.

Per case it writes a plot PLOT_DIR/work_precision_<case name>.png (vertical and lateral error vs
CPU time, one line per integrator family) and prints a Markdown table; --update-docs replaces the
marked section of the given page with the tables and plot links of all cases."""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

from wtsim_runs import report, update_section

TOLERANCES = ["1e-3", "1e-4", "1e-5"]
ATOL_PER_RTOL = 1e-4  # absolute tolerance = this x the relative one unless --atol-per-rtol says otherwise
ERK_TABLES = {"ERK": "DORMAND_PRINCE_7_4_5", "ERK Verner": "VERNER_8_5_6", "ERK Cash-Karp": "CASH_KARP_6_4_5",
              "ERK Fehlberg 4(5)": "FEHLBERG_6_4_5", "ERK Bogacki-Shampine": "BOGACKI_SHAMPINE_4_2_3"}
DEFAULT_FAMILIES = ["IMEX fixed", "IMEX adaptive", "ERK", "CVODE"]


FIXED_STEPS = ["2e-5", "1e-5", "5e-6"]


def families(tolerances, atol_per_rtol, fixed_steps=FIXED_STEPS):
    """Integrator families -> [(setting label, case overrides)]; the tolerances of the adaptive ones."""
    def tol(r):
        return [f"solver.relative_tolerance={r}", f"solver.absolute_tolerance={float(r) * atol_per_rtol:g}"]
    out = {
        "IMEX fixed": [(f"fixed {h} s", ["solver.method=\"imex-ark\"", "solver.imex_table=\"ARK436L2SA\"",
                                         "solver.step_control=\"fixed\"", f"solver.fixed_step={h}"])
                       for h in fixed_steps],
        "IMEX adaptive": [(f"rtol {r}", ["solver.method=\"imex-ark\"", "solver.imex_table=\"ARK436L2SA\"",
                                         "solver.step_control=\"adaptive\"", *tol(r)]) for r in tolerances],
        "CVODE": [(f"rtol {r}", ["solver.method=\"cvode-bdf\"", "solver.step_control=\"adaptive\"", *tol(r)])
                  for r in tolerances],
    }
    # fixed-step Dormand-Prince: where it blows up is the explicit system's stability limit
    out["ERK fixed"] = [(f"fixed {h} s", ["solver.method=\"erk\"", "solver.erk_table=\"DORMAND_PRINCE_7_4_5\"",
                                          "solver.step_control=\"fixed\"", f"solver.fixed_step={h}"])
                        for h in fixed_steps]
    for family, table in ERK_TABLES.items():
        out[family] = [(f"rtol {r}", ["solver.method=\"erk\"", f"solver.erk_table=\"{table}\"",
                                      "solver.step_control=\"adaptive\"", *tol(r)]) for r in tolerances]
    return out


FAMILIES = families(TOLERANCES, ATOL_PER_RTOL)
CHANNELS = [("vertical", "vertical_force[wheel=left]"), ("lateral", "lateral_force[wheel=left]")]


def parse_variant(text):
    """'LABEL=key=value;key=value' -> (LABEL, [key=value, ...])."""
    label, sep, sets = text.partition("=")
    if not sep or not sets:
        raise SystemExit(f"--variant '{text}': expected 'LABEL=key=value;key=value'")
    return label, [x for x in sets.split(";") if x]


def run_case(wtsim, case, out, sets):
    """One whole `wtsim run`; returns (exit status, stderr, CPU seconds of the child, wall seconds)."""
    cmd = [wtsim, "run", case, "--progress", "none", "--overwrite", "-o", out]
    for s in sets:
        cmd += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return r.returncode, r.stderr, cpu, wall


def run_or_reuse(a, case, out, sets, reuse, key_binary=True):
    """run_case, or with reuse the earlier run of the same case, overrides and (key_binary) binary
    kept next to `out` (a settings and a cost file)."""
    key = {"case": os.path.abspath(case), "sets": sets}
    if key_binary:
        key["wtsim"] = os.path.abspath(a.wtsim)
    key = json.dumps(key)
    key_file, cost_file = out + ".settings.json", out + ".cost.json"
    if reuse and os.path.exists(out) and os.path.exists(key_file) and open(key_file).read() == key:
        cpu, wall = json.loads(open(cost_file).read())
        print(f"reusing {out}", file=sys.stderr)
        return 0, "", cpu, wall
    status, err, cpu, wall = run_case(a.wtsim, case, out, sets)
    if reuse and status == 0:
        with open(key_file, "w") as f:
            f.write(key)
        with open(cost_file, "w") as f:
            f.write(json.dumps([cpu, wall]))
    return status, err, cpu, wall


def compare(wtsim, run_file, reference, channels=None):
    """{label: (rms, max) relative to the reference's dynamic rms} for channels [(label, name[wheel=left])]."""
    channels = channels or CHANNELS
    names = ",".join(sorted({name.split("[")[0] for _, name in channels}))
    r = subprocess.run([wtsim, "compare", run_file, reference, "--json", "--vars", names], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"wtsim compare {run_file} {reference} failed ({r.returncode}): {r.stderr}")
    by_name = {c["channel"]: c for c in json.loads(r.stdout)["channels"]}
    return {label: (by_name[name]["rms_relative"], by_name[name]["max_relative"]) for label, name in channels}


def solver_stats(nc_file):
    import netCDF4  # Debian's python3-netcdf4
    with netCDF4.Dataset(nc_file) as ds:
        return ds.getncattr("solver_stats"), ds.getncattr("case_name")


def plot(rows, title, path, family_names):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharex=True)
    for ax, (label, _) in zip(axes, CHANNELS):
        for family in family_names:
            pts = [(r["cpu"], r["errors"][label][0]) for r in rows if r["family"] == family and r["errors"]]
            if pts:
                pts.sort()
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=family)
        ax.set_xlabel("CPU time of the whole run (s)")
        ax.set_ylabel(f"{label} force rms error / dynamic rms")
        ax.grid(True, which="both", alpha=0.3)
    for target, ax in zip([1e-3, 1e-2], axes):  # issue #18 accuracy targets
        ax.axhline(target, color="grey", ls="--", lw=0.8)
    axes[0].legend()
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def reference_settings(a):
    """The fine run every setting is compared with: IMEX fixed steps, or ERK at a tight tolerance (an
    independent method: its error is then not correlated with the IMEX rows')."""
    if a.reference_rtol:
        return ["solver.method=\"erk\"", "solver.erk_table=\"DORMAND_PRINCE_7_4_5\"", "solver.step_control=\"adaptive\"",
                f"solver.relative_tolerance={a.reference_rtol}",
                f"solver.absolute_tolerance={float(a.reference_rtol) * ATOL_PER_RTOL:g}"]  # not --atol-per-rtol: one reference for all
    return ["solver.method=\"imex-ark\"", "solver.imex_table=\"ARK436L2SA\"", "solver.step_control=\"fixed\"",
            "solver.fixed_step=" + a.reference_step]


def reference_label(a):
    if a.reference_rtol:
        return f"erk DORMAND_PRINCE_7_4_5 rtol {a.reference_rtol} atol {float(a.reference_rtol) * ATOL_PER_RTOL:g}"
    return f"imex-ark ARK436L2SA fixed {a.reference_step} s"


def study(a, case, tmp):
    name = os.path.splitext(os.path.basename(case))[0]
    base = ["solver.end_time=" + a.end_time, *([] if a.run_in else ["solver.run_in_distance=0"]), "solver.threads=1",
            *a.set]
    ref_file = os.path.join(tmp, name + "_reference.nc")
    ref_sets = base + reference_settings(a)
    # --work-dir keeps the reference: a later call with the same case and settings reuses it
    ref_key = ref_file + ".settings.json"
    key = json.dumps({"case": os.path.abspath(case), "sets": ref_sets, "wtsim": os.path.abspath(a.wtsim)})
    if a.reference_file:
        ref_file, status, err = a.reference_file, 0, ""
        ref_cpu, ref_wall = a.reference_cost
    elif os.path.exists(ref_file) and os.path.exists(ref_key) and open(ref_key).read() == key:
        ref_cpu, ref_wall = json.loads(open(ref_file + ".cost.json").read())
        status, err = 0, ""
        print(f"{name}: reusing the reference {ref_file}", file=sys.stderr)
    else:
        status, err, ref_cpu, ref_wall = run_case(a.wtsim, case, ref_file, ref_sets)
        if status == 0:
            with open(ref_key, "w") as f:
                f.write(key)
            with open(ref_file + ".cost.json", "w") as f:
                f.write(json.dumps([ref_cpu, ref_wall]))
    if status != 0:
        raise SystemExit(f"{case}: reference run failed ({status}): {err}")
    ref_stats, _ = solver_stats(ref_file)
    rows = []
    chosen = a.only.split(",") if a.only else DEFAULT_FAMILIES
    all_families = families(a.tolerances.split(","), a.atol_per_rtol, a.fixed_steps.split(","))
    if a.variant:
        all_families["variant"] = [parse_variant(v) for v in a.variant]
        if "variant" not in chosen:
            chosen = [*([] if not a.only else chosen), "variant"]
    baseline_file = None
    for family, runs in all_families.items():
        if family not in chosen:
            continue
        for label, sets in runs:
            out = os.path.join(tmp, f"{name}_{family}_{label}.nc".replace(" ", "_").replace("/", "-"))
            status, err, cpu, wall = run_or_reuse(a, case, out, base + sets, reuse=bool(a.work_dir))
            row = {"family": family, "label": label, "cpu": cpu, "wall": wall, "status": status, "errors": None, "stats": "",
                   "vs_baseline": None}
            if status == 0:
                row["errors"] = compare(a.wtsim, out, ref_file)
                row["stats"], _ = solver_stats(out)
                if family == "variant" and label == a.baseline_variant:
                    baseline_file = out
                if family == "variant" and baseline_file and label != a.baseline_variant:
                    row["vs_baseline"] = compare(a.wtsim, out, baseline_file)
            else:
                last = [line for line in err.strip().splitlines() if line.strip()]
                row["stats"] = f"failed (exit {status}): " + (last[-1][:160] if last else "")
            rows.append(row)
            e = row["errors"]
            print(f"{name} {family} {label}: {cpu:.1f} s CPU, {wall:.1f} s wall, "
                  + (f"vertical {e['vertical'][0]:.2e}, lateral {e['lateral'][0]:.2e}" if e else row["stats"]),
                  file=sys.stderr)
    plot_path = os.path.join(a.plot_dir, f"work_precision_{name}.png")
    os.makedirs(a.plot_dir, exist_ok=True)
    title = (f"{name}, {a.end_time} s, {' '.join(a.set) or 'case resolution'}; reference "
             + (os.path.basename(a.reference_file) if a.reference_file else reference_label(a)))
    plot(rows, title, plot_path, chosen)
    start = "after the case's run-in" if a.run_in else "from the static start"
    ref_label = f"the run {os.path.basename(a.reference_file)}" if a.reference_file else reference_label(a)
    lines = [f"**{name}** ({' '.join(a.set) or 'case resolution'}, {a.end_time} s {start}). "
             f"Reference: {ref_label}, {ref_cpu:.1f} s CPU / {ref_wall:.1f} s wall "
             f"({ref_stats}).", "",
             f"![work-precision {name}]({os.path.relpath(plot_path, a.docs_dir)})", "",
             "| integrator | setting | CPU (s) | wall (s) | vertical rms / max err | lateral rms / max err | "
             + ("vs baseline: vertical / lateral rms | " if a.baseline_variant else "") + "statistics |",
             "|---|---|---|---|---|---|" + ("---|" if a.baseline_variant else "") + "---|"]
    for r in rows:
        e, b = r["errors"], r["vs_baseline"]
        err_v = f"{e['vertical'][0]:.2e} / {e['vertical'][1]:.2e}" if e else "-"
        err_l = f"{e['lateral'][0]:.2e} / {e['lateral'][1]:.2e}" if e else "-"
        vs = ""
        if a.baseline_variant:
            vs = (f"{b['vertical'][0]:.2e} / {b['lateral'][0]:.2e}" if b else
                  ("(baseline)" if r["family"] == "variant" and r["label"] == a.baseline_variant else "-")) + " | "
        lines.append(f"| {r['family']} | {r['label']} | {r['cpu']:.1f} | {r['wall']:.1f} | {err_v} | {err_l} | {vs}{r['stats']} |")
    return lines


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("cases", nargs="+", metavar="CASE")
    p.add_argument("--wtsim", default=os.path.join(root, "build", "wtsim"))
    p.add_argument("--end-time", default="0.01")
    p.add_argument("--reference-step", default="2.5e-6", help="fixed step of the IMEX reference")
    p.add_argument("--reference-rtol", default="", help="use an ERK reference at this relative tolerance instead")
    p.add_argument("--tolerances", default=",".join(TOLERANCES), help="relative tolerances of the adaptive families")
    p.add_argument("--fixed-steps", default=",".join(FIXED_STEPS), help="steps (s) of the IMEX fixed family")
    p.add_argument("--atol-per-rtol", type=float, default=ATOL_PER_RTOL,
                   help="absolute tolerance = this x the relative tolerance (state units: m, m/s, modal m kg^0.5)")
    p.add_argument("--set", action="append", default=[], help="extra case overrides for every run (e.g. track.rail.f_max=7000)")
    p.add_argument("--only", default="", help="comma-separated integrator families (default: " + ", ".join(DEFAULT_FAMILIES) + "); offered: "
                   + ", ".join(FAMILIES))
    p.add_argument("--work-dir", default="", help="keep the runs here and reuse a reference made with the same settings")
    p.add_argument("--variant", action="append", default=[], help="'LABEL=key=value;key=value': one more run with these overrides")
    p.add_argument("--baseline-variant", default="", help="compare every variant also with this variant's output")
    p.add_argument("--reference-file", default="", help="a run made before to compare with (one case only)")
    p.add_argument("--reference-cost", default="0,0", help="CPU,wall seconds of --reference-file (for the table)")
    p.add_argument("--run-in", action="store_true", help="keep the case's run-in distance (default: start at t = 0)")
    p.add_argument("--plot-dir", default=os.path.join(root, "docs", "figures"))
    p.add_argument("-o", "--output", default="")
    p.add_argument("--update-docs", default="", help="page whose work_precision section is replaced (docs/performance.md)")
    p.add_argument("--section", default="work_precision",
                   help="name of the marked section --update-docs replaces (<!-- NAME: begin (generated by bench/work_precision.py) -->)")
    a = p.parse_args()
    a.reference_cost = [float(x) for x in a.reference_cost.split(",")]
    if a.reference_file and len(a.cases) != 1:
        raise SystemExit("--reference-file needs exactly one CASE")
    a.docs_dir = os.path.dirname(os.path.abspath(a.update_docs)) if a.update_docs else os.path.join(root, "docs")
    lines = [f"Command: `bench/work_precision.py {' '.join(os.path.relpath(c, root) for c in a.cases)}"
             + "".join(f" --set {s}" for s in a.set) + f" --end-time {a.end_time}"
             + "".join(f" {k} {v}" for k, v in [("--only", f"'{a.only}'" if a.only else ""), ("--tolerances", a.tolerances if a.tolerances != ",".join(TOLERANCES) else ""),
                                                ("--fixed-steps", a.fixed_steps if a.fixed_steps != ",".join(FIXED_STEPS) else ""),
                                                ("--reference-rtol", a.reference_rtol),
                                                ("--atol-per-rtol", f"{a.atol_per_rtol:g}" if a.atol_per_rtol != ATOL_PER_RTOL else ""),
                                                ("--reference-file", os.path.basename(a.reference_file)),
                                                ("--baseline-variant", f"'{a.baseline_variant}'" if a.baseline_variant else ""),
                                                ("--run-in", " " if a.run_in else "")] if v)
             + "".join(f" --variant '{v}'" for v in a.variant) + "`; load average at the start "
             f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores (CPU times are comparable between rows, "
             "wall times only on an idle machine).", ""]
    with tempfile.TemporaryDirectory() as scratch:
        tmp = a.work_dir or scratch
        os.makedirs(tmp, exist_ok=True)
        for case in a.cases:
            lines += study(a, case, tmp) + [""]
    report(lines, a.output)
    if a.update_docs:
        update_section(a.update_docs, a.section, "\n".join(lines) + "\n", script="work_precision")


if __name__ == "__main__":
    main()
