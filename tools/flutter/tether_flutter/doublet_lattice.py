"""The doublet-lattice method for planar lifting surfaces in subsonic oscillatory flow.

Albano & Rodden (AIAA J. 7(2), 1969) with Rodden's quartic approximation of the incremental
kernel (Rodden, Taylor & McIntosh, J. Aircraft 35(5), 1998): the surface is divided into boxes;
each carries a line of acceleration-potential doublets on its quarter-chord line, of uniform
strength along it (the box's pressure jump Delta Cp); the normalwash is collocated at the box's
three-quarter-chord point on its centre line:

    w_r / U = sum_s D_rs Delta Cp_s,    D = D0 + D1.

D0 is the steady part, the horseshoe vortices of a vortex lattice in the Prandtl-Glauert
stretched frame (Gamma = Delta Cp U dx / 2). D1 is the oscillatory increment,

    D1_rs = -dx_s / (8 pi) * integral over the line of (K1 exp(-i w x0 / U) - K10) / y0^2 d eta,

with Landahl's planar kernel (Landahl, AIAA J. 5(5), 1967)

    K1  = -I1(u1, k1) - M r1 exp(-i k1 u1) / (R sqrt(1 + u1^2)),     K10 = -1 - x0 / R,
    I1  = integral from u1 to infinity of exp(-i k1 u) / (1 + u^2)^(3/2) du,
    r1 = |y0|, R = sqrt(x0^2 + beta^2 r1^2), k1 = w r1 / U, u1 = (M R - x0) / (beta^2 r1).

The numerator is interpolated by a quartic in eta through five points of the line and the
integral taken exactly (Hadamard's finite part where the receiving point lies on the line's
spanwise extension). I1 is integrated numerically here (u = tan(theta), Gauss-Legendre), not by
Laschka's or Desmarais' exponential fits: slower but with no fitted constants.

Signs: Delta Cp = Cp_lower - Cp_upper (positive up), w positive up, x downstream, y spanwise.
"""
import math

import numpy as np
from scipy import special

_GAUSS_T, _GAUSS_W = np.polynomial.legendre.leggauss(24)


def kernel_integral_i1(u1, k1):
    """I1(u1, k1) (complex) for arrays u1, k1 (k1 >= 0) of one shape.

    For u1 >= 0 along the ray u = u1 + t (1 - i) / sqrt 2 into the lower half plane (Cauchy: no
    singularity between it and the real axis, the branch points being +-i), where exp(-i k1 u)
    decays as fast as it turns; t = L tan(psi) maps the ray onto [0, pi/2), L the integrand's
    scale (1 + u1, or 2 / k1 where the exponential is shorter). For u1 < 0 by the reflection
    I1(u1) = 2 k1 K_1(k1) - conj(I1(-u1)), the whole line's integral being 2 k1 K_1(k1) (modified
    Bessel function)."""
    u1, k1 = np.broadcast_arrays(np.asarray(u1, float), np.asarray(k1, float))
    u0 = np.abs(u1)
    scale = np.minimum(1.0 + u0, 2.0 / np.maximum(k1, 1e-300))[..., None]
    direction = (1 - 1j) / math.sqrt(2)
    psi = 0.25 * math.pi * (_GAUSS_T + 1)  # [0, pi/2)
    u = u0[..., None] + scale * np.tan(psi) * direction
    w = 1 + u * u
    ray = np.exp(-1j * k1[..., None] * u) / (w * np.sqrt(w)) * (direction * scale / np.cos(psi) ** 2)
    positive = 0.25 * math.pi * (ray @ _GAUSS_W)
    with np.errstate(invalid="ignore", over="ignore"):
        whole = np.where(k1 > 0, 2 * k1 * special.k1(np.maximum(k1, 1e-300)), 2.0)
    return np.where(u1 >= 0, positive, whole - np.conj(positive))


def planar_kernel_numerators(x0, y0, omega, speed, mach):
    """(K1 exp(-i omega x0 / U), K10) at separations x0 (downstream), y0 (spanwise) on the plane."""
    beta2 = 1.0 - mach * mach
    r1 = np.maximum(np.abs(y0), 1e-10 * (np.abs(x0) + 1e-3))
    big_r = np.sqrt(x0 * x0 + beta2 * r1 * r1)
    k1 = omega * r1 / speed
    u1 = (mach * big_r - x0) / (beta2 * r1)
    k_full = -kernel_integral_i1(u1, k1) - mach * r1 * np.exp(-1j * k1 * u1) / (big_r * np.sqrt(1 + u1 * u1))
    return k_full * np.exp(-1j * omega * x0 / speed), -1.0 - x0 / big_r


_FRACTIONS = np.array([-1.0, -0.5, 0.0, 0.5, 1.0])
_TO_POWERS = np.linalg.inv(_FRACTIONS[:, None] ** np.arange(5))  # values -> coefficients of (eta/e)^j


def _finite_part_quartic(values, ybar, e):
    """integral over eta in [-e, e] of P(eta) / (eta - ybar)^2, P the quartic through the values
    at eta = e * _FRACTIONS (last axis); 1/(eta - ybar)^2 as Hadamard's finite part, 1/(eta - ybar)
    as principal value. P is re-expanded in s = eta - ybar: c_n = sum_j a_j e^-j C(j, n) ybar^(j-n)."""
    a = values @ _TO_POWERS.T
    c = [0.0] * 5
    for j in range(5):
        scaled = a[..., j] / e ** j
        for n in range(j + 1):
            c[n] = c[n] + scaled * (math.comb(j, n) * ybar ** (j - n))
    lo, hi = -e - ybar, e - ybar
    out = c[0] * (-1.0 / hi + 1.0 / lo) + c[1] * np.log(np.abs(hi / lo))
    for n in range(2, 5):
        out = out + c[n] * (hi ** (n - 1) - lo ** (n - 1)) / (n - 1)
    return out


def incremental_influence(receivers, line_a, line_b, chords, omega, speed, mach, mirror=True):
    """D1 (complex, receivers x boxes): the oscillatory increment of the normalwash factors of
    doublet lines a -> b (spanwise a_y < b_y) of boxes of streamwise chord `chords` at
    `receivers` (x, y); with `mirror` each box's image across y = 0 (a symmetric motion) is added."""
    receivers = np.asarray(receivers, float)
    out = np.zeros((len(receivers), len(chords)), complex)
    if omega == 0:
        return out
    images = [(line_a, line_b)]
    if mirror:
        flip = np.array([1.0, -1.0])
        images.append((np.asarray(line_b)[:, :2] * flip, np.asarray(line_a)[:, :2] * flip))
    for a, b in images:
        a, b = np.asarray(a, float)[:, :2], np.asarray(b, float)[:, :2]
        centre, half = 0.5 * (a + b), 0.5 * (b - a)
        e = half[:, 1]
        tan_sweep = half[:, 0] / e
        eta = e[:, None] * _FRACTIONS  # boxes x 5, along the span from the centre
        xi = centre[:, 0, None] + tan_sweep[:, None] * eta
        for start in range(0, len(receivers), 64):
            rec = receivers[start:start + 64]
            x0 = rec[:, None, None, 0] - xi[None]
            y0 = rec[:, None, None, 1] - (centre[None, :, None, 1] + eta[None])
            full, steady = planar_kernel_numerators(x0, y0, omega, speed, mach)
            ybar = rec[:, None, 1] - centre[None, :, 1]
            out[start:start + 64] += _finite_part_quartic(full - steady, ybar, e[None])
    # Landahl's kernel gives the normalwash with the opposite sign to this module's (checked: its
    # steady numerator integrated so equals -D0), hence the minus.
    return out * (-np.asarray(chords) / (8 * math.pi))[None, :]


def _segment_w(points, a, b):
    """Vertical velocity at points (n x 3) from a unit straight vortex a -> b (Biot-Savart)."""
    r1, r2 = points - a, points - b
    cross = np.cross(r1, r2)
    norm2 = np.einsum("ij,ij->i", cross, cross)
    r0 = b - a
    dot = (r1 @ r0) / np.linalg.norm(r1, axis=1) - (r2 @ r0) / np.linalg.norm(r2, axis=1)
    w = np.zeros(len(points))
    ok = norm2 > 1e-14
    w[ok] = cross[ok, 2] * dot[ok] / (4 * math.pi * norm2[ok])
    return w


def horseshoe_w(points, a, b, far=1e3):
    """Vertical velocity at points (n x 3) from a unit horseshoe: a trailing leg in from +x far,
    bound a -> b, out to +x far."""
    downstream = np.array([far, 0.0, 0.0])
    return _segment_w(points, a + downstream, a) + _segment_w(points, a, b) + _segment_w(points, b, b + downstream)


def steady_influence(receivers, line_a, line_b, chords, mach, mirror=True, far=1e3):
    """D0 (receivers x boxes): horseshoes bound on the doublet lines, legs streamwise to +x far,
    in the Prandtl-Glauert frame x / beta, with Gamma = Delta Cp U dx / 2 per unit U."""
    beta = math.sqrt(1.0 - mach * mach)
    stretch = np.array([1.0 / beta, 1.0, 1.0])
    pad = lambda p: np.column_stack([np.asarray(p, float)[:, :2], np.zeros(len(p))]) * stretch
    points, a_all, b_all = pad(receivers), pad(line_a), pad(line_b)
    flip = np.array([1.0, -1.0, 1.0])
    out = np.zeros((len(points), len(a_all)))
    for k, (a, b) in enumerate(zip(a_all, b_all)):
        pairs = [(a, b)] + ([(b * flip, a * flip)] if mirror else [])
        for p, q in pairs:
            out[:, k] += horseshoe_w(points, p, q, far)
    return out * (0.5 * np.asarray(chords))[None, :]


def influence(receivers, line_a, line_b, chords, omega, speed, mach, mirror=True, steady=None):
    """D = D0 + D1; pass `steady` (D0) to reuse it across frequencies."""
    if steady is None:
        steady = steady_influence(receivers, line_a, line_b, chords, mach, mirror)
    return steady + incremental_influence(receivers, line_a, line_b, chords, omega, speed, mach, mirror)
