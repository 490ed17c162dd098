#!/usr/bin/python3
"""Lift slope and centre of pressure of the AGARD 445.6 planform by a vortex lattice.

    vortex_lattice.py [--mach 0.499] [--chordwise 20] [--spanwise 60]

An independent check of the Euler meshes' steady lift (README, "Steady lift against a vortex
lattice"): thin-wing theory, no thickness, so the Euler value should come out a few per cent
above it. Horseshoe vortices on the quarter-chord lines of the panels, control points at the
three-quarter chord, the image wing across the root (symmetry plane), trailing legs streamwise.
Compressibility by the Prandtl-Glauert-Goethert rule (e.g. Katz & Plotkin, Low-Speed
Aerodynamics, sec. 4.8): the incompressible flow about the wing stretched by 1/beta in x at
incidence beta*alpha, Cp = Cp_inc / beta^2, so CL_alpha = CL_alpha_inc(stretched) / beta.
The planform is make_mesh.py's (root chord 0.5587 m, tip chord 0.3682 m, semi-span 0.762 m, tip
leading edge 0.8094 m aft), imported from it so that the lattice and the Euler meshes share it.
"""
import argparse
import math

import numpy as np

from make_mesh import ROOT_CHORD, SEMISPAN, TIP_CHORD, TIP_LE
from tether_flutter.doublet_lattice import horseshoe_w
B_S = 0.27935  # the reference root semichord the flow's CM is divided by


def lattice(mach, nc, ns):
    """The lattice of the planform in the Prandtl-Glauert-Goethert frame: bound-vortex ends and
    control points (stretched x), the bound vortices' physical midpoints (load points), their
    spanwise widths, and the influence matrix (w at each control point per unit circulation of
    each horseshoe and its image across the root)."""
    beta = math.sqrt(1 - mach * mach)
    lead = lambda y: TIP_LE * y / SEMISPAN
    chord = lambda y: ROOT_CHORD + (TIP_CHORD - ROOT_CHORD) * y / SEMISPAN
    ys = np.linspace(0, SEMISPAN, ns + 1)
    bound_a, bound_b, control, load = [], [], [], []
    for j in range(ns):
        y0, y1 = ys[j], ys[j + 1]
        ym = 0.5 * (y0 + y1)
        for i in range(nc):
            xa = lead(y0) + chord(y0) * (i + 0.25) / nc
            xb = lead(y1) + chord(y1) * (i + 0.25) / nc
            bound_a.append([xa / beta, y0, 0.0])
            bound_b.append([xb / beta, y1, 0.0])
            control.append([(lead(ym) + chord(ym) * (i + 0.75) / nc) / beta, ym, 0.0])
            load.append([0.5 * (xa + xb), ym, 0.0])
    bound_a, bound_b, control, load = map(np.array, (bound_a, bound_b, control, load))
    mirror = np.array([1.0, -1.0, 1.0])
    n = len(control)
    influence = np.zeros((n, n))
    for k in range(n):
        # the panel and its image across y = 0 (image bound vortex runs the other way)
        influence[:, k] = horseshoe_w(control, bound_a[k], bound_b[k]) + \
            horseshoe_w(control, bound_b[k] * mirror, bound_a[k] * mirror)
    physical_control = control * np.array([beta, 1.0, 1.0])
    return {"control": physical_control, "load": load, "span": bound_b[:, 1] - bound_a[:, 1],
            "influence": influence, "beta": beta}


def solve(mach, nc, ns):
    lat = lattice(mach, nc, ns)
    alpha = 1.0  # linear: per radian of the stretched wing's incidence
    gamma = np.linalg.solve(lat["influence"], -alpha * np.ones(len(lat["span"])))
    span = lat["span"]
    lift = float(np.sum(gamma * span))  # Kutta-Joukowski, rho = U = 1
    area_stretched = 0.5 * (ROOT_CHORD + TIP_CHORD) * SEMISPAN / lat["beta"]
    cl_alpha_inc = 2 * lift / area_stretched / alpha
    x_cp = float(np.sum(gamma * span * lat["load"][:, 0])) / lift
    return cl_alpha_inc / lat["beta"], x_cp


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, default=0.499)
    p.add_argument("--chordwise", type=int, default=20)
    p.add_argument("--spanwise", type=int, default=60)
    args = p.parse_args()
    cl_alpha, x_cp = solve(args.mach, args.chordwise, args.spanwise)
    print(f"vortex lattice {args.chordwise} x {args.spanwise}, M {args.mach}: CL_alpha {cl_alpha:.4f} /rad "
          f"({cl_alpha * math.pi / 180:.5f} per degree), centre of pressure x {x_cp:.4f} m aft of the root "
          f"leading edge (CM/CL about it: {-x_cp / B_S:.4f} root semichords)")


if __name__ == "__main__":
    main()
