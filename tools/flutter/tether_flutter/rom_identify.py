"""A linear discrete-time model of the generalized aerodynamic forces, identified from forced motion.

The records are a flow's response to prescribed modal motion: inputs u_k = q(t_k) (the modal
coordinates, one column per mode) and outputs y_k = Q(t_k) - Q(t_0) (the generalized forces
Phi_i^T F less the steady flow's), sampled at the coupling step dt, each record starting at rest.
The model is

    x_{k+1} = A x_k + B u_k,    y_k = C x_k + D u_k,

found in two steps:
1. an ARX model y_k = sum_{i=1..p} alpha_i y_{k-i} + sum_{i=0..p} beta_i u_{k-i} by least squares
   over all records at once (the "observer" form of Juang, Phan, Horta & Longman 1993, OKID: an
   ARX of order p needs far fewer samples than the system's slowly decaying impulse response), and
   from it the system's Markov parameters h_0 = beta_0, h_k = beta_k + sum_i alpha_i h_{k-i};
2. the eigensystem realization algorithm (Juang & Pappa 1985, J. Guid. Control Dyn. 8(5)) on the
   block Hankel matrices of h_1..h_L: H(0) = U S V^T truncated to the order r,
   A = S^-1/2 U^T H(1) V S^-1/2, B = the first columns of S^1/2 V^T, C = the first rows of U S^1/2,
   D = h_0.

The model is dimensional (seconds, the records' force units per unit modal coordinate) at the
records' density: at fixed Mach number and speed the Euler loads scale with the density alone, so a
density sweep scales C and D (rom_flutter.py).
"""
import numpy as np


def _as_records(records):
    out = []
    for u, y in records:
        u = np.asarray(u, dtype=float)
        y = np.asarray(y, dtype=float)
        u = u.reshape(len(u), -1)
        y = y.reshape(len(y), -1)
        if len(u) != len(y):
            raise ValueError(f"a record has {len(u)} input samples but {len(y)} output samples")
        out.append((u, y))
    if not out:
        raise ValueError("no records to identify from")
    widths = {(u.shape[1], y.shape[1]) for u, y in out}
    if len(widths) != 1:
        raise ValueError(f"the records differ in their numbers of inputs/outputs: {sorted(widths)}")
    return out


def _lagged(x, lags, first):
    """Rows k = 0..n-1 of [x_{k-first}, ..., x_{k-lags}] (zeros before the record's start)."""
    n, m = x.shape
    padded = np.vstack([np.zeros((lags, m)), x])
    return np.hstack([padded[lags - i:lags - i + n] for i in range(first, lags + 1)])


def arx(records, order):
    """Least-squares ARX of `order` over all records: (alpha [p, ny, ny], beta [p+1, ny, nu], rms
    one-step residual relative to the outputs' rms, channel by channel)."""
    records = _as_records(records)
    nu, ny = records[0][0].shape[1], records[0][1].shape[1]
    # every channel scaled to unit rms: forces and displacements differ by orders of magnitude,
    # which would otherwise cost the least-squares problem most of its digits
    su = _rms([u for u, _ in records])
    sy = _rms([y for _, y in records])
    rows = [np.hstack([_lagged(y / sy, order, 1), _lagged(u / su, order, 0)]) for u, y in records]
    regressors = np.vstack(rows)
    targets = np.vstack([y / sy for _, y in records])
    needed = regressors.shape[1]
    if regressors.shape[0] < 2 * needed:
        raise ValueError(f"ARX order {order} has {needed} coefficients per output but the records hold "
                         f"{regressors.shape[0]} samples: record longer, or lower the order")
    theta, *_ = np.linalg.lstsq(regressors, targets, rcond=None)
    residual = targets - regressors @ theta
    scaled_alpha = [theta[(i - 1) * ny:i * ny].T for i in range(1, order + 1)]
    offset = order * ny
    scaled_beta = [theta[offset + i * nu:offset + (i + 1) * nu].T for i in range(order + 1)]
    alpha = np.array([sy[:, None] * a / sy[None, :] for a in scaled_alpha])
    beta = np.array([sy[:, None] * b / su[None, :] for b in scaled_beta])
    return alpha, beta, float(np.sqrt(np.mean(residual ** 2)))


def _rms(blocks):
    rms = np.sqrt(np.mean(np.vstack(blocks) ** 2, axis=0))
    return np.where(rms > 0, rms, 1.0)


def markov_from_arx(alpha, beta, count):
    """The system's Markov parameters h_0..h_{count-1} [count, ny, nu] of the ARX model."""
    p = len(alpha)
    h = np.zeros((count,) + beta.shape[1:])
    for k in range(count):
        h[k] = beta[k] if k <= p else 0.0
        for i in range(1, min(k, p) + 1):
            h[k] += alpha[i - 1] @ h[k - i]
    return h


def _hankel(markov, rows, cols, first):
    """The block Hankel matrix whose block (i, j) is h_{first + i + j}."""
    ny, nu = markov.shape[1:]
    H = np.zeros((rows * ny, cols * nu))
    for i in range(rows):
        for j in range(cols):
            H[i * ny:(i + 1) * ny, j * nu:(j + 1) * nu] = markov[first + i + j]
    return H


def _blocks(markov):
    """Rows and columns of blocks for H(0) and H(1) from h_1..h_L: as square as they fit."""
    rows = (len(markov) - 2) // 2
    return rows, len(markov) - 2 - rows


def hankel_singular_values(markov):
    return np.linalg.svd(_hankel(markov, *_blocks(markov), 1), compute_uv=False)


def era(markov, order):
    """(A, B, C, D) of `order` from the Markov parameters h_0..h_L."""
    ny, nu = markov.shape[1:]
    rows, cols = _blocks(markov)
    U, s, Vt = np.linalg.svd(_hankel(markov, rows, cols, 1), full_matrices=False)
    if order < 1 or order > len(s) or s[order - 1] <= 1e-14 * s[0]:
        raise ValueError(f"ERA order {order} exceeds the Hankel matrix's rank (its largest singular "
                         f"values: {np.array2string(s[:order + 1], precision=3)})")
    U, s, Vt = U[:, :order], s[:order], Vt[:order]
    root = np.sqrt(s)
    A = (U.T @ _hankel(markov, rows, cols, 2) @ Vt.T) / np.outer(root, root)
    B = (root[:, None] * Vt)[:, :nu]
    C = (U * root)[:ny]
    return A, B, C, markov[0].copy()


class AeroModel:
    """The identified model: state space at step dt, the records' density, and how well it fits."""

    def __init__(self, A, B, C, D, dt, density, fit_error=None, hankel=None):
        self.A, self.B, self.C, self.D = (np.asarray(m, dtype=float) for m in (A, B, C, D))
        self.dt, self.density = float(dt), float(density)
        self.fit_error, self.hankel = fit_error, hankel

    @property
    def order(self):
        return self.A.shape[0]

    def simulate(self, u):
        u = np.asarray(u, dtype=float).reshape(len(u), -1)
        x = np.zeros(self.order)
        y = np.zeros((len(u), self.C.shape[0]))
        for k, uk in enumerate(u):
            y[k] = self.C @ x + self.D @ uk
            x = self.A @ x + self.B @ uk
        return y

    def gaf(self, frequency_hz):
        """The generalized aerodynamic force matrix Q(i omega) [ny, nu] of the discrete model."""
        z = np.exp(2j * np.pi * frequency_hz * self.dt)
        return self.C @ np.linalg.solve(z * np.eye(self.order) - self.A, self.B) + self.D

    def is_stable(self):
        return self.order == 0 or float(np.max(np.abs(np.linalg.eigvals(self.A)))) < 1.0


def simulation_error(model, records):
    """rms(model output - recorded output) / rms(recorded output) over all records."""
    records = _as_records(records)
    errors = np.concatenate([(model.simulate(u) - y).ravel() for u, y in records])
    outputs = np.concatenate([y.ravel() for _, y in records])
    return float(np.sqrt(np.mean(errors ** 2)) / (np.sqrt(np.mean(outputs ** 2)) or 1.0))


ERA_TOLERANCE = 1e-6  # relative Hankel singular value kept by default


def identify(records, dt, density, arx_order, era_order=None, markov_count=None, tolerance=ERA_TOLERANCE):
    """The aerodynamic model of the records (each (u, y) at rest before its first sample).

    era_order: the realized order; by default the Hankel singular values above tolerance times the
    largest. The returned model's fit_error is its simulation error on the records."""
    alpha, beta, _ = arx(records, arx_order)
    count = markov_count or max(8 * arx_order, 40)
    markov = markov_from_arx(alpha, beta, count + 1)
    sigma = hankel_singular_values(markov)
    order = era_order or int(np.sum(sigma > tolerance * sigma[0]))
    A, B, C, D = era(markov, order)
    model = AeroModel(A, B, C, D, dt, density, hankel=sigma)
    model.fit_error = simulation_error(model, records)
    return model
