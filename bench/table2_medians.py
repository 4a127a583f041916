#!/usr/bin/python3
"""Combine repeated bench/run_table2.py outputs into one Table 2: per row the wall times of the
two-thread runs, their median, the speed-up against the paper's CPU minutes, and (optionally) the
one-thread run and its ratio to the two-thread median.

usage: bench/table2_medians.py RUN.md [RUN.md ...] [--one-thread RUN1.md] [-o table.md]

Each RUN.md is the -o output of `bench/run_table2.py --resolution paper` (the same binary and
machine, one run after the other); --one-thread the output of the same with `--threads 1`.
The rows are matched by their "model options" text. Repeated runs on this 2-core VM vary by up
to ±15 %: take at least three."""
import argparse
import statistics
import sys


def read_table(path):
    """model options -> (paper CPU minutes, wall s, solver statistics)"""
    rows = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 4 or cells[0] in ("model options", "") or cells[0].startswith("---"):
            continue
        try:
            minutes, wall = float(cells[1]), float(cells[2])
        except ValueError:
            continue
        rows[cells[0]] = (minutes, wall, cells[-1])
    if not rows:
        raise SystemExit(f"{path}: no Table 2 rows found (expected bench/run_table2.py output)")
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", help="two-thread run_table2.py outputs")
    p.add_argument("--one-thread", default="", help="a --threads 1 run_table2.py output")
    p.add_argument("-o", "--output", default="")
    a = p.parse_args()
    runs = [read_table(f) for f in a.runs]
    single = read_table(a.one_thread) if a.one_thread else {}
    names = list(runs[0])
    for f, r in zip(a.runs[1:], runs[1:]):
        if list(r) != names:
            raise SystemExit(f"{f}: rows differ from {a.runs[0]}")
    head = ["model options", "paper CPU time (min)",
            "wtsim wall time (s), 2 threads: runs " + " / ".join(str(i + 1) for i in range(len(runs))),
            "median", "speed-up (median)"]
    if single:
        head += ["1 thread (s)", "1 thread / 2 threads (median)"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name in names:
        minutes = runs[0][name][0]
        walls = [r[name][1] for r in runs]
        med = statistics.median(walls)
        cells = [name, f"{minutes:g}", " / ".join(f"{w:.1f}" for w in walls), f"{med:.1f}", f"{60 * minutes / med:.0f}x"]
        if single:
            w1 = single[name][1]
            cells += [f"{w1:.1f}", f"{w1 / med:.2f}"]
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("Solver statistics of run 1: " + "; ".join(f"{n}: {runs[0][n][2]}" for n in names) + ".")
    text = "\n".join(out) + "\n"
    if a.output:
        open(a.output, "w").write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
