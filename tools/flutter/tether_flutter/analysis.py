"""One run's damping, as the search uses it: every mode, the least damped one, its band.

Two kinds of history: modal coordinates (columns q1..qN, with '# frequencies_hz:' and optionally
'# generalized_masses:' comment lines, as structure-plate's modal-history.csv and
structure-modal's history.csv have them) are analysed mode by mode (modal.py); a single column
(a section's alpha, a tip's w) by the two single-signal estimators (damping.py)."""
import argparse
import math

import numpy as np

from .damping import damping, read_history
from .modal import modal_damping, read_columns

# Modes damped less than this are measured: the record must hold enough cycles of each.
LIGHTLY_DAMPED = 0.1


def comment_values(path, key):
    """The numbers of a '# key: a b c' line before the header, or None."""
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                return None
            if line[1:].strip().startswith(key + ":"):
                return [float(x) for x in line.split(":", 1)[1].split()]
    return None


def modal_weights(path, channels):
    """(weights, labels, frequencies) from the history's comment lines, or Nones. The weights are
    omega_j sqrt(M_j): with them |weight q| is the square root of each mode's energy (x2); the
    columns q1..qN are the modes the comment lines list, in their order."""
    frequencies = comment_values(path, "frequencies_hz")
    if not frequencies:
        return None, None, None
    masses = comment_values(path, "generalized_masses") or [1.0] * len(frequencies)
    weights = np.array([2 * math.pi * f * math.sqrt(m) for f, m in zip(frequencies, masses)][:len(channels)])
    labels = [f"{c[1:]} ({f:.1f} Hz wind-off)" for c, f in zip(channels, frequencies)]
    return weights, labels, frequencies


def analyse(path, options):
    """The run's result: zeta, zeta_band, frequency, mode, cycles, estimators_disagree, modes."""
    before = getattr(options, "before", None)  # the record's end, s (None: all of it)
    if getattr(options, "modal", None):
        t, q, channels = read_columns(path, [options.modal], options.after, options.time_column)
        if before is not None:
            t, q = t[t < before], q[t < before]
        weights, labels, frequencies = modal_weights(path, channels)
        limit = options.max_frequency or (1.5 * max(frequencies) if frequencies else math.inf)
        modes = modal_damping(t, q, weights, max_frequency=limit, labels=labels or channels)
        if not modes:
            raise ValueError(f"{path}: no vibration mode found in the record")
        critical = modes[0]
        # The record must hold enough cycles of every lightly damped mode, not only of the least
        # damped one: a fast mode can be the least damped while the slower flutter mode is about to
        # cross (AGARD at V* 0.43: the 78 Hz second torsion at zeta 0.029, the 20 Hz flutter mode
        # at 0.039).
        light = [m for m in modes if m["zeta"] < LIGHTLY_DAMPED] or [critical]
        slowest = min(light, key=lambda m: m["frequency"])
        return {"zeta": critical["zeta"], "zeta_band": critical["zeta_band"],
                "frequency": critical["frequency"], "mode": critical["structural_mode"],
                "record_frequency": slowest["frequency"], "cycles": slowest["cycles"],
                "estimators_disagree": critical["estimators_disagree"],
                "log_decrement_zeta": critical["log_decrement_zeta"], "modes": modes,
                "peaks": int(critical["cycles"]), "record_end": float(t[-1])}
    t, x = read_history(path, options.column, options.after, options.time_column)
    if before is not None:
        t, x = t[t < before], x[t < before]
    r = damping(t, x, getattr(options, "pencil_modes", 4))
    band = sorted([r["zeta"], r["log_decrement_zeta"]]) if not math.isnan(r["log_decrement_zeta"]) else [r["zeta"]] * 2
    r.update({"zeta_band": band, "mode": options.column, "cycles": r["frequency"] * (t[-1] - t[0]),
              "record_end": float(t[-1]),
              "record_frequency": r["frequency"], "estimators_disagree": False})
    return r


def analyse_modal_history(path, after=0.0, time_column="time", columns="q*"):
    """analyse() of a modal history (columns q1..qN) with the default pole limit."""
    return analyse(path, argparse.Namespace(modal=columns, after=after, time_column=time_column, max_frequency=None))
