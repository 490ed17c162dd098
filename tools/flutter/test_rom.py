#!/usr/bin/python3
"""Checks of the reduced-order flutter analysis (rom_identify, rom_flutter) on systems of known answer.

1. identification: a random stable discrete system (order 6, two inputs, two outputs, a direct
   term) is recovered from its forced responses: the same GAF at every frequency, the same poles;
2. the structure alone: the coupled step at zero density has the structure's own roots exactly;
3. the typical section of Hodges & Pierce (2002, sec. 5.6) in incompressible flow: its forces from
   Theodorsen's theory with R. T. Jones' two lags, stepped in time as a flow solver would (BDF2
   derivatives of the motion), are identified from two forced-motion records and the ROM's flutter
   point is held against tether_flutter.theodorsen's exact roots of the same theory (p method); the
   p-k iteration on the ROM's GAF has the same flutter point (it is exact at zero damping); the
   ARX order is 8 because the stepped forces need it (a common denominator of degree 4 times the
   3-step acceleration stencil: input lags up to 7);
4. a quasi-steady coupling against the continuous system's own eigenvalues (no time step);
5. the command line, `tether-flutter rom`, on forced-motion files written as structure-modal
   writes them (two modes, one noise record each, a lagged circulatory part): the flutter point of
   the true model, the files' errors named.
Exits non-zero on a failed check.
"""
import math
import sys

import numpy as np

from tether_flutter import rom_flutter, rom_identify, theodorsen

failures = []


def check(name, ok, detail):
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {detail}")
    if not ok:
        failures.append(name)


def smooth_noise(rng, n, width=5):
    kernel = np.ones(width) / width
    return np.convolve(rng.standard_normal(n + width), kernel, mode="valid")[:n]


def random_system(rng, order, inputs, outputs):
    poles = 0.95 * np.exp(1j * rng.uniform(0.05, 1.0, order // 2))
    A = np.zeros((order, order))
    for k, p in enumerate(poles):  # real 2x2 blocks of the complex pairs
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[p.real, p.imag], [-p.imag, p.real]]
    T = rng.standard_normal((order, order))
    A = T @ A @ np.linalg.inv(T)
    return rom_identify.AeroModel(A, rng.standard_normal((order, inputs)), rng.standard_normal((outputs, order)),
                                  rng.standard_normal((outputs, inputs)), dt=0.01, density=1.0)


def check_identification():
    rng = np.random.default_rng(7)
    truth = random_system(rng, 6, 2, 2)
    records = []
    for j in range(2):  # one input per record
        u = np.zeros((600, 2))
        u[:, j] = smooth_noise(rng, 600)
        records.append((u, truth.simulate(u)))
    model = rom_identify.identify(records, dt=0.01, density=1.0, arx_order=5, tolerance=1e-8)
    worst = max(np.abs(model.gaf(f) - truth.gaf(f)).max() / np.abs(truth.gaf(f)).max()
                for f in np.linspace(0.0, 49.0, 50))
    poles = np.sort_complex(np.linalg.eigvals(model.A))
    true_poles = np.sort_complex(np.linalg.eigvals(truth.A))
    check("identification order", model.order == 6, f"ERA order {model.order} (6)")
    if model.order == 6:
        check("identification poles", np.allclose(poles, true_poles, atol=1e-7),
              f"largest pole error {np.abs(poles - true_poles).max():.1e}")
    check("identification GAF", worst < 1e-6, f"largest relative GAF error {worst:.1e}, simulation error "
          f"{model.fit_error:.1e}")


def check_structure_alone():
    structure = rom_flutter.Structure.modal([9.6, 37.7], damping=[0.01, 0.02])
    quiet = rom_identify.AeroModel(np.zeros((1, 1)), np.zeros((1, 2)), np.zeros((2, 1)), np.zeros((2, 2)),
                                   dt=0.002, density=1.0)
    found = sorted(rom_flutter.roots(quiet, structure, 1.0), key=lambda r: r[0].imag)
    frequencies = [r[0].imag / (2 * math.pi * math.sqrt(1 - z * z)) for r, z in zip(found, (0.01, 0.02))]
    zetas = [-r[0].real / abs(r[0]) for r in found]
    check("structure alone", np.allclose(frequencies, [9.6, 37.7], rtol=1e-10) and
          np.allclose(zetas, [0.01, 0.02], rtol=1e-9), f"f {frequencies}, zeta {zetas}")
    # three-level Newmark (beta 1/3), undamped: z = exp(i theta) with cos theta = (6 - w^2)/(6 + 2 w^2),
    # w = omega dt — the period it lengthens (92.5 Hz at dt 2 ms runs at 80.1 Hz)
    newmark = rom_flutter.Structure.modal([9.6, 92.49], integrator="newmark3")
    found = rom_flutter.structural_roots(quiet, newmark)
    w = 2 * math.pi * np.array([9.6, 92.49]) * 0.002
    expected = np.arccos((6 - w ** 2) / (6 + 2 * w ** 2)) / (2 * math.pi * 0.002)
    got = np.array([r[0].imag / (2 * math.pi) for r in found])
    check("structure alone, three-level Newmark", np.allclose(got, expected, rtol=1e-10) and
          all(abs(r[0].real) < 1e-9 * abs(r[0]) for r in found), f"f {got} Hz, the scheme's {expected} Hz")


class TheodorsenSection:
    """Forces [-L, M_alpha] per unit span on a section moving in h (down) and alpha (nose up),
    Theodorsen's theory with Jones' lags (BAH eqs. 5-308/309), time-stepped with BDF2 derivatives
    and BDF2 lag states, at density `density`."""

    def __init__(self, b, a, speed, density, dt):
        self.b, self.a, self.U, self.rho, self.dt = b, a, speed, density, dt

    def simulate(self, u):
        b, a, U, rho, dt = self.b, self.a, self.U, self.rho, self.dt
        n = len(u)
        padded = np.vstack([np.zeros((3, 2)), u])
        d1 = lambda k: (3 * padded[k] - 4 * padded[k - 1] + padded[k - 2]) / (2 * dt)
        d2 = lambda k: (2 * padded[k] - 5 * padded[k - 1] + 4 * padded[k - 2] - padded[k - 3]) / dt ** 2
        lags = [[0.0, 0.0, 0.0] for _ in theodorsen.JONES_LAGS]  # z_{k}, z_{k-1}, z_{k-2}
        out = np.zeros((n, 2))
        for k in range(3, n + 3):
            (h, alpha), (hd, ad), (hdd, add) = padded[k], d1(k), d2(k)
            w = hd + U * alpha + b * (0.5 - a) * ad  # 3/4-chord downwash
            cw = (1 - sum(c for c, _ in theodorsen.JONES_LAGS)) * w
            for state, (weight, beta) in zip(lags, theodorsen.JONES_LAGS):
                rate = U / b * beta  # z' = rate (w - z), BDF2
                z = (4 * state[0] - state[1] + 2 * dt * rate * w) / (3 + 2 * dt * rate)
                state[:] = [z, state[0], state[1]]
                cw += weight * z
            lift = math.pi * rho * b * b * (hdd + U * ad - b * a * add) + 2 * math.pi * rho * U * b * cw
            moment = (math.pi * rho * b * b * (b * a * hdd - U * b * (0.5 - a) * ad - b * b * (0.125 + a * a) * add)
                      + 2 * math.pi * rho * U * b * b * (a + 0.5) * cw)
            out[k - 3] = [-lift, moment]
        return out


def first_zero(damping):
    """The lowest V* above 0.2 where damping(v)[0] (the least damping) changes sign, by a scan in
    steps of 0.01 and bisection to 1e-9: {vstar, frequency_ratio_to_alpha}."""
    low = high = 0.2
    while damping(high)[0] > 0:
        low, high = high, high + 0.01
    while high - low > 1e-9:
        middle = 0.5 * (low + high)
        low, high = (middle, high) if damping(middle)[0] > 0 else (low, middle)
    return {"vstar": 0.5 * (low + high), "frequency_ratio_to_alpha": damping(0.5 * (low + high))[1]}


def fixed_speed_flutter(reduced_speed, **section):
    """Theodorsen-Jones flutter at fixed U / (b omega_alpha), the density (mu) varying with V*:
    mu = (reduced_speed / V*)^2, as in a density sweep."""
    return first_zero(lambda v: theodorsen.least_damping(v, mass_ratio=(reduced_speed / v) ** 2, **section))


def fixed_mass_ratio_flutter(mass_ratio, **section):
    """Theodorsen-Jones flutter at fixed mu (V* by omega_alpha)."""
    return first_zero(lambda v: theodorsen.least_damping(v, mass_ratio=mass_ratio, **section))


def check_typical_section():
    mu, a, x_alpha, r2, ratio = 20.0, -0.2, 0.1, 6 / 25, 0.4  # Hodges & Pierce sec. 5.6
    b, omega_alpha, speed, rho_ref, dt = 0.5, 40.0, 50.0, 1.0, 0.0005
    mass = mu * math.pi * 1.225 * b * b  # mu = 20 at sea-level density
    S, I = mass * x_alpha * b, mass * r2 * b * b
    structure = rom_flutter.Structure([[mass, S], [S, I]], np.diag([mass * (ratio * omega_alpha) ** 2,
                                                                     I * omega_alpha ** 2]))
    vstar_ref = speed / (b * omega_alpha * math.sqrt(mass / (math.pi * rho_ref * b * b)))
    flow = TheodorsenSection(b, a, speed, rho_ref, dt)
    rng = np.random.default_rng(3)
    records = []
    for j, scale in enumerate((0.01 * b, 0.01)):  # h, alpha: one per record
        u = np.zeros((3000, 2))
        u[:, j] = scale * smooth_noise(rng, 3000, width=20)
        records.append((u, flow.simulate(u)))
    model = rom_identify.identify(records, dt=dt, density=rho_ref, arx_order=8, tolerance=1e-9)
    exact = fixed_speed_flutter(speed / (b * omega_alpha), a=a, x_alpha=x_alpha, r_alpha2=r2, frequency_ratio=ratio)
    rom = rom_flutter.flutter_point(model, structure, vstar_ref, vmax=1.0)
    check("section ROM order and fit", model.fit_error < 1e-5, f"order {model.order}, simulation error "
          f"{model.fit_error:.1e}")
    if rom is None:
        check("section flutter", False, "no crossing below V* 1")
        return
    frequency = rom["frequency"] * 2 * math.pi / omega_alpha
    error = rom["vstar"] / exact["vstar"] - 1
    check("section flutter V*", abs(error) < 2e-3 and abs(frequency / exact["frequency_ratio_to_alpha"] - 1) < 2e-3,
          f"ROM V* {rom['vstar']:.5f} at {frequency:.4f} w_a, Theodorsen-Jones {exact['vstar']:.5f} at "
          f"{exact['frequency_ratio_to_alpha']:.4f} w_a ({100 * error:+.3f} %), {rom['branch']}")
    # the same model with V* set by the stiffness at the records' mu (Isogai's way): the mass is
    # mu = 20 at 1.225 kg/m^3, the records' density is 1
    section = dict(a=a, x_alpha=x_alpha, r_alpha2=r2, frequency_ratio=ratio)
    fixed = fixed_mass_ratio_flutter(mass / (math.pi * rho_ref * b * b), **section)
    stiff = rom_flutter.flutter_point(model, structure, vstar_ref, vmax=2.0, by="stiffness")
    if stiff is None:
        check("section flutter, V* by stiffness", False, "no crossing below V* 2")
    else:
        # frequencies in the frame of the records' structure (the speed following V*)
        error_fixed = stiff["vstar"] / fixed["vstar"] - 1
        ratio_fixed = stiff["frequency"] * 2 * math.pi / omega_alpha
        check("section flutter V*, V* by stiffness at fixed mu",
              abs(error_fixed) < 2e-3 and abs(ratio_fixed / fixed["frequency_ratio_to_alpha"] - 1) < 2e-3,
              f"ROM V* {stiff['vstar']:.5f} at {ratio_fixed:.4f} w_a, Theodorsen-Jones {fixed['vstar']:.5f} at "
              f"{fixed['frequency_ratio_to_alpha']:.4f} w_a ({100 * error_fixed:+.3f} %); the density sweep's "
              f"{rom['vstar']:.5f} differs (mu varies there)")
        # the command line at the library's tolerance (the default 1e-6 keeps order 7 of 8 here)
        check_section_command_line(records, structure, dt, rho_ref, vstar_ref, stiff)
    pk = rom_flutter.p_k(model, structure, vstar_ref, rom["vstar"])
    least = min(pk, key=lambda m: m["zeta"])
    check("section p-k at the ROM's flutter point", abs(least["zeta"]) < 2e-4 and
          abs(least["frequency"] / rom["frequency"] - 1) < 1e-3,
          f"p-k zeta {least['zeta']:+.2e} at {least['frequency']:.4f} Hz (state space {rom['frequency']:.4f} Hz)")


def check_section_command_line(records, structure, dt, density, vstar_ref, expected):
    """The typical section's record format (full matrices, q = h, alpha) through `tether-flutter rom
    --vstar-by stiffness --era-tolerance 1e-9`: the same flutter point as the library call."""
    import json
    import os
    import subprocess
    import tempfile
    with tempfile.TemporaryDirectory() as folder:
        paths = []
        for j, (u, y) in enumerate(records):
            paths.append(os.path.join(folder, f"section{j}.csv"))
            with open(paths[-1], "w") as f:
                for name, matrix in (("mass_matrix", structure.M), ("stiffness_matrix", structure.K),
                                     ("damping_matrix", structure.C)):
                    f.write(f"# {name}: " + " ".join(repr(float(x)) for x in matrix.ravel()) + "\n")
                f.write("time,qh,qalpha,Qh,Qalpha\n")
                rows = np.vstack([np.zeros((1, 4)), np.hstack([u, y])])  # a row at rest first
                for k, row in enumerate(rows):
                    f.write(f"{k * dt!r}," + ",".join(repr(float(x)) for x in row) + "\n")
        tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tether-flutter")
        out = subprocess.run([tool, "rom", *paths, "--density", repr(density), "--vstar", repr(vstar_ref),
                              "--vstar-by", "stiffness", "--vmax", "2", "--era-tolerance", "1e-9",
                              "--out", os.path.join(folder, "rom")],
                             capture_output=True, text=True, timeout=300)
        found = json.loads(out.stdout)["flutter"] if out.returncode == 0 else None
        check("section record format and --vstar-by stiffness", found is not None and
              abs(found["vstar"] / expected["vstar"] - 1) < 1e-4,
              f"V* {found and found['vstar']:.5f} (library {expected['vstar']:.5f}); {out.stderr.strip()[-200:]}")
        table = open(os.path.join(folder, "rom", "vg-vf.csv")).readline() if found else ""
        check("section table has the stiffness' scale", "stiffness_scale" in table, table.strip())


def check_quasi_steady():
    # q'' + C q' + K q = s D q, D = d [[0, 1], [-1, 0]]: undamped, the frequencies coalesce where
    # s d = (w2^2 - w1^2) / 2; with a little structural damping the onset is found here from the
    # continuous system's eigenvalues directly (no time step), to hold the discrete coupling against
    f1, f2, d, dt = 2.0, 3.0, 100.0, 1e-4
    w1, w2 = 2 * math.pi * f1, 2 * math.pi * f2
    structure = rom_flutter.Structure.modal([f1, f2], damping=[1e-3, 1e-3])
    D = d * np.array([[0.0, 1.0], [-1.0, 0.0]])
    model = rom_identify.AeroModel(np.zeros((1, 1)), np.zeros((1, 2)), np.zeros((2, 1)), D, dt=dt, density=1.0)

    def continuous_damping(vstar):
        A = np.block([[np.zeros((2, 2)), np.eye(2)], [-(structure.K - vstar ** 2 * D), -structure.C]])
        lam = np.linalg.eigvals(A)
        return min(-l.real / abs(l) for l in lam if l.imag > 0)

    low, high = 0.5, 1.5
    while high - low > 1e-10:
        middle = 0.5 * (low + high)
        low, high = (middle, high) if continuous_damping(middle) > 0 else (low, middle)
    undamped = math.sqrt((w2 ** 2 - w1 ** 2) / (2 * d))  # reference_vstar 1: s = V*^2
    found = rom_flutter.flutter_point(model, structure, 1.0, vmax=1.5)
    ok = found is not None and abs(found["vstar"] / low - 1) < 1e-4
    check("quasi-steady coupling", ok, f"V* {found and found['vstar']:.6f}, continuous {low:.6f} "
          f"(undamped coalescence {undamped:.6f})")


def write_forced_motion(path, time, q, Q, frequencies):
    with open(path, "w") as f:
        f.write("# frequencies_hz: " + " ".join(map(str, frequencies)) + "\n# generalized_masses: 1 1\n"
                "# damping_ratios: 0.002 0.002\ntime,q1,q2,Q1,Q2\n")
        for t, a, b in zip(time, q, Q):
            f.write(f"{t:.9g}," + ",".join(f"{x:.12e}" for x in list(a) + list(b)) + "\n")


def check_command_line():
    import json
    import os
    import subprocess
    import tempfile
    frequencies, dt, steady = [2.0, 3.0], 0.002, np.array([5.0, -3.0])
    w1, w2 = 2 * math.pi * frequencies[0], 2 * math.pi * frequencies[1]
    d = (w2 ** 2 - w1 ** 2) / 2  # coalescence near V* 1 (reference V* 1)
    lag = math.exp(-dt * 20.0)
    truth = rom_identify.AeroModel([[lag]], [[0.0, (1 - lag)]], [[0.3 * d], [0.0]],
                                   d * np.array([[0.0, 1.0], [-1.0, 0.0]]) + np.diag([-0.02 * d, -0.02 * d]),
                                   dt=dt, density=0.5)
    structure = rom_flutter.Structure.modal(frequencies, damping=[0.002, 0.002])
    expected = rom_flutter.flutter_point(truth, structure, 1.0, vmax=3.0)
    rng = np.random.default_rng(11)
    with tempfile.TemporaryDirectory() as folder:
        paths = []
        for j in range(2):
            time = np.arange(1500) * dt
            q = np.zeros((1500, 2))
            q[5:, j] = 0.01 * smooth_noise(rng, 1495, width=10)
            Q = truth.simulate(q) + steady  # the steady loads ride along
            paths.append(os.path.join(folder, f"mode{j + 1}.csv"))
            write_forced_motion(paths[-1], time, q, Q, frequencies)
        tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tether-flutter")
        out = subprocess.run([tool, "rom", *paths, "--density", "0.5", "--vstar", "1.0", "--vmax", "3",
                              "--arx-order", "4", "--out", os.path.join(folder, "rom")],
                             capture_output=True, text=True, timeout=300)
        found = json.loads(out.stdout)["flutter"] if out.returncode == 0 else None
        check("command line flutter point", found is not None and expected is not None and
              abs(found["vstar"] / expected["vstar"] - 1) < 1e-4,
              f"V* {found and found['vstar']:.5f} (true model {expected and expected['vstar']:.5f}); {out.stderr.strip()[-200:]}")
        check("command line outputs", all(os.path.exists(os.path.join(folder, "rom", n))
                                          for n in ("rom.json", "vg-vf.csv", "vg-vf.png")), "rom.json, vg-vf.csv, vg-vf.png")
        with open(paths[0], "w") as f:
            f.write("time,q1,Q1\n0,0,1\n")
        bad = subprocess.run([tool, "rom", paths[0], "--density", "1", "--vstar", "1", "--out", folder],
                             capture_output=True, text=True, timeout=60)
        check("command line names the bad file", bad.returncode != 0 and paths[0] in bad.stderr, bad.stderr.strip())


def main():
    check_identification()
    check_structure_alone()
    check_quasi_steady()
    check_typical_section()
    check_command_line()
    if failures:
        sys.exit("failed: " + ", ".join(failures))
    print("rom: all checks passed")


if __name__ == "__main__":
    main()
