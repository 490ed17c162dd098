"""Linear flutter of a two-degree-of-freedom typical section in incompressible flow.

The reference a time-domain CFD search can be held against where linear theory holds (low Mach
number, small motion): Theodorsen's unsteady thin-airfoil loads (NACA Report 496, 1935; the
forms of Bisplinghoff, Ashley & Halfman, "Aeroelasticity", 1955, eqs. 5-308/5-309) with his
function C approximated by R. T. Jones' two lags (NACA Report 681, 1940),

    C(s) ~ 1 - 0.165 s/(s + 0.0455) - 0.335 s/(s + 0.3),   s = p b / U,

which continues C to complex p, so the flutter determinant becomes a polynomial and its roots are
the section's exact eigenvalues for that approximation (the "p method"; no k iteration).

Signs are the Isogai README's and CONVENTIONS.md's: h positive down, alpha nose-up, lift up, the
moment nose-up about the elastic axis; a, x_alpha in semichords from mid-chord / the elastic axis.
Time is scaled by omega_alpha and lengths by b; V* = U / (b omega_alpha sqrt(mu)).
"""
import math

import numpy as np

P = np.polynomial.polynomial
JONES_LAGS = ((0.165, 0.0455), (0.335, 0.3))


def _theodorsen_polynomials(reduced_speed):
    """Numerator and denominator of Jones' C as polynomials in the scaled Laplace variable s."""
    s_bar = np.array([0.0, 1.0 / reduced_speed])
    denominator = np.array([1.0])
    for _, lag in JONES_LAGS:
        denominator = P.polymul(denominator, P.polyadd(s_bar, [lag]))
    numerator = denominator.copy()
    for weight, lag in JONES_LAGS:
        others = np.array([1.0])
        for _, other in JONES_LAGS:
            if other != lag:
                others = P.polymul(others, P.polyadd(s_bar, [other]))
        numerator = P.polysub(numerator, weight * P.polymul(s_bar, others))
    return numerator, denominator


def eigenvalues(vstar, mass_ratio, a, x_alpha, r_alpha2, frequency_ratio, circulation_factor=1.0):
    """The oscillatory eigenvalues (Im > 0) of the section at speed index vstar, in units of omega_alpha.

    circulation_factor scales the circulatory loads (C): 1/sqrt(1 - M^2) is Prandtl-Glauert's
    first correction for compressibility, a comparison aid, not compressible unsteady theory."""
    mu = mass_ratio
    u = vstar * math.sqrt(mu)  # U / (b omega_alpha)
    num, den = _theodorsen_polynomials(u)
    num = circulation_factor * num
    s, s2 = np.array([0.0, 1.0]), np.array([0.0, 0.0, 1.0])

    def times_den(noncirculatory, circulatory_factor, downwash):
        # noncirculatory + circulatory_factor * C * downwash, multiplied through by C's denominator
        return P.polyadd(P.polymul(noncirculatory, den), circulatory_factor * P.polymul(downwash, num))

    # 3/4-chord downwash per unit h/b and per unit alpha: s h + u alpha + (1/2 - a) s alpha
    downwash_h, downwash_alpha = s, P.polyadd([u], (0.5 - a) * s)
    lift_h = times_den(s2, 2 * u, downwash_h)
    lift_alpha = times_den(P.polysub(u * s, a * s2), 2 * u, downwash_alpha)
    moment_h = times_den(a * s2, 2 * (a + 0.5) * u, downwash_h)
    moment_alpha = times_den(P.polysub(-(0.5 - a) * u * s, (0.125 + a * a) * s2), 2 * (a + 0.5) * u,
                             downwash_alpha)
    # mu (s^2 + R^2) h + mu x_a s^2 alpha = -L ;  mu x_a s^2 h + mu r^2 (s^2 + 1) alpha = M
    a11 = P.polyadd(P.polymul(mu * P.polyadd(s2, [frequency_ratio ** 2]), den), lift_h)
    a12 = P.polyadd(P.polymul(mu * x_alpha * s2, den), lift_alpha)
    a21 = P.polysub(P.polymul(mu * x_alpha * s2, den), moment_h)
    a22 = P.polysub(P.polymul(mu * r_alpha2 * P.polyadd(s2, [1.0]), den), moment_alpha)
    roots = P.polyroots(P.polysub(P.polymul(a11, a22), P.polymul(a12, a21)))
    # the aerodynamic lags are real roots; rounding can leave them a tiny imaginary part
    return sorted((r for r in roots if r.imag > 1e-6 * abs(r)), key=lambda r: r.imag)


def least_damping(vstar, **section):
    """(damping ratio, frequency / omega_alpha) of the least damped oscillatory root."""
    roots = eigenvalues(vstar, **section)
    root = min(roots, key=lambda r: -r.real / abs(r))
    return -root.real / abs(root), root.imag


def flutter_point(mass_ratio, a, x_alpha, r_alpha2, frequency_ratio, circulation_factor=1.0, vmax=10.0, step=0.01,
                  tolerance=1e-6):
    """Lowest V* at which the least damped root's damping turns negative, scanning up from `step`.

    Returns {"vstar", "frequency_ratio_to_alpha"} or None when none is found below vmax."""
    section = dict(mass_ratio=mass_ratio, a=a, x_alpha=x_alpha, r_alpha2=r_alpha2, frequency_ratio=frequency_ratio,
                   circulation_factor=circulation_factor)
    low = step
    zeta_low, _ = least_damping(low, **section)
    if zeta_low <= 0:
        raise ValueError(f"the section is already undamped at V* = {low}: no flutter onset to bracket")
    high = low
    while high < vmax:
        high = low + step
        if least_damping(high, **section)[0] <= 0:
            break
        low = high
    else:
        return None
    while high - low > tolerance * high:
        middle = 0.5 * (low + high)
        if least_damping(middle, **section)[0] > 0:
            low = middle
        else:
            high = middle
    vstar = 0.5 * (low + high)
    return {"vstar": vstar, "frequency_ratio_to_alpha": least_damping(vstar, **section)[1]}
