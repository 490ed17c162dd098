"""Damping of every aeroelastic mode from the modal coordinates of a response.

A response q_c(t), c = 1..C (the structure's displacements projected on its own wind-off modes),
is fitted as a sum of damped exponentials whose poles all channels share: the matrix pencil of
Hua & Sarkar (1990, IEEE Trans. ASSP 38(5)) on a block Hankel matrix, one block of rows per
channel. Each oscillating pole s = ln(z)/dt is an aeroelastic mode, zeta = -Re s/|s|,
f = Im s/(2 pi); its residues across the channels are its shape in the structural modes, by which
it is named (the structural mode that carries most of its energy) and followed from run to run —
not by frequency order, which changes where two branches cross.

Uncertainty of each zeta: the fit repeated over fit windows (the record without its first or
its last quarter) and two model orders; the band is their range. Two other estimators on the
channel the mode dominates — a pencil of that channel alone, and the logarithmic decrement of
its peaks (where the mode carries >= CLEAN of the channel's energy) with the other modes' fitted
parts and drifts subtracted — are compared with that band: outside it by more than its width (at least
1e-3) or, for the decrement, twice its own standard error, the estimators disagree and the
result says so.
"""
import math

import numpy as np

from .damping import log_decrement

# Poles damped at least this much are transients (the settling after the pulse), not modes.
TRANSIENT_ZETA = 0.5
# A pole whose energy is below this fraction of the strongest pole's is fitting noise.
SIGNIFICANT = 1e-3
# A mode "dominates" a channel when it carries this fraction of the channel's fitted energy.
CLEAN = 0.5
# Two fits find the same mode when their shapes agree this well (modal assurance criterion).
SAME_SHAPE = 0.8


def mac(a, b):
    """Modal assurance criterion of two complex shape vectors: 1 for the same shape."""
    a, b = np.asarray(a, dtype=complex), np.asarray(b, dtype=complex)
    den = np.vdot(a, a).real * np.vdot(b, b).real
    return float(abs(np.vdot(a, b)) ** 2 / den) if den > 0 else 0.0


def fit_poles(t, q, order, weights=None, max_samples=400):
    """Poles shared by the columns of q (samples x channels) and each pole's residues.

    Returns a list of dicts with zeta, frequency (Hz), shape (complex residue per channel, in q's
    units, at the window's first sample) and energy (sum of |weight * residue|^2, the weights
    making channels comparable: e.g. wind-off circular frequencies for mass-normalized modes)."""
    t = np.asarray(t, dtype=float)
    q = np.asarray(q, dtype=float).reshape(len(t), -1)
    w = np.ones(q.shape[1]) if weights is None else np.asarray(weights, dtype=float)
    stride = max(1, len(t) // max_samples)
    y = (q * w)[::stride]
    dt = (t[1] - t[0]) * stride
    n = len(y)
    pencil = n // 3
    hankel = np.vstack([np.array([y[k:k + pencil + 1, c] for k in range(n - pencil)])
                        for c in range(y.shape[1])])
    _, sigma, vt = np.linalg.svd(hankel, full_matrices=False)
    m = min(order, int(np.sum(sigma > 1e-10 * sigma[0])))
    v = vt[:m].T
    poles = np.linalg.eigvals(np.linalg.pinv(v[:-1]) @ v[1:])
    vandermonde = np.vander(poles, n, increasing=True).T
    residues = np.linalg.lstsq(vandermonde, y.astype(complex), rcond=None)[0]  # poles x channels
    found = []
    for z, a in zip(poles, residues):
        s = np.log(z) / dt
        real = abs(z.imag) < 1e-12 * abs(z)  # a drift or offset: fitted, subtracted, not a mode
        if s.imag <= 0 and not real:  # one of each conjugate pair
            continue
        zeta = -s.real / abs(s) if abs(s) > 0 else 1.0
        found.append({"zeta": float(zeta), "frequency": float(max(s.imag, 0.0) / (2 * math.pi)), "pole": complex(s),
                      "shape": a / w, "energy": float(np.sum(np.abs(a) ** 2)), "start": float(t[0]),
                      "oscillating": not real})
    return found


def modes_of(t, q, order, weights, max_frequency, fit=None):
    """The fit's vibration modes: oscillating poles below max_frequency, not transients, not noise."""
    poles = [p for p in (fit if fit is not None else fit_poles(t, q, order, weights))
             if p["oscillating"] and p["zeta"] < TRANSIENT_ZETA and p["frequency"] < max_frequency]
    if not poles:
        return []
    strongest = max(p["energy"] for p in poles)
    return [p for p in poles if p["energy"] >= SIGNIFICANT * strongest]


def contribution(mode, channel, t):
    """The fitted signal of one pole (an oscillating one's pair) in one channel at the times t."""
    part = np.real(mode["shape"][channel] * np.exp(mode["pole"] * (np.asarray(t) - mode["start"])))
    return 2 * part if mode["oscillating"] else part


def participation(shape, weights):
    e = np.abs(np.asarray(shape) * weights) ** 2
    return e / e.sum()


def match(mode, candidates):
    """The candidate with the same shape and nearest frequency, or None."""
    best, score = None, None
    for c in candidates:
        if mac(mode["shape"], c["shape"]) < SAME_SHAPE:
            continue
        gap = abs(c["frequency"] - mode["frequency"]) / mode["frequency"]
        if gap < 0.15 and (score is None or gap < score):
            best, score = c, gap
    return best


def modal_damping(t, q, weights=None, order=None, max_frequency=math.inf, labels=None):
    """Every aeroelastic mode of the record: zeta with its band, frequency, shape, the structural
    mode it is made of most, and the second estimator. Sorted by zeta (least damped first)."""
    t = np.asarray(t, dtype=float)
    q = np.asarray(q, dtype=float).reshape(len(t), -1)
    channels = q.shape[1]
    w = np.ones(channels) if weights is None else np.asarray(weights, dtype=float)
    labels = labels or [str(c + 1) for c in range(channels)]
    order = order or 2 * channels + 2  # a pole pair per structural mode, and a drift
    fit = fit_poles(t, q, order, w)
    nominal = modes_of(t, q, order, w, max_frequency, fit)
    n = len(t)
    variants = [(slice(n // 4, n), order), (slice(0, 3 * n // 4), order),
                (slice(0, n), order + 4), (slice(n // 4, n), order + 4)]
    refits = [modes_of(t[s], q[s], o, w, max_frequency) for s, o in variants]
    result, alone_fits = [], {}
    for mode in nominal:
        share = participation(mode["shape"], w)
        dominant = int(np.argmax(share))
        zetas = [mode["zeta"]]
        for refit in refits:
            same = match(mode, refit)
            if same is not None:
                zetas.append(same["zeta"])
        low, high = min(zetas), max(zetas)
        entry = {"zeta": mode["zeta"], "zeta_band": [low, high], "uncertainty": 0.5 * (high - low),
                 "fits_agreeing": len(zetas), "frequency": mode["frequency"],
                 "structural_mode": labels[dominant], "participation": [float(x) for x in share],
                 "shape": [[float(x.real), float(x.imag)] for x in mode["shape"]],
                 "cycles": mode["frequency"] * (t[-1] - t[0]), "log_decrement_zeta": None,
                 "estimators_disagree": False}
        # Two more estimators on the channel this mode dominates: a pencil of that channel alone
        # (its own poles) and the log decrement of its peaks with the fit's other poles (modes,
        # transients, drifts) taken out — without the drifts, a decaying offset made the AGARD
        # decrements 20-35 % steeper than the pencil. Each is compared with the band beyond its
        # own uncertainty: the decrement's is the standard error of its peak pairs.
        width = max(high - low, 1e-3)
        if dominant not in alone_fits:  # modes sharing a dominant channel share its fit
            alone_fits[dominant] = modes_of(t, q[:, dominant:dominant + 1] * w[dominant], order, None, max_frequency)
        alone = alone_fits[dominant]
        near = [c for c in alone if abs(c["frequency"] / mode["frequency"] - 1) < 0.05]
        single = min(near, key=lambda c: abs(c["frequency"] - mode["frequency"])) if near else None
        if single is not None:
            entry["single_channel_zeta"] = single["zeta"]
            entry["estimators_disagree"] |= bool(max(low - single["zeta"], single["zeta"] - high) > width)
        channel_energy = sum(abs(p["shape"][dominant]) ** 2 for p in nominal)
        if abs(mode["shape"][dominant]) ** 2 >= CLEAN * channel_energy:
            rest = q[:, dominant] - sum(contribution(p, dominant, t) for p in fit if p is not mode)
            ld, spread, _, peaks = log_decrement(t, rest, centre=False, interpolate=True)
            if not math.isnan(ld):
                error = spread / math.sqrt(max(peaks - 2, 1))
                entry.update(log_decrement_zeta=ld, log_decrement_error=error)
                entry["estimators_disagree"] |= bool(max(low - ld, ld - high) > max(width, 2 * error))
        result.append(entry)
    result.sort(key=lambda m: m["zeta"])
    return result


def read_columns(path, columns, after=0.0, time_column="time"):
    """The time column and the named columns of a CSV with a header (leading # lines skipped),
    rows with time > after. columns: names, or a prefix ending in '*' (e.g. 'q*')."""
    with open(path) as f:
        line = f.readline()
        while line.startswith("#"):
            line = f.readline()
        header = [h.strip() for h in line.split(",")]
        if len(columns) == 1 and columns[0].endswith("*"):
            columns = [h for h in header if h.startswith(columns[0][:-1])]
        missing = [c for c in [time_column] + list(columns) if c not in header]
        if missing or not columns:
            raise ValueError(f"{path}: needs columns {[time_column] + list(columns)}, has {header}")
        index = [header.index(c) for c in columns]
        # a row cut short (a run stopped while writing) is left out
        rows = [r.split(",") for r in f if r.strip() and not r.startswith("#")]
        rows = [r for r in rows if len(r) == len(header)]
    data = np.array([[float(r[header.index(time_column)])] + [float(r[i]) for i in index] for r in rows])
    keep = data[:, 0] > after
    return data[keep, 0], data[keep, 1:], list(columns)
