#!/usr/bin/python3
"""Instruction counts per right-hand-side evaluation of a `wtsim run`, split by component.

Runs the case under valgrind's callgrind with collection switched on only inside the
integrator's advance_to (so the model build, the static start and the output file set-up are
left out), reads the inclusive / exclusive counts per function with callgrind_annotate, groups
them into the components of the coupled right-hand side and divides by the number of
evaluations the solver reports (nfe: one f_E + one f_I for IMEX, one full f for ERK; with
adaptive steps and solver.dense_output_degree 4 or 5 nfe includes the two evaluations per output
time of that Hermite dense output, the default cubic one needs none). The vector operations row counts their own instructions only (wherever called from).
Instruction counts are deterministic and independent of the machine load, unlike timings.

  /usr/bin/python3 bench/rhs_breakdown.py CASE [--wtsim build/wtsim] [--baseline OTHER_WTSIM]
      [--set key=value ...] [--end-time 1e-3] [-o table.md] [--update docs/performance.md]
      [--section rhs_breakdown]

With --baseline, the same run of a second wtsim binary gives the "before" column and the
ratio. --update replaces the section between the `rhs_breakdown` markers of a page (--section:
another marker name, e.g. rhs_breakdown_continuous for a second block on the same page).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from wtsim_runs import report, update_section  # noqa: E402

# solver/parallel_vector_ops.cpp and the SUNDIALS serial vector library
VECTOR_OPS = [f"(anonymous namespace)::{f}(" for f in (
    "linear_sum", "product", "divide", "absolute", "inverse", "add_constant", "set_constant", "scale",
    "weighted_square_sum", "dot_product", "linear_combination_range", "scale_add_multi", "for_halves",
    "elementwise", "reduce_sum")] + ["detail::blocked_linear_combination(", "detail::wrms_norm(", "N_V", "_Serial"]
# J·y: its compressed rows and a continuous support's structured part (FirstOrderSystem)
J_PRODUCT = ["RowCompressedOperator::apply_rows(", "ContinuousSupport::add_implicit_product("]
# (label, mode, patterns): "incl" sums the inclusive counts of the functions whose name contains
# a pattern (the patterns must not call each other, or the sum counts twice); "self" sums
# exclusive counts. Indented labels are parts of the row above them.
GROUPS = [
    # (the fused right-hand side of the coupled model, CoupledModel::full_rhs, evaluates f_E and
    # J·y in one pass: its J·y rows are taken out of this row and counted in the J y row)
    ("explicit part f_E (pads + contacts + wheelset rows)", "incl-minus", (["CoupledModel::explicit_rhs(",
                                                                             "CoupledModel::full_rhs("],
                                                                            J_PRODUCT)),
    ("  pad forces, two rails", "incl", ["DiscretePadForce::add_forces("]),
    ("    class-block products", "incl", ["RotatedPadBlocks::apply("]),
    ("    rotation into the class coordinates", "incl", ["DiscretePadForce::rotate_into_blocks("]),
    ("    rotation back and sleeper term into the rail", "self", ["DiscretePadForce::add_block_forces("]),
    ("    sleeper terms (DFT over the sleepers)", "incl", ["DiscretePadForce::sleeper_terms_fast("]),
    ("  contacts, two wheels (kinematics, normal + tangential solve)", "incl", ["WheelRailCoupling::evaluate("]),
    ("  contact forces into the wheelset and rail rows", "incl", ["WheelRailCoupling::apply_forces(",
                                                                  "CoupledModel::add_wheelset_loads("]),
    ("J y (IMEX: f_I; ERK: part of the full right-hand side)", "incl", J_PRODUCT),
    ("  continuous support through its harmonic structure", "incl", ["ContinuousSupport::add_implicit_product("]),
    ("linear solves with I - gamma J (block KLU, set-ups included)", "incl", ["SUNLinSolSolve", "SUNLinSolSetup"]),
    ("integrator vector operations", "self", VECTOR_OPS),
    ("event functions (contact loss)", "incl", ["CoupledModel::event_functions("]),
]
# the functions of component rows that run only inside another one (not "other")
CROSS = {
    "rail point kinematics (RailPointProbe)": ("self", ["RailPointProbe::displacement", "RailPointProbe::material_velocit",
                                                        "RailPointProbe::lateral_displacement",
                                                        "RailPointProbe::kinematics_between",
                                                        "RailPointProbe::between_pass",
                                                        "RailPointProbe::bound_displacements",
                                                        "RailPointProbe::bound_material_velocities",
                                                        "rail::(anonymous namespace)::point_sums",
                                                        "RailPointProbe::assign_interpolated"]),
    "rail point forces (RailPointProbe)": ("self", ["RailPointProbe::add_modal_forces",
                                                    "RailPointProbe::bound_add_modal_forces",
                                                    "rail::(anonymous namespace)::point_forces"]),
    "wheel point kinematics and forces (PointKinematics, PackedPointMap)": ("self", [
        "PointKinematics::", "PackedPointMap::", "wheelset::(anonymous namespace)::sums",
        "wheelset::(anonymous namespace)::add_two_point_forces"]),
    "EKP normal solve": ("incl", ["EkpNormalSolver::solve("]),
    "FASTSIM": ("incl", ["Fastsim::solve("]),
    "contact table lookup": ("incl", ["ContactGeometryTable::lookup("]),
    "strip-law energy field (contact.normal_energy = strip_law)": ("incl", ["StripLawEnergyField::evaluate("]),
}

LINE = re.compile(r"^\s*([\d,]+)\s+\(\s*[\d.]+%\)\s+(\S.*)$")


def annotate(out_file, inclusive):
    cmd = ["callgrind_annotate", f"--inclusive={'yes' if inclusive else 'no'}", "--threshold=100", out_file]
    text = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    counts = {}
    for line in text.splitlines():
        m = LINE.match(line)
        if m and "PROGRAM TOTALS" not in line:
            counts[m.group(2)] = counts.get(m.group(2), 0) + int(m.group(1).replace(",", ""))
    total = 0
    for line in text.splitlines():
        if "PROGRAM TOTALS" in line:
            total = int(line.split()[0].replace(",", ""))
    return counts, total


def profile(wtsim, case, sets, end_time, work):
    out = os.path.join(work, "callgrind.out")
    nc = os.path.join(work, "run.nc")
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--toggle-collect=*::advance_to*",
           wtsim, "run", case, "--progress", "none", "--overwrite", "-o", nc, "--set", "solver.threads=1",
           "--set", "solver.run_in_distance=0", "--set", f"solver.end_time={end_time}"]
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"run failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr[-2000:]}")
    stats = re.search(r"solver: (\S+), (nst=.*)", r.stdout + r.stderr)
    if not stats:
        sys.exit("no solver statistics in the run's output")
    fields = dict(kv.split("=") for kv in stats.group(2).split())
    inclusive, total = annotate(out, True)
    exclusive, _ = annotate(out, False)
    evaluations = int(fields["nfe"])
    steps = int(fields["nst"])

    def count(mode, patterns):
        if mode == "incl-minus":  # inclusive counts of patterns[0] less those of patterns[1] when
            # patterns[1] runs inside them (the fused CoupledModel::full_rhs; not the adapter's J·y)
            inside = count("incl", ["CoupledModel::full_rhs("]) > 0
            return count("incl", patterns[0]) - (count("incl", patterns[1]) if inside else 0)
        table = inclusive if mode == "incl" else exclusive
        return sum(v for k, v in table.items() if any(p in k for p in patterns))

    rows = [(label, count(mode, pats) / evaluations) for label, mode, pats in GROUPS]
    cross = [(label, count(mode, pats) / evaluations) for label, (mode, pats) in CROSS.items()]
    accounted = sum(v for (label, _, _), (_, v) in zip(GROUPS, rows) if not label.startswith(" "))
    rows.append(("other (integrator bookkeeping, error norms, ...)", total / evaluations - accounted))
    return {"method": stats.group(1), "stats": stats.group(2), "total": total, "evaluations": evaluations,
            "steps": steps, "rows": rows, "cross": cross}


def fmt(x):
    return f"{x / 1e3:,.0f} k"


def table(args, label, sets, new, old):
    shown = " ".join(f"--set {s}" for s in sets)
    lines = [f"**{label}** (`{shown}`): {new['method']}, {new['stats']}; nfe = {new['evaluations']}"
             + (f" (before: {old['stats']})" if old and old["stats"] != new["stats"] else "") + ".", ""]
    lines += (["| component | before | after | after / before |", "|---|---|---|---|"] if old else
              ["| component | instructions per evaluation | share |", "|---|---|---|"])
    per_eval = new["total"] / new["evaluations"]
    rows = [("**whole integration**", per_eval)] + new["rows"] + [("*across the rows above:*", None)] + new["cross"]
    before = dict([("**whole integration**", old["total"] / old["evaluations"])] + old["rows"] + old["cross"]) if old else {}
    for name, value in rows:
        shown_name = name.replace("  ", "&nbsp;&nbsp;")
        if value is None:
            lines.append(f"| {shown_name} | | | |" if old else f"| {shown_name} | | |")
        elif old:
            b = before.get(name, 0.0)
            lines.append(f"| {shown_name} | {fmt(b)} | {fmt(value)} | {value / b:.2f} |" if b > 0 else
                         f"| {shown_name} | - | {fmt(value)} | - |")
        else:
            lines.append(f"| {shown_name} | {fmt(value)} | {100 * value / per_eval:.1f} % |")
    return lines + [""]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--wtsim", default="build/wtsim")
    ap.add_argument("--baseline", default="", help="a second wtsim binary: 'before' column and ratio")
    ap.add_argument("--set", action="append", default=[], dest="sets", help="for every variant")
    ap.add_argument("--variant", action="append", default=[],
                    help="LABEL=key=value;key=value (repeatable; default: the case's integrator and adaptive ERK)")
    ap.add_argument("--end-time", default="1e-3")
    ap.add_argument("-o", "--output", default="")
    ap.add_argument("--update", default="", help="page whose rhs_breakdown section is replaced")
    ap.add_argument("--section", default="rhs_breakdown", help="marker name of the section --update replaces")
    args = ap.parse_args()
    variants = args.variant or ["the case's integrator=", "adaptive ERK=solver.method=erk;solver.step_control=adaptive"]
    lines = [f"Case `{args.case}`, {args.end_time} s from the static start, one thread, callgrind with collection "
             f"inside the integrator only. Command: `bench/rhs_breakdown.py {args.case} "
             + " ".join(f"--set {s}" for s in args.sets) + f" --end-time {args.end_time}"
             + "".join(f' --variant "{v}"' for v in args.variant)
             + (" --baseline OLD_WTSIM" if args.baseline else "")
             + (f" --section {args.section}" if args.section != "rhs_breakdown" else "") + "`.", ""]
    with tempfile.TemporaryDirectory() as work:
        for v in variants:
            label, _, extra = v.partition("=")
            sets = args.sets + [x for x in extra.split(";") if x]
            new = profile(args.wtsim, args.case, sets, args.end_time, work)
            old = profile(args.baseline, args.case, sets, args.end_time, work) if args.baseline else None
            lines += table(args, label, sets, new, old)
    report(lines, args.output)
    if args.update:
        update_section(args.update, args.section, "\n".join(lines) + "\n", script="rhs_breakdown")


if __name__ == "__main__":
    main()
