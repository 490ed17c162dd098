#!/usr/bin/python3
"""Checks of the compressible linear (Possio) typical-section flutter solver (run by ctest)."""
import math
import sys

import numpy as np
from scipy import integrate, special

from tether_flutter import possio
from tether_flutter import theodorsen

ISOGAI = dict(mass_ratio=60, a=-2, x_alpha=1.8, r_alpha2=3.48, frequency_ratio=1)


def jones_loads(k, a):
    """Theodorsen's loads with Jones' C (theodorsen.py's approximation), for the k method."""
    c = 1 - sum(weight * 1j * k / (1j * k + lag) for weight, lag in theodorsen.JONES_LAGS)
    return possio.theodorsen_loads(k, a, c)


def upstream_integral_numerically(mach, k):
    """int_0^inf exp(-(eps + i lambda) t) f(t) dt at three small eps, extrapolated to eps = 0.

    The integrand oscillates as exp(-i (lambda + kappa) t) / sqrt(t); eps is set against that rate.
    The damped integral is analytic in eps, so Richardson's rule removes its eps and eps^2 terms."""
    beta = math.sqrt(1 - mach * mach)
    lam, kappa = k / beta ** 2, k * mach / beta ** 2
    values = []
    for eps in (0.04 * (lam + kappa), 0.02 * (lam + kappa), 0.01 * (lam + kappa)):
        def part(t, imaginary):
            v = np.exp(-(eps + 1j * lam) * t) * special.hankel2(0, kappa * t) * (-0.25j / beta)
            return v.imag if imaginary else v.real
        values.append(sum(integrate.quad(part, 0, 40 / eps, args=(im,), limit=50000)[0] * (1j if im else 1)
                          for im in (False, True)))
    return (8 * values[2] - 6 * values[1] + values[0]) / 3


def main():
    failures = []

    def check(name, value, expected, tolerance):
        ok = abs(value - expected) <= tolerance
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {value:.6g} (expected {expected:.6g} +- {tolerance:.2g})")
        if not ok:
            failures.append(name)

    # 1. M -> 0: Theodorsen's exact loads (NACA Report 496), every entry, about Isogai's axis a = -2
    for k in (0.05, 0.2, 0.5):
        plate, exact = possio.plate_loads(1e-3, k, -2.0), possio.theodorsen_loads(k, -2.0)
        error = np.max(np.abs(plate - exact)) / np.max(np.abs(exact))
        check(f"M 0.001, k {k}: largest load error against Theodorsen, relative", error, 0.0, 3e-3)
    # 2. steady limit: lift slope 2 pi / beta (Prandtl-Glauert), moment about the quarter chord zero
    for mach in (0.3, 0.5, 0.7):
        loads = possio.plate_loads(mach, 1e-4, -0.5)
        slope = 2 * math.pi / math.sqrt(1 - mach * mach)
        check(f"M {mach} steady lift slope", loads[0, 1].real, slope, 1e-3 * slope)
        check(f"M {mach} steady moment about c/4 over the lift", abs(loads[1, 1]) / slope, 0.0, 2e-4)
    # 3. the kernel's upstream integral (Laplace transforms continued to the imaginary axis)
    for mach, k in ((0.7, 0.3), (0.5, 0.1)):
        beta = math.sqrt(1 - mach * mach)
        closed = -(0.5j / (math.pi * k)) * math.log((1 + beta) / mach)
        numeric = upstream_integral_numerically(mach, k)
        check(f"M {mach}, k {k}: upstream integral (Im)", numeric.imag, closed.imag, 2e-5 * abs(closed))
        check(f"M {mach}, k {k}: upstream integral (Re)", numeric.real, 0.0, 2e-5 * abs(closed))
    # 4. the k method: with Jones' loads it finds theodorsen.py's p-method flutter point
    p_method = theodorsen.flutter_point(**ISOGAI)
    k_method = possio.flutter_point(0, loads=lambda k: jones_loads(k, -2.0), **ISOGAI)
    check("Isogai, Jones' loads: k-method V* over the p method's", k_method["vstar"] / p_method["vstar"], 1.0, 1e-5)
    check("... and the frequency", k_method["frequency_ratio_to_alpha"], p_method["frequency_ratio_to_alpha"], 1e-4)
    # 5. Possio's flutter point at M -> 0 is Theodorsen's (exact C)
    exact = possio.flutter_point(0, loads=lambda k: possio.theodorsen_loads(k, -2.0), **ISOGAI)
    low = possio.flutter_point(1e-3, **ISOGAI)
    check("Isogai M 0.001: Possio V* over Theodorsen's (exact C)", low["vstar"] / exact["vstar"], 1.0, 2e-3)
    print(f"Isogai case A: Theodorsen (exact C) V* {exact['vstar']:.4f} at {exact['frequency_ratio_to_alpha']:.3f} w_a;"
          f" Possio M 0.7: ", end="")
    at_07 = possio.flutter_point(0.7, **ISOGAI)
    print(f"V* {at_07['vstar']:.4f} at {at_07['frequency_ratio_to_alpha']:.3f} w_a")
    if failures:
        sys.exit("possio: failed: " + "; ".join(failures))
    print("possio: all checks passed")


if __name__ == "__main__":
    main()
