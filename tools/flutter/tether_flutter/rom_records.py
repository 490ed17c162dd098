"""Forced-motion records (structure-modal's or structure-typical-section's forced-motion.csv) as
identification data.

A file holds the structure in comment lines — modes (`# frequencies_hz:`, `# generalized_masses:`,
`# damping_ratios:`) or full matrices in the coordinates (`# mass_matrix:`, `# stiffness_matrix:`,
`# damping_matrix:`, row-major: the typical section's h and alpha) — then time, q<n>... (the
prescribed coordinates) and Q<n>... (the generalized aerodynamic forces answering them), one row
per coupling window. The record used starts at the last row
before the motion (the steady flow's loads there are the baseline taken off every Q).
"""
import numpy as np

from .analysis import comment_values
from .modal import read_columns
from .rom_flutter import Structure


class ForcedRecord:
    def __init__(self, path, time, q, Q, structure_of, labels):
        """structure_of(integrator) -> rom_flutter.Structure of the record's coordinates."""
        self.path, self.time, self.q, self.Q = path, time, q, Q
        self._structure_of, self.labels = structure_of, labels
        self.frequencies = self.structure().frequencies_hz()  # undamped-structure frequencies, Hz

    @property
    def dt(self):
        return float(self.time[1] - self.time[0])

    def structure(self, integrator="exact"):
        return self._structure_of(integrator)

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


def _matrices(path, n):
    """(M, K, C) from the '# mass_matrix:' ... lines, or None without them."""
    values = {key: comment_values(path, key) for key in ("mass_matrix", "stiffness_matrix", "damping_matrix")}
    if values["mass_matrix"] is None:
        return None
    out = []
    for key, numbers in values.items():
        if numbers is None:
            if key == "damping_matrix":
                out.append(np.zeros((n, n)))
                continue
            raise ValueError(f"{path}: '# mass_matrix:' without '# {key}:'")
        if len(numbers) != n * n:
            raise ValueError(f"{path}: '# {key}:' has {len(numbers)} values; {n} coordinates need {n * n}")
        out.append(np.array(numbers).reshape(n, n))
    return out


def read_forced_motion(path):
    """The record of a forced-motion.csv (the history readers of analysis.py and modal.py)."""
    time, q, qs = read_columns(path, ["q*"], after=-np.inf)
    _, Q, _ = read_columns(path, ["Q" + name[1:] for name in qs], after=-np.inf)
    if len(time) < 3:
        raise ValueError(f"{path}: no forced-motion rows (is it structure-modal's forced-motion.csv?)")
    steps = np.diff(time)
    if np.ptp(steps) > 1e-6 * steps.mean():
        raise ValueError(f"{path}: the rows are not evenly spaced in time (one row per window expected)")
    n = len(qs)
    labels = [name[1:] for name in qs]
    matrices = _matrices(path, n)
    if matrices is not None:
        return ForcedRecord(path, time, q, Q, lambda integrator: Structure(*matrices[:2], matrices[2], integrator),
                            labels)
    frequencies = comment_values(path, "frequencies_hz")
    if not frequencies:
        raise ValueError(f"{path}: neither '# frequencies_hz:' (the structure's modes) nor '# mass_matrix:' "
                         f"(its matrices) before the header")
    extra = {key: comment_values(path, key) for key in ("generalized_masses", "damping_ratios")}
    for key, values in extra.items():
        if values is not None and len(values) != n:
            raise ValueError(f"{path}: '# {key}:' has {len(values)} values for {n} modes")
    return ForcedRecord(path, time, q, Q, lambda integrator: Structure.modal(
        frequencies[:n], extra["generalized_masses"], extra["damping_ratios"], integrator), labels)
