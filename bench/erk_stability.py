#!/usr/bin/python3
"""Stability of the explicit Dormand-Prince 5(4) pair (solver.erk_table = DORMAND_PRINCE_7_4_5) on
the modal system of the cases: where its stability region meets the real and the imaginary axis,
and, for the highest modal frequency f_max and a step h, the growth |R(i w h)| of an undamped mode
per step against the decay exp(-eta/2 w h) that the modal loss factor eta gives it.

usage: bench/erk_stability.py [--f-max 10000] [--steps 1.1e-5,1.3e-5,2e-5,2.2e-5] [--loss-factors 0.012,0.001]

R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 + z^5/120 + z^6/600 is the stability function of the
7-stage DP5 solution (Hairer, Norsett & Wanner, Solving ODEs I, section II.5). A mode of
frequency w and loss factor eta has the eigenvalues w (-eta/2 +- i) (eta << 1); it is integrated
stably when |R(h w (-eta/2 + i))| <= 1."""
import argparse
import cmath
import math


def R(z):
    return sum(z ** k / math.factorial(k) for k in range(6)) + z ** 6 / 600.0


def axis_limit(direction, step=1e-4):
    """Smallest |z| > 0 along the ray z = x * direction at which |R(z)| exceeds 1 (+1e-12)."""
    x = step
    while abs(R(x * direction)) <= 1.0 + 1e-12:
        x += step
    return x


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--f-max", type=float, default=10000.0, help="Hz, highest modal frequency (rail / wheelset f_max)")
    p.add_argument("--steps", default="1.1e-5,1.3e-5,2e-5,2.2e-5", help="s, comma-separated steps")
    p.add_argument("--loss-factors", default="0.012,0.001", help="modal loss factors (rail, wheelset defaults)")
    a = p.parse_args()
    print(f"DP5 stability region: real axis to -{axis_limit(-1.0):.3f}, imaginary axis to +-{axis_limit(1j):.3f} i")
    w = 2.0 * math.pi * a.f_max
    etas = [float(e) for e in a.loss_factors.split(",")]
    print(f"highest modal frequency {a.f_max:g} Hz: w = {w:.4g} rad/s")
    print("| h (us) | w h | " + " | ".join(f"amplification per step, eta = {e:g}" for e in etas) + " |")
    print("|---|---|" + "---|" * len(etas))
    for h in (float(s) for s in a.steps.split(",")):
        cells = [f"{abs(R(w * h * complex(-e / 2.0, 1.0))):.6f}" for e in etas]
        print(f"| {h * 1e6:.1f} | {w * h:.3f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
