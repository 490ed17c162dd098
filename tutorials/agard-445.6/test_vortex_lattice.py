#!/usr/bin/python3
"""Checks of vortex_lattice.py (ctest tutorial.agard_vortex_lattice).

1. Incompressible lift slope of the AGARD planform against the Helmbold-DATCOM formula
   CL_alpha = 2 pi A / (2 + sqrt(A^2 (1 + tan^2 L_c/2) + 4)) (DATCOM sec. 4.1.3.2, kappa = 1),
   A = 3.286 (full span), mid-chord sweep 43.15 deg: the formula fits lattice/experiment data to
   a few per cent, so within 3 %.
2. Prandtl-Glauert-Goethert: the same formula with beta^2 A^2 (1 + tan^2 / beta^2) at M 0.499,
   within 3 %; and the lattice's own compressibility factor between M 0 and 0.499 within 2 % of
   the formula's (the two should share the planform error).
3. The lattice converges: 10 x 30 and 20 x 60 agree within 1 %.
4. The centre of pressure lies within 5 % of c_mac of the mean aerodynamic chord's quarter chord.
5. The doublet-lattice estimate's boxes (doublet_estimate.py, 8 x 24) in steady flow: its steady
   part (horseshoes on the boxes' doublet lines, ΔCp as unknowns) gives the lattice's 20 x 60
   lift slope at M 0.499 within 2 % (the same theory on a coarser lattice: 10 x 30 is within 1 %);
   the unsteady part is checked in tools/flutter/test_doublet_lattice.py.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vortex_lattice as vl  # noqa: E402
import doublet_estimate as de  # noqa: E402
from tether_flutter import doublet_lattice as dl  # noqa: E402


def doublet_lift_slope(mach):
    """Steady CL_alpha of the doublet-lattice boxes: Delta Cp for w / U = -1 (unit incidence)."""
    boxes = de.boxes(de.CHORDWISE, de.SPANWISE)
    steady = dl.steady_influence(boxes["receive"], boxes["a"], boxes["b"], boxes["chord"], mach)
    pressure = np.linalg.solve(steady, -np.ones(len(boxes["chord"])))
    return abs(np.sum(pressure * boxes["area"])) / np.sum(boxes["area"])

ASPECT = (2 * vl.SEMISPAN) ** 2 / ((vl.ROOT_CHORD + vl.TIP_CHORD) * vl.SEMISPAN)
# mid-chord sweep: the mid-chord line runs from 0.5 root chord to TIP_LE + 0.5 tip chord
TAN_HALF = (vl.TIP_LE + 0.5 * vl.TIP_CHORD - 0.5 * vl.ROOT_CHORD) / vl.SEMISPAN


def datcom(mach):
    b2 = 1 - mach * mach
    return 2 * math.pi * ASPECT / (2 + math.sqrt(ASPECT ** 2 * b2 * (1 + TAN_HALF ** 2 / b2) + 4))


def main():
    failures = []
    cl0, _ = vl.solve(0.0, 10, 30)
    cl5, _ = vl.solve(0.499, 10, 30)
    cl5_fine, xcp_fine = vl.solve(0.499, 20, 60)
    checks = [
        ("incompressible CL_alpha vs DATCOM", cl0, datcom(0.0), 0.03),
        ("M 0.499 CL_alpha vs DATCOM", cl5, datcom(0.499), 0.03),
        ("compressibility factor vs DATCOM", cl5 / cl0, datcom(0.499) / datcom(0.0), 0.02),
        ("lattice 10x30 vs 20x60", cl5, cl5_fine, 0.01),
        ("doublet-lattice boxes 8x24, steady, vs lattice 20x60", doublet_lift_slope(0.499), cl5_fine, 0.02),
    ]
    for name, got, want, tol in checks:
        err = got / want - 1
        print(f"{name}: {got:.4f} against {want:.4f} ({100 * err:+.2f} %, tolerance {100 * tol:.0f} %)")
        if abs(err) > tol:
            failures.append(name)
    # thin-wing theory puts the centre of pressure near the quarter chord of the mean aerodynamic
    # chord (trapezoid: c_mac = 2/3 c_r (1 + l + l^2) / (1 + l) at y = s/3 (1 + 2 l) / (1 + l))
    taper = vl.TIP_CHORD / vl.ROOT_CHORD
    c_mac = 2 / 3 * vl.ROOT_CHORD * (1 + taper + taper ** 2) / (1 + taper)
    y_mac = vl.SEMISPAN / 3 * (1 + 2 * taper) / (1 + taper)
    x_quarter = vl.TIP_LE * y_mac / vl.SEMISPAN + 0.25 * c_mac
    shift = (xcp_fine - x_quarter) / c_mac
    print(f"centre of pressure x {xcp_fine:.4f} m; mean aerodynamic chord's quarter chord {x_quarter:.4f} m "
          f"({100 * shift:+.1f} % of c_mac {c_mac:.4f} m, tolerance 5 %)")
    if abs(shift) > 0.05:
        failures.append("centre of pressure")
    if failures:
        print("FAILED:", ", ".join(failures))
        return 1
    print("vortex lattice checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
