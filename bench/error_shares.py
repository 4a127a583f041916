#!/usr/bin/python3
"""Which state components set the adaptive ERK steps: shares of the error norm per step.

A diagnostic, not a feature: bench/diagnostics/erk_error_shares.patch makes a build of wtsim step
ERK runs one step at a time (ARK_ONE_STEP, then the dense output at the output time, so the step
sequence is that of a normal run) and, after every accepted step, splits the squared WRMS norm of
ARKODE's local error estimate Σ (e_i w_i)² (ERKStepGetEstLocalErrors, ERKStepGetErrWeights) into
the components' shares. It writes, when WTSIM_DIAG_ERR=FILE is set,
  FILE        per component: index, state name, mean share over all steps, mean share over the
              steps right after an error-test failure (the retried step),
  FILE.steps  per step: t, h, the norm, failure before it (0/1), the largest component, its share.
Two more switches of that build: WTSIM_DIAG_WS_ATOL=F multiplies the absolute tolerance of the
wheelset rates by F, WTSIM_DIAG_UB=U sets the upper bound of the controller's step-growth dead band
(1.5 in wtsim: a proposed change in [1, U] keeps the step).

  git worktree add /tmp/diag HEAD && cd /tmp/diag && git apply bench/diagnostics/erk_error_shares.patch
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build --target wtsim
  WTSIM_DIAG_ERR=/tmp/shares.txt build/wtsim run CASE --set solver.threads=1 -o run.nc
  /usr/bin/python3 bench/error_shares.py /tmp/shares.txt run.nc

This script groups the shares: rails (displacements, rates, sleepers) and the wheelset's
coordinates and rates by frequency band (from the run's wheelset_mode_frequencies_hz), and
summarises the step sequence (median norm, step changes up / down)."""
import argparse
import re

import netCDF4
import numpy as np


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("shares", help="WTSIM_DIAG_ERR file of the diagnostic build")
    p.add_argument("run", help="the run's NetCDF output (wheelset mode frequencies)")
    p.add_argument("--bands", default="0,4000,6000,7000,8000,9000,10000,1e9", help="Hz, wheelset band edges")
    a = p.parse_args()
    rows = [line.rstrip("\n").split("\t") for line in open(a.shares) if not line.startswith("#")]
    names = [r[1] for r in rows]
    share_all = np.array([float(r[2]) for r in rows])
    share_fail = np.array([float(r[3]) for r in rows])
    groups = {}

    def add(key, i):
        g = groups.setdefault(key, [0.0, 0.0])
        g[0] += share_all[i]
        g[1] += share_fail[i]

    with netCDF4.Dataset(a.run) as nc:
        freq_text = nc.getncattr("wheelset_mode_frequencies_hz") if "wheelset_mode_frequencies_hz" in nc.ncattrs() else ""
        nw = int(nc.getncattr("wheelset_mode_count")) if "wheelset_mode_count" in nc.ncattrs() else 0
    freqs = [float(x) for x in re.findall(r"[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?", freq_text.split("(")[0])][:nw]
    edges = [float(x) for x in a.bands.split(",")]
    for i, n in enumerate(names):
        if n.startswith("rail."):
            kind = "rates" if n.endswith(".qdot") else "displacements" if ".mode(" in n else "sleepers / layer"
            add(f"rails, modal {kind}" if ".mode(" in n else f"rails, {kind}", i)
        elif n.startswith("wheelset.mode"):
            k = int(re.match(r"wheelset\.mode(\d+)", n).group(1))
            f = freqs[k] if k < len(freqs) else float("nan")
            band = next((f"{edges[j]:.0f}-{edges[j + 1]:.0f} Hz" for j in range(len(edges) - 1)
                         if edges[j] <= f < edges[j + 1]), "?")
            add(f"wheelset {'rates' if n.endswith('.rate') else 'coordinates'}, {band}", i)
        else:
            add(n.split(".")[0], i)
    header = open(a.shares).readline().split()
    print(f"{header[2]} steps, {header[4]} retried after an error-test failure\n")
    print("| components | share of the squared error norm, all steps | after a failure |")
    print("|---|---|---|")
    for key in sorted(groups, key=lambda k: -groups[k][0]):
        print(f"| {key} | {groups[key][0]:.3f} | {groups[key][1]:.3f} |")
    steps = np.loadtxt(a.shares + ".steps", ndmin=2)
    h, norm = steps[:, 1], steps[:, 2]
    ratio = h[1:] / h[:-1]
    print(f"\nsteps {len(h)}, mean h {h.mean():.3e} s, norm median {np.median(norm):.3f} / 90 % {np.percentile(norm, 90):.3f}"
          f" / 99 % {np.percentile(norm, 99):.3f}; step changes up {(ratio > 1 + 1e-9).sum()}, down {(ratio < 1 - 1e-9).sum()}")


if __name__ == "__main__":
    main()
