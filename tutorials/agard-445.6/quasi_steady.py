#!/usr/bin/python3
"""A cheap first estimate of the AGARD 445.6 flutter point: quasi-steady vortex-lattice
aerodynamics on the structure's wind-off modes, in seconds. The flutter search starts from it
(agard_flutter.py), so it needs no prior knowledge of the answer; it is not a result.

    quasi_steady.py --mach 0.499 --modes MODES.csv   (a Tether mode table: structure-plate's)

The lattice (vortex_lattice.py: horseshoes on the panels' quarter-chord lines, control points at
three quarters, the image wing across the root, Prandtl-Glauert-Goethert for compressibility)
imposes at each control point the normal velocity of the moving surface z(x, y, t) = Phi q(t):
w = U dz/dx + dz/dt. The circulations give each panel's lift rho U Gamma dy (Kutta-Joukowski),
its work on the modes at the bound vortex's midpoint the generalized forces
    Q = rho U^2 A_K q + rho U A_C dq/dt,  A_K = Phi_L' dy G^-1 D,  A_C = Phi_L' dy G^-1 Phi_C
(G the influence matrix, D the modes' slopes and Phi_C their deflections at the control points,
Phi_L at the load points). Quasi-steady: the wake's lag is neglected (Theodorsen's C(k) = 1) and
the three-quarter-chord rule carries the pitch-rate damping. With the structure's modal mass and
stiffness, M q'' - rho U A_C q' + (K - rho U^2 A_K) q = 0; at the experiment's speed for the
Mach number the density rises until an oscillatory root's real part turns positive (bisected).
The speed index follows from the density as in experiment.py.
"""
import argparse
import math

import numpy as np
from scipy.interpolate import LinearNDInterpolator, NearestNDInterpolator

import experiment
from vortex_lattice import lattice


def read_mode_table(path):
    """(points n x 3, frequencies Hz, generalized masses, dz n x modes) of a Tether mode table."""
    with open(path) as f:
        lines = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    header = {}
    k = 0
    while not lines[k].startswith("x,"):
        name, *values = lines[k].split(",")
        header[name] = values
        k += 1
    columns = lines[k].split(",")
    count = int(header["points"][0])
    rows = np.array([[float(v) for v in line.split(",")] for line in lines[k + 1:k + 1 + count]])
    modes = int(header["modes"][0])
    dz = np.column_stack([rows[:, columns.index(f"dz{m + 1}")] for m in range(modes)])
    return (rows[:, :3], np.array([float(v) for v in header["frequency_hz"]]),
            np.array([float(v) for v in header["generalized_mass_kg"]]), dz)


def shapes_at(points, dz, where):
    """The modes' deflections at `where` (x, y): linear over the structure's points, nearest
    outside their hull (the lattice's outermost points may lie a hair outside)."""
    linear = LinearNDInterpolator(points[:, :2], dz)
    nearest = NearestNDInterpolator(points[:, :2], dz)
    out = linear(where[:, :2])
    missing = np.isnan(out[:, 0])
    out[missing] = nearest(where[missing, :2])
    return out


def aerodynamic_matrices(mach, points, dz, chordwise=20, spanwise=60):
    # 20 x 60 panels: V* 0.3744 / 0.3886 / 0.3935 with 5 x 15 / 10 x 30 / 20 x 60 at M 0.499
    lat = lattice(mach, chordwise, spanwise)
    control, load = lat["control"], lat["load"]
    h = 1e-3  # m: the slope of the piecewise-linear deflection, by central difference
    slope = (shapes_at(points, dz, control + [h, 0, 0]) - shapes_at(points, dz, control - [h, 0, 0])) / (2 * h)
    phi_c, phi_l = shapes_at(points, dz, control), shapes_at(points, dz, load)
    solve = np.linalg.solve(lat["influence"], np.column_stack([slope, phi_c]))
    n = dz.shape[1]
    weighted = phi_l.T * lat["span"]
    return weighted @ solve[:, :n], weighted @ solve[:, n:]


def max_growth(density, velocity, mass, stiffness, a_k, a_c):
    """(largest real part of an oscillatory root, its frequency Hz) at this density."""
    n = len(mass)
    m_inv = np.diag(1.0 / mass)
    state = np.block([[np.zeros((n, n)), np.eye(n)],
                      [m_inv @ (density * velocity ** 2 * a_k - stiffness), m_inv @ (density * velocity * a_c)]])
    roots = [r for r in np.linalg.eigvals(state) if r.imag > 1e-6]
    worst = max(roots, key=lambda r: r.real)
    return worst.real, worst.imag / (2 * math.pi)


def vstar_of(density, velocity):
    return velocity / (experiment.SEMICHORD * experiment.OMEGA_ALPHA) * math.sqrt(
        density * experiment.CONE_VOLUME / experiment.MASS)


def estimate(mach, modes_file, velocity=None):
    """{'vstar', 'frequency_hz', 'density'} of the first oscillatory instability, or None."""
    velocity = velocity or experiment.speed(mach)[0]
    points, frequencies, masses, dz = read_mode_table(modes_file)
    a_k, a_c = aerodynamic_matrices(mach, points, dz)
    stiffness = np.diag(masses * (2 * math.pi * frequencies) ** 2)
    densities = np.geomspace(1e-3, 20.0, 200)
    previous = None
    for rho in densities:
        growth, _ = max_growth(rho, velocity, masses, stiffness, a_k, a_c)
        if growth > 0 and previous is not None:
            lo, hi = previous, rho
            for _ in range(60):
                mid = math.sqrt(lo * hi)
                if max_growth(mid, velocity, masses, stiffness, a_k, a_c)[0] > 0:
                    hi = mid
                else:
                    lo = mid
            frequency = max_growth(hi, velocity, masses, stiffness, a_k, a_c)[1]
            return {"vstar": vstar_of(hi, velocity), "frequency_hz": frequency, "density": hi}
        previous = rho
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, required=True)
    p.add_argument("--modes", required=True, help="a Tether mode table (structure-plate analysis = modes)")
    p.add_argument("--speed", type=float, help="m/s (default: the experiment's at --mach)")
    args = p.parse_args()
    result = estimate(args.mach, args.modes, args.speed)
    if result is None:
        raise SystemExit("quasi-steady: no flutter for densities up to 20 kg/m^3")
    print(f"quasi-steady vortex lattice, M {args.mach}: flutter V* {result['vstar']:.4f} at "
          f"{result['frequency_hz']:.2f} Hz (rho {result['density']:.4g} kg/m^3)")


if __name__ == "__main__":
    main()
