"""Linear flutter of a two-degree-of-freedom typical section in subsonic compressible flow.

The reference for the Mach numbers where Theodorsen's incompressible loads (theodorsen.py) no
longer apply but the flow is still subcritical (for the NACA 64A010 at zero incidence, up to
about M 0.75): Possio's integral equation (C. Possio, 1938; the form of Bisplinghoff, Ashley &
Halfman, "Aeroelasticity", 1955, §5-7) for a flat plate oscillating in a linearised compressible
stream, solved by collocation, and the flutter determinant solved by the k method.

The kernel is derived here from the acceleration potential, not copied from a closed form.
Lengths are in semichords b, the time factor is exp(i omega t), k = omega b / U, beta^2 = 1 - M^2.
The pressure disturbance obeys the convected Helmholtz equation
    beta^2 p_xx + p_yy - 2 i k M^2 p_x + k^2 M^2 p = 0,
whose point source is G = exp(i mu x) (-i / (4 beta)) H0^(2)(kappa r), mu = k M^2 / beta^2,
kappa = k M / beta^2, r = sqrt(x^2 + beta^2 y^2) (outgoing waves). A lifting element of force
F = dp d(xi) / (rho U^2) (pressure jump lower minus upper, lift up) is the doublet F G_y. The
y-momentum equation (ik + d/dx) v / U = -p_y / (rho U^2), integrated from far upstream along
y = 0 with p_yy = -(beta^2 G_xx - 2ikM^2 G_x + k^2 M^2 G), then twice by parts (the finite part
at the element, as Possio's), gives the upwash at x0 downstream of the element:
    K(x0) = beta^2 exp(i (lambda - k) x0) (f'(x0) - i lambda f(x0)) - k^2 exp(-i k x0) I(x0),
    f(s) = (-i / (4 beta)) H0^(2)(kappa |s|),  lambda = k / beta^2,  I(x0) = int_-inf^x0 exp(i lambda s) f(s) ds,
with int_-inf^0 = -(i / (2 pi k)) ln((1 + beta) / M) from the Laplace transforms of J0 and Y0
(continued to the imaginary axis). As M -> 0 it becomes Theodorsen's (checked in test_possio.py).

Collocation: the chord is cut into n equal panels, each panel's force at its quarter point and
the upwash matched at its three-quarter point (the 2D doublet-lattice rule, exact for the steady
flat plate's lift with one panel).

Signs are those of theodorsen.py (h positive down, alpha nose-up, lift up, moment nose-up about
the elastic axis at a semichords from mid-chord); V* = U / (b omega_alpha sqrt(mu)).
"""
import math

import numpy as np
from scipy import optimize, special

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(48)
_U, _W = 0.5 * (_NODES + 1.0), 0.5 * _WEIGHTS  # Gauss-Legendre on [0, 1]


def kernel(x0, mach, k):
    """Upwash v / U at x0 (semichords downstream of the element) per unit element force F."""
    x0 = np.atleast_1d(np.asarray(x0, dtype=float))
    beta2 = 1.0 - mach * mach
    beta = math.sqrt(beta2)
    lam, kappa = k / beta2, k * mach / beta2

    def f(s):
        return (-0.25j / beta) * special.hankel2(0, kappa * np.abs(s))

    def f_prime(s):
        return (0.25j * kappa / beta) * np.sign(s) * special.hankel2(1, kappa * np.abs(s))

    # int_0^x0 exp(i lambda s) f(s) ds with s = x0 u^2: the logarithm at s = 0 becomes u ln u, smooth
    # enough for Gauss-Legendre (one node set for every x0, either sign)
    s = np.outer(x0, _U * _U)
    near = (np.exp(1j * lam * s) * f(s) * 2.0 * x0[:, None] * _U) @ _W
    upstream = -(0.5j / (math.pi * k)) * math.log((1.0 + beta) / mach)
    integral = upstream + near
    return beta2 * np.exp(1j * (lam - k) * x0) * (f_prime(x0) - 1j * lam * f(x0)) - k * k * np.exp(-1j * k * x0) * integral


def plate_loads(mach, k, a, panels=200):
    """Lift / (rho U^2 b) and nose-up moment about x = a / (rho U^2 b^2) per unit h/b and per unit alpha.

    Returns the complex 2 x 2 matrix [[L_h, L_alpha], [M_h, M_alpha]] for motion exp(i omega t)."""
    width = 2.0 / panels
    forces_at = -1.0 + width * (np.arange(panels) + 0.25)
    upwash_at = forces_at + 0.5 * width
    # the kernel depends on x_i - xi_j = (i - j) width + width / 2 only: 2 n - 1 values
    offsets = np.arange(-(panels - 1), panels)
    values = kernel(width * (offsets + 0.5), mach, k)
    matrix = values[(np.arange(panels)[:, None] - np.arange(panels)[None, :]) + panels - 1]
    # surface height z / b = -h - (x - a) alpha; upwash v / U = i k z + dz/dx
    upwash = np.column_stack([-1j * k * np.ones(panels), -1.0 - 1j * k * (upwash_at - a)])
    forces = np.linalg.solve(matrix, upwash)
    lift = forces.sum(axis=0)
    moment = -((forces_at - a)[:, None] * forces).sum(axis=0)
    return np.array([lift, moment])


def theodorsen_loads(k, a, c=None):
    """The same matrix from Theodorsen's incompressible theory (NACA Report 496), with his exact
    function C(k) unless another value `c` is given."""
    if c is None:
        c = special.hankel2(1, k) / (special.hankel2(1, k) + 1j * special.hankel2(0, k))
    lift_h = -math.pi * k * k + 2j * math.pi * k * c
    lift_alpha = math.pi * (1j * k + a * k * k) + 2 * math.pi * c * (1 + (0.5 - a) * 1j * k)
    moment_h = -math.pi * a * k * k + 2j * math.pi * (a + 0.5) * k * c
    moment_alpha = (math.pi * (-(0.5 - a) * 1j * k + (0.125 + a * a) * k * k)
                    + 2 * math.pi * (a + 0.5) * c * (1 + (0.5 - a) * 1j * k))
    return np.array([[lift_h, lift_alpha], [moment_h, moment_alpha]])


def k_method_roots(loads, k, mass_ratio, x_alpha, r_alpha2, frequency_ratio):
    """(g, omega / omega_alpha, V*) of both modes at reduced frequency k, g the structural damping
    the section would need to oscillate harmonically there (g > 0: unstable without it)."""
    mu = mass_ratio
    stiffness = np.diag([mu * frequency_ratio ** 2, mu * r_alpha2])
    mass = np.array([[mu, mu * x_alpha], [mu * x_alpha, mu * r_alpha2]])
    # mu (R^2 - w^2) h - mu x_a w^2 alpha + Lbar = 0, -mu x_a w^2 h + mu r^2 (1 - w^2) alpha - Mbar = 0,
    # with Lbar, Mbar = w^2 / (pi k^2) (loads . q): the loads act as an added mass
    added = -np.array([loads[0], -loads[1]]) / (math.pi * k * k)
    z = np.linalg.eigvals(np.linalg.solve(stiffness, mass + added))  # (1 + i g) / w^2
    roots = []
    for value in z:
        if value.real <= 0:
            continue
        omega = 1.0 / math.sqrt(value.real)
        roots.append((value.imag / value.real, omega, omega / (k * math.sqrt(mu))))
    return sorted(roots, key=lambda root: root[1])


def flutter_point(mach, mass_ratio, a, x_alpha, r_alpha2, frequency_ratio, panels=200, k_max=2.0, k_min=0.01,
                  samples=200, loads=None):
    """Lowest V* at which a mode's required damping g turns positive, found on a k grid (from k_max
    down) and refined by root finding in k. `loads(k)` replaces Possio's (e.g. theodorsen_loads).

    Modes are followed from one k to the next by their order in frequency (and compared only where
    both have a real frequency): right while the two branches do not cross in frequency, as for
    Isogai case A (they approach, 1.17 and 1.87 omega_alpha near flutter at M 0.3, and the k method
    then matches the p method, test_possio.py); branches that cross would need tracking by mode shape.

    Returns {"vstar", "frequency_ratio_to_alpha", "reduced_frequency"} or None when no mode crosses."""
    if loads is None:
        def loads(k):
            return plate_loads(mach, k, a, panels)

    section = dict(mass_ratio=mass_ratio, x_alpha=x_alpha, r_alpha2=r_alpha2, frequency_ratio=frequency_ratio)

    def roots(k):
        return k_method_roots(loads(k), k, **section)

    grid = np.geomspace(k_max, k_min, samples)
    previous = roots(grid[0])
    crossings = []
    for k_low, k_high in zip(grid[1:], grid[:-1]):
        current = roots(k_low)
        if len(current) == len(previous) == 2:
            for mode in range(2):  # modes ordered by frequency; the order is kept between samples
                if previous[mode][0] <= 0 < current[mode][0] or previous[mode][0] > 0 >= current[mode][0]:
                    k_zero = optimize.brentq(lambda k, m=mode: roots(k)[m][0], k_low, k_high, xtol=1e-10)
                    g, omega, vstar = roots(k_zero)[mode]
                    onset = previous[mode][0] <= 0 < current[mode][0]
                    crossings.append((vstar, omega, k_zero, onset))
        previous = current
    onsets = [c for c in crossings if c[3]]
    if not onsets:
        return None
    vstar, omega, k_zero, _ = min(onsets)
    return {"vstar": vstar, "frequency_ratio_to_alpha": omega, "reduced_frequency": k_zero}
