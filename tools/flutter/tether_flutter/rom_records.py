"""Forced-motion records (structure-modal's forced-motion.csv) as identification data.

A file holds `# frequencies_hz:`, `# generalized_masses:` and `# damping_ratios:` comment lines,
then time, q<n>... (the prescribed modal coordinates) and Q<n>... (the generalized aerodynamic
forces answering them), one row per coupling window. The record used starts at the last row
before the motion (the steady flow's loads there are the baseline taken off every Q).
"""
import numpy as np

from .analysis import comment_values
from .modal import read_columns
from .rom_flutter import Structure


class ForcedRecord:
    def __init__(self, path, time, q, Q, frequencies, masses, damping, labels):
        self.path, self.time, self.q, self.Q = path, time, q, Q
        self.frequencies, self.masses, self.damping, self.labels = frequencies, masses, damping, labels

    @property
    def dt(self):
        return float(self.time[1] - self.time[0])

    def structure(self, integrator="exact"):
        return Structure.modal(self.frequencies, self.masses, self.damping, integrator)

    def identification_data(self, until=None):
        """(u, y): the motion from its last sample at rest (up to time `until`, s, if given), and the
        loads less the steady ones there."""
        moving = np.flatnonzero(np.any(self.q != 0.0, axis=1))
        if len(moving) == 0:
            raise ValueError(f"{self.path}: the modal coordinates never move (forced.signal none?)")
        first = moving[0] - 1
        if first < 0:
            raise ValueError(f"{self.path}: the motion starts at the first row; no steady loads to "
                             f"take off (set forced.start to at least two time steps)")
        last = len(self.time) if until is None else int(np.searchsorted(self.time, until, side="right"))
        if last - first < 20:
            raise ValueError(f"{self.path}: under 20 samples of motion before {until} s")
        return self.q[first:last], self.Q[first:last] - self.Q[first]


def read_forced_motion(path):
    """The record of a forced-motion.csv (the history readers of analysis.py and modal.py)."""
    frequencies = comment_values(path, "frequencies_hz")
    if not frequencies:
        raise ValueError(f"{path}: no '# frequencies_hz:' line (the structure's modes)")
    time, q, qs = read_columns(path, ["q*"], after=-np.inf)
    _, Q, _ = read_columns(path, ["Q" + name[1:] for name in qs], after=-np.inf)
    if len(time) < 3:
        raise ValueError(f"{path}: no forced-motion rows (is it structure-modal's forced-motion.csv?)")
    steps = np.diff(time)
    if np.ptp(steps) > 1e-6 * steps.mean():
        raise ValueError(f"{path}: the rows are not evenly spaced in time (one row per window expected)")
    n = len(qs)
    extra = {key: comment_values(path, key) for key in ("generalized_masses", "damping_ratios")}
    for key, values in extra.items():
        if values is not None and len(values) != n:
            raise ValueError(f"{path}: '# {key}:' has {len(values)} values for {n} modes")
    return ForcedRecord(path, time, q, Q, frequencies[:n], extra["generalized_masses"], extra["damping_ratios"],
                        [name[1:] for name in qs])
