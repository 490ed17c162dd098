"""Forced-motion records (structure-modal's forced-motion.csv) as identification data.

A file holds `# frequencies_hz:`, `# generalized_masses:` and `# damping_ratios:` comment lines,
then time, q<n>... (the prescribed modal coordinates) and Q<n>... (the generalized aerodynamic
forces answering them), one row per coupling window. The record used starts at the last row
before the motion (the steady flow's loads there are the baseline taken off every Q).
"""
import csv

import numpy as np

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


def _numbers(line, key, path):
    try:
        return [float(x) for x in line.split(":", 1)[1].split()]
    except ValueError:
        raise ValueError(f"{path}: the '# {key}:' line holds a value that is not a number: {line.strip()}")


def read_forced_motion(path):
    meta, rows, header = {}, [], None
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if line.startswith("#"):
                key = line[1:].split(":", 1)[0].strip()
                if key in ("frequencies_hz", "generalized_masses", "damping_ratios"):
                    meta[key] = _numbers(line, key, path)
                continue
            if header is None:
                header = next(csv.reader([line]))
                continue
            if line.strip():
                try:
                    rows.append([float(x) for x in line.split(",")])
                except ValueError:
                    raise ValueError(f"{path}:{number}: not a row of numbers: {line.strip()[:60]}")
    if header is None or not rows:
        raise ValueError(f"{path}: no forced-motion rows (is it structure-modal's forced-motion.csv?)")
    qs = [i for i, name in enumerate(header) if name.startswith("q")]
    Qs = [i for i, name in enumerate(header) if name.startswith("Q")]
    if header[0] != "time" or not qs or len(qs) != len(Qs):
        raise ValueError(f"{path}: the header must be time,q<n>...,Q<n>... (got {','.join(header)})")
    if "frequencies_hz" not in meta:
        raise ValueError(f"{path}: no '# frequencies_hz:' line (the structure's modes)")
    data = np.array([r for r in rows if len(r) == len(header)])  # a cut-off last row is dropped
    time = data[:, 0]
    steps = np.diff(time)
    if len(steps) < 2 or np.ptp(steps) > 1e-6 * steps.mean():
        raise ValueError(f"{path}: the rows are not evenly spaced in time (one row per window expected)")
    n = len(qs)
    for key in ("generalized_masses", "damping_ratios"):
        if key in meta and len(meta[key]) != n:
            raise ValueError(f"{path}: '# {key}:' has {len(meta[key])} values for {n} modes")
    return ForcedRecord(path, time, data[:, qs], data[:, Qs], meta["frequencies_hz"][:n],
                        meta.get("generalized_masses"), meta.get("damping_ratios"),
                        [header[i][1:] for i in qs])
