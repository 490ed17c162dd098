"""Damping ratio and frequency of the dominant mode of a response history.

Two estimates, whose spread is reported as the uncertainty:
  * logarithmic decrement over successive peaks: delta = ln(x_k / x_k+1),
    zeta = delta / sqrt(4 pi^2 + delta^2) (each pair of peaks; mean and spread);
  * matrix pencil (Hua & Sarkar 1990, IEEE Trans. ASSP 38(5)): the samples as a sum of damped
    exponentials a_i z_i^k, the poles from the pencil of a truncated Hankel SVD; the dominant
    mode is the oscillating pole of largest amplitude |a| among those with zeta < 0.5, with
    zeta = -Re(s) / |s| and s = ln(z) / dt. A pole damped more than that is not a vibration mode
    but a transient (the settling after the excitation, a drift) that decays within about a
    cycle; it can start larger than the mode and must not be reported as the flutter mode.
"""
import math

import numpy as np


def log_decrement(t, x, centre=True, interpolate=False):
    """(zeta mean, zeta spread, frequency Hz, peak count) from one positive peak per cycle.

    A cycle runs between two upward zero crossings of the mean-free signal, counted with a
    hysteresis of 10 % of the largest amplitude, so that the ripple of a faster, weaker mode
    neither adds crossings nor peaks (it would bias the decrement towards its own damping).
    centre=False keeps the signal's mean (a growing or decaying oscillation about zero has a
    mean that is not its centre); interpolate=True takes each peak's height from the parabola
    through the sample and its neighbours (with 25 samples a cycle the sampled peaks alone are
    up to 0.8 % low, at random, which is 1e-3 in zeta per pair).
    """
    x = np.asarray(x, dtype=float)
    x = x - np.mean(x) if centre else x
    band = 0.1 * np.max(np.abs(x))
    # The first peak counts only after a negative excursion: a record that starts above the band
    # starts part-way down a cycle, and its first sample is no peak (it biased zeta by -0.005
    # at 20 Hz over five cycles).
    peaks, state, best = [], 0 if x[0] <= band else -2, None
    for k, v in enumerate(x):
        if state == -2:
            if v < -band:
                state = -1
        elif state <= 0 and v > band:
            state, best = 1, k
        elif state == 1:
            if v > x[best]:
                best = k
            if v < -band:
                peaks.append(best)
                state = -1
    if len(peaks) < 3:
        return math.nan, math.nan, math.nan, len(peaks)
    amplitudes = np.array([x[k] for k in peaks])
    times = np.array([t[k] for k in peaks], dtype=float)
    if interpolate:
        for i, k in enumerate(peaks):
            if 0 < k < len(x) - 1:
                a, b, c = x[k - 1], x[k], x[k + 1]
                curvature = a - 2 * b + c
                if curvature < 0:
                    shift = 0.5 * (a - c) / curvature
                    amplitudes[i] = b - 0.25 * (a - c) * shift
                    times[i] = t[k] + shift * (t[k + 1] - t[k])
    zetas = []
    for a, b in zip(amplitudes[:-1], amplitudes[1:]):
        delta = math.log(a / b)
        zetas.append(delta / math.sqrt(4 * math.pi ** 2 + delta ** 2))
    frequency = 1.0 / np.mean(np.diff(times))
    return float(np.mean(zetas)), float(np.std(zetas)), float(frequency), len(peaks)


# Poles damped at least this much are transients, not modes (see the module's docstring).
TRANSIENT_ZETA = 0.5


def matrix_pencil(t, x, modes=4, max_samples=600):
    """(zeta, frequency Hz, amplitude) of the dominant oscillating pole."""
    x = np.asarray(x, dtype=float) - np.mean(x)
    t = np.asarray(t, dtype=float)
    stride = max(1, len(x) // max_samples)
    y, dt = x[::stride], (t[1] - t[0]) * stride
    n = len(y)
    pencil = n // 3
    hankel = np.array([y[k:k + pencil + 1] for k in range(n - pencil)])
    _, sigma, vt = np.linalg.svd(hankel, full_matrices=False)
    m = min(modes, int(np.sum(sigma > 1e-10 * sigma[0])))
    v = vt[:m].T
    poles = np.linalg.eigvals(np.linalg.pinv(v[:-1]) @ v[1:])
    vandermonde = np.vander(poles, n, increasing=True).T
    amplitudes = np.linalg.lstsq(vandermonde, y.astype(complex), rcond=None)[0]
    best = None
    for z, a in zip(poles, amplitudes):
        s = np.log(z) / dt
        if s.imag <= 0:  # one of each conjugate pair; drop non-oscillating poles
            continue
        zeta = float(-s.real / abs(s))
        if zeta >= TRANSIENT_ZETA:
            continue
        if best is None or abs(a) > best[2]:
            best = (zeta, float(s.imag / (2 * math.pi)), float(abs(a)))
    return best if best else (math.nan, math.nan, 0.0)


def damping(t, x, modes=4):
    """Both estimates and the combined answer as a dict. modes: the pencil's model order (poles,
    two per oscillating mode): 4 for two modes; more when other components (e.g. a time scheme's
    Nyquist ripple) would otherwise be forced onto the modes of interest."""
    ld_zeta, ld_spread, ld_freq, peaks = log_decrement(t, x)
    mp_zeta, mp_freq, mp_amp = matrix_pencil(t, x, modes)
    spread = abs(mp_zeta - ld_zeta) if not math.isnan(ld_zeta) else math.nan
    return {
        "zeta": mp_zeta, "frequency": mp_freq, "uncertainty": max(spread, ld_spread) if not math.isnan(spread) else math.nan,
        "log_decrement_zeta": ld_zeta, "log_decrement_spread": ld_spread, "log_decrement_frequency": ld_freq,
        "peaks": peaks, "pencil_amplitude": mp_amp,
    }


def read_history(path, column, after=0.0, time_column="t"):
    """Columns `time_column` and `column` of a CSV with a header, rows with time > after."""
    with open(path) as f:
        line = f.readline()
        while line.startswith("#"):  # leading comment lines (e.g. structure-modal's monitored point)
            line = f.readline()
        header = [h.strip() for h in line.split(",")]
        if column not in header or time_column not in header:
            raise SystemExit(f"{path}: needs columns '{time_column}' and '{column}', has {header}")
        it, ix = header.index(time_column), header.index(column)
        rows = [line.split(",") for line in f if line.strip() and not line.startswith("#")]
        rows = [r for r in rows if len(r) == len(header)]  # a row cut short (a stopped run) is left out
    t = np.array([float(r[it]) for r in rows])
    x = np.array([float(r[ix]) for r in rows])
    keep = t > after
    return t[keep], x[keep]
