#!/usr/bin/python3
"""Checks of tether_flutter.doublet_lattice (ctest tools.flutter_doublet_lattice).

1. The kernel integral I1(u1, k1) against independent values: k1 = 0 in closed form
   (1 - u1 / sqrt(1 + u1^2)), the whole line 2 k1 K_1(k1) (u1 -> -inf), and scipy's adaptive
   Fourier quadrature (QAWF) elsewhere; within 1e-5.
2. Two independent steady formulations agree: the horseshoes of the Prandtl-Glauert frame (D0)
   and Landahl's steady kernel numerator K10 = -1 - x0/R integrated with the quartic finite-part
   rule, at M 0.5 for receivers beside, behind and ahead of swept lines; within 0.5 %.
3. The 2D limit: the root strip of a rectangular wing of aspect ratio 20 (6 x 20 boxes, the
   image across the root) plunging at k = 0.1, 0.3, 0.6 carries the lift of the oscillating flat
   plate in 2D — Theodorsen's (exact, Hankel functions) at M 0 and Possio's (tether_flutter.possio,
   an independent kernel and collocation) at M 0.5 — within 2 % in magnitude and 2 degrees in phase
   (the finite span's own effect on the root strip is of order 1 / aspect ratio).
"""
import math
import os
import sys

import numpy as np
from scipy import integrate, special

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tether_flutter import doublet_lattice as dl  # noqa: E402
from tether_flutter import possio  # noqa: E402

failures = []


def check(name, ok, detail):
    print(("ok   " if ok else "FAIL ") + name + ": " + detail)
    if not ok:
        failures.append(name)


def i1_reference(u1, k1):
    f = lambda u: (1 + u * u) ** -1.5
    if k1 == 0:
        return 1 - u1 / math.sqrt(1 + u1 * u1)
    start, value = max(u1, 0.0), 0.0
    if u1 < 0:
        value += integrate.quad(lambda u: f(u) * math.cos(k1 * u), u1, 0, limit=400)[0]
        value -= 1j * integrate.quad(lambda u: f(u) * math.sin(k1 * u), u1, 0, limit=400)[0]
    value += integrate.quad(f, start, np.inf, weight="cos", wvar=k1, limit=400)[0]
    value -= 1j * integrate.quad(f, start, np.inf, weight="sin", wvar=k1, limit=400)[0]
    return value


def kernel_integral():
    worst = 0.0
    for u1 in (-20.0, -3.0, -0.5, 0.0, 0.4, 2.0, 15.0):
        for k1 in (0.0, 0.05, 0.3, 1.0, 3.0):
            worst = max(worst, abs(dl.kernel_integral_i1(u1, k1) - i1_reference(u1, k1)))
    for k1 in (1e-3, 0.2, 1.5):
        worst = max(worst, abs(dl.kernel_integral_i1(-1e9, k1) - 2 * k1 * special.k1(k1)))
    check("I1 against closed forms and adaptive quadrature", worst < 1e-5, f"largest error {worst:.2e}")


def steady_formulations():
    mach = 0.5
    a = np.array([[0.0, 0.0], [0.3, 0.12]])
    b = np.array([[0.1, 0.2], [0.35, 0.2]])
    chords = np.array([0.2, 0.15])
    receivers = np.array([[0.5, 0.4], [0.15, 0.1], [0.4, 0.15], [-0.3, 0.3], [2.0, 0.03]])
    horseshoes = dl.steady_influence(receivers, a, b, chords, mach, mirror=False)
    kernel = np.zeros_like(horseshoes)
    for s in range(len(a)):
        centre, e = 0.5 * (a[s] + b[s]), 0.5 * (b[s, 1] - a[s, 1])
        eta = e * dl._FRACTIONS
        xi = centre[0] + (b[s, 0] - a[s, 0]) / (2 * e) * eta
        for r, (x, y) in enumerate(receivers):
            _, k10 = dl.planar_kernel_numerators(x - xi, y - centre[1] - eta, 0.0, 1.0, mach)
            kernel[r, s] = -chords[s] / (8 * math.pi) * dl._finite_part_quartic(k10, y - centre[1], e)
    error = np.max(np.abs(kernel - horseshoes) / np.max(np.abs(horseshoes)))
    check("steady kernel = horseshoes (M 0.5)", error < 5e-3, f"largest difference {100 * error:.2f} % of the largest entry")


def strip_wing(chordwise, spanwise, semispan, chord=1.0):
    ys = np.linspace(0, semispan, spanwise + 1)
    a, b, receive, chords = [], [], [], []
    for j in range(spanwise):
        for i in range(chordwise):
            x = chord * (i + 0.25) / chordwise
            a.append([x, ys[j]])
            b.append([x, ys[j + 1]])
            receive.append([x + 0.5 * chord / chordwise, 0.5 * (ys[j] + ys[j + 1])])
            chords.append(chord / chordwise)
    return map(np.array, (a, b, receive, chords))


def two_dimensional_limit():
    chordwise = 6
    a, b, receive, chords = strip_wing(chordwise, 20, 10.0)  # chord 1, b = 0.5
    for mach in (0.0, 0.5):
        steady = dl.steady_influence(receive, a, b, chords, mach)
        for k in (0.1, 0.3, 0.6):
            omega = 2 * k  # U = 1
            d = dl.influence(receive, a, b, chords, omega, 1.0, mach, steady=steady)
            pressure = np.linalg.solve(d, np.full(len(receive), 1j * omega))  # plunge h = 1 up
            lift = 0.5 * np.sum(pressure[:chordwise] * chords[:chordwise]) / 0.5  # L / (rho U^2 b)
            if mach == 0:
                c = special.hankel2(1, k) / (special.hankel2(1, k) + 1j * special.hankel2(0, k))
                reference = 2 * (math.pi * k * k - 2j * math.pi * k * c)  # Theodorsen, h/b = 2 up
                name = "Theodorsen"
            else:
                reference = -2 * possio.plate_loads(mach, k, 0.0)[0, 0]  # Possio: h positive down
                name = "Possio"
            ratio, phase = abs(lift) / abs(reference), math.degrees(np.angle(lift / reference))
            check(f"root strip vs {name}, M {mach}, k {k}", abs(ratio - 1) < 0.02 and abs(phase) < 2.0,
                  f"|L| ratio {ratio:.4f}, phase {phase:+.2f} deg")


def main():
    kernel_integral()
    steady_formulations()
    two_dimensional_limit()
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")
    print("all doublet-lattice checks passed")


if __name__ == "__main__":
    main()
