#!/usr/bin/python3
"""The flutter search's start for the AGARD 445.6 wing: linear unsteady (doublet-lattice)
aerodynamics on the structure's wind-off modes, solved by the p-k method, in seconds.

    doublet_estimate.py --mach 0.499 --modes MODES.csv [--speed U] [--boxes 8x24]

Why not the quasi-steady lattice (quasi_steady.py) any more: bending-torsion flutter is set by the
lag of the circulation behind the motion (Theodorsen's C(k)), which quasi-steady loads leave out
(at M 0.499 they put the start 10 % low and cost the main job a search round). The doublet
lattice (tether_flutter.doublet_lattice: Albano & Rodden 1969, Landahl's kernel) carries that lag
and the compressibility of subsonic linear flow; it knows nothing of shocks, so into the
transonic dip its estimate is high, and above M 1 it does not apply.

Generalized aerodynamic forces: F = q Q(omega) eta, Q = Phi_L' diag(area) D(omega)^-1
(Phi_x + i omega / U Phi_R), Phi_x the modes' streamwise slopes and Phi_R their deflections at
the receiving points, Phi_L at the load points (doublet-line centres), q = rho U^2 / 2. p-k
(Hassig, J. Aircraft 8(11), 1971): per mode, M p^2 + K - q (Re Q + Im Q p / omega) = 0 with Q at
omega = Im p, iterated; at the experiment's speed for the Mach number the density rises until a
mode's Re p turns positive (bisected). The speed index follows from the density (experiment.py).
"""
import argparse
import csv
import math
import time

import numpy as np
from scipy.interpolate import CubicSpline

import experiment
from make_mesh import ROOT_CHORD, SEMISPAN, TIP_CHORD, TIP_LE
from quasi_steady import read_mode_table, shapes_at, vstar_of
from tether_flutter import doublet_lattice

# reduced frequencies (omega b_s / U) where the forces are computed; splines in between
REDUCED_FREQUENCIES = (0.0, 0.08, 0.16, 0.25, 0.35, 0.5, 0.7, 1.0, 1.4)
# the lattice of the search's estimate, chosen by convergence (README): V* 0.4257 / 0.4327 /
# 0.4356 / 0.4386 with 4x12 / 6x18 / 8x24 / 10x30 boxes at M 0.499 (14 s for 8x24)
CHORDWISE, SPANWISE = 8, 24


def boxes(chordwise, spanwise):
    """The planform's boxes: doublet-line ends a, b (quarter chord), receiving points (three
    quarters, mid-span), load points (the line's centre), streamwise chords and areas."""
    lead = lambda y: TIP_LE * y / SEMISPAN
    chord = lambda y: ROOT_CHORD + (TIP_CHORD - ROOT_CHORD) * y / SEMISPAN
    ys = np.linspace(0, SEMISPAN, spanwise + 1)
    a, b, receive, load, chords, areas = [], [], [], [], [], []
    for j in range(spanwise):
        y0, y1 = ys[j], ys[j + 1]
        ym = 0.5 * (y0 + y1)
        for i in range(chordwise):
            a.append([lead(y0) + chord(y0) * (i + 0.25) / chordwise, y0])
            b.append([lead(y1) + chord(y1) * (i + 0.25) / chordwise, y1])
            receive.append([lead(ym) + chord(ym) * (i + 0.75) / chordwise, ym])
            load.append([0.5 * (a[-1][0] + b[-1][0]), ym])
            chords.append(chord(ym) / chordwise)
            areas.append(chords[-1] * (y1 - y0))
    return {k: np.array(v) for k, v in
            zip(("a", "b", "receive", "load", "chord", "area"), (a, b, receive, load, chords, areas))}


def aerodynamic_forces(mach, speed, points, dz, chordwise=CHORDWISE, spanwise=SPANWISE):
    """(omega grid rad/s, Q at each: complex modes x modes) of the wing in the modes dz given at
    the structure's points (a mode table's)."""
    lattice = boxes(chordwise, spanwise)
    pad = lambda p: np.column_stack([p, np.zeros(len(p))])
    receive, load = pad(lattice["receive"]), pad(lattice["load"])
    h = 1e-3  # m: the slope of the piecewise-linear deflection, by central difference
    slope = (shapes_at(points, dz, receive + [h, 0, 0]) - shapes_at(points, dz, receive - [h, 0, 0])) / (2 * h)
    phi_r, phi_l = shapes_at(points, dz, receive), shapes_at(points, dz, load)
    steady = doublet_lattice.steady_influence(lattice["receive"], lattice["a"], lattice["b"], lattice["chord"],
                                              mach)
    omegas = np.array(REDUCED_FREQUENCIES) * speed / experiment.SEMICHORD
    forces = []
    for omega in omegas:
        d = doublet_lattice.influence(lattice["receive"], lattice["a"], lattice["b"], lattice["chord"], omega,
                                      speed, mach, steady=steady)
        pressure = np.linalg.solve(d, slope + 1j * omega / speed * phi_r)
        forces.append((phi_l.T * lattice["area"]) @ pressure)
    return omegas, np.array(forces)


class PkSolver:
    """p-k roots of the wing at one speed for any density, Q splined over the frequency grid."""

    def __init__(self, omegas, forces, frequencies_hz, masses, speed):
        self.spline = CubicSpline(omegas, forces, axis=0)
        self.omega_wind_off = 2 * math.pi * np.asarray(frequencies_hz)
        self.mass = np.diag(masses)
        self.mass_inverse = np.diag(1.0 / np.asarray(masses))
        self.stiffness = np.diag(masses * self.omega_wind_off ** 2)
        self.speed = speed

    def root(self, density, previous):
        """p (rad/s) of the branch whose root was `previous` (complex, at a nearby density), by the
        p-k iteration; each iterate picks the eigenvalue nearest `previous` in the complex plane,
        not in frequency alone: where two branches coalesce their frequencies nearly agree and
        their damping tells them apart."""
        q = 0.5 * density * self.speed ** 2
        n, m_inv = len(self.mass), self.mass_inverse
        omega = previous.imag
        for _ in range(100):
            force = self.spline(omega)
            state = np.block([[np.zeros((n, n)), np.eye(n)],
                              [-m_inv @ (self.stiffness - q * force.real), m_inv @ (q * force.imag / omega)]])
            roots = [r for r in np.linalg.eigvals(state) if r.imag > 1e-6]
            p = min(roots, key=lambda r: abs(r - previous))
            if abs(p.imag - omega) < 1e-7 * omega:
                return p
            omega = p.imag
        return p

    def roots(self, density, previous):
        return [self.root(density, p) for p in previous]


def estimate(mach, modes_file, velocity=None, chordwise=CHORDWISE, spanwise=SPANWISE, densities=None):
    """{'vstar', 'frequency_hz', 'density', 'mode', 'branches'}: the first p-k root to cross zero
    damping as the density rises at the speed of --mach; None if none does up to 20 kg/m^3.
    'branches': per density of the scan, each branch's (V*, frequency Hz, damping ratio)."""
    velocity = velocity or experiment.speed(mach)[0]
    points, frequencies, masses, dz = read_mode_table(modes_file)
    omegas, forces = aerodynamic_forces(mach, velocity, points, dz, chordwise, spanwise)
    solver = PkSolver(omegas, forces, frequencies, masses, velocity)
    # steps of 1 % in V* (2 % in density): fine enough to follow the branches through coalescence
    densities = densities if densities is not None else np.geomspace(0.01, 20.0, 390)
    guesses = [1j * w for w in solver.omega_wind_off]
    previous, branches = None, []
    for rho in densities:
        roots = solver.roots(rho, guesses)
        branches.append([(vstar_of(rho, velocity), r.imag / (2 * math.pi), -r.real / abs(r)) for r in roots])
        unstable = [m for m, r in enumerate(roots) if r.real > 0]
        if unstable and previous is not None:
            mode = unstable[0]
            lo, hi, start = previous[0], rho, previous[1][mode]
            for _ in range(50):
                mid = math.sqrt(lo * hi)
                p = solver.root(mid, start)
                if p.real > 0:
                    hi = mid
                else:
                    lo, start = mid, p
            p = solver.root(hi, start)
            return {"vstar": vstar_of(hi, velocity), "frequency_hz": p.imag / (2 * math.pi), "density": hi,
                    "mode": mode + 1, "branches": branches}
        previous = (rho, roots)
        guesses = roots
    return None


def branch_frequency(result, vstar):
    """The crossing branch's frequency (Hz) at V* (the scan's nearest density)."""
    mode = result["mode"] - 1
    nearest = min(result["branches"], key=lambda row: abs(row[mode][0] - vstar))
    return nearest[mode][1]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, nargs="+", required=True)
    p.add_argument("--modes", required=True, help="a Tether mode table (structure-plate analysis = modes)")
    p.add_argument("--speed", type=float, help="m/s (default: the experiment's at --mach)")
    p.add_argument("--boxes", nargs="+", default=[f"{CHORDWISE}x{SPANWISE}"],
                   help="chordwise x spanwise boxes; several: a convergence study")
    p.add_argument("--csv", help="write the table there")
    args = p.parse_args()
    rows = []
    for mach in args.mach:
        if mach >= 1:
            p.error("the doublet lattice is for subsonic flow (M < 1)")
        for boxes_text in args.boxes:
            nc, ns = (int(v) for v in boxes_text.split("x"))
            started = time.time()
            result = estimate(mach, args.modes, args.speed, nc, ns)
            if result is None:
                print(f"doublet lattice {boxes_text}, M {mach}: no flutter for densities up to 20 kg/m^3")
                continue
            rows.append({"mach": mach, "boxes": boxes_text, "vstar": round(result["vstar"], 5),
                         "frequency_hz": round(result["frequency_hz"], 3), "branch": result["mode"],
                         "density": round(result["density"], 5), "seconds": round(time.time() - started, 1)})
            print(f"doublet lattice {boxes_text}, p-k, M {mach}: flutter V* {result['vstar']:.4f} at "
                  f"{result['frequency_hz']:.2f} Hz, mode {result['mode']} branch (rho {result['density']:.4g} "
                  f"kg/m^3), {rows[-1]['seconds']} s", flush=True)
    if args.csv and rows:
        with open(args.csv, "w", newline="") as f:
            f.write(f"# doublet_estimate.py --mach {' '.join(map(str, args.mach))} --boxes {' '.join(args.boxes)}\n")
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
