#!/usr/bin/python3
"""Checks of the damping estimators on signals of known damping (run by ctest)."""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

from tether_flutter.damping import damping, log_decrement, read_history


def signal(zeta, frequency, dt=1e-3, periods=8, second=None):
    t = np.arange(0, periods / frequency, dt)
    w = 2 * math.pi * frequency
    x = np.exp(-zeta * w * t) * np.cos(w * math.sqrt(1 - zeta ** 2) * t)
    if second:  # a weaker, faster second mode
        z2, f2, a2 = second
        w2 = 2 * math.pi * f2
        x = x + a2 * np.exp(-z2 * w2 * t) * np.cos(w2 * t + 0.3)
    return t, x


def main():
    failures = []
    for zeta in (0.02, 0.005, 0.0, -0.01):
        t, x = signal(zeta, 12.0)
        r = damping(t, x)
        print(f"zeta {zeta:+.4f}: pencil {r['zeta']:+.6f}, log-dec {r['log_decrement_zeta']:+.6f}, f {r['frequency']:.4f} Hz")
        if abs(r["zeta"] - zeta) > 1e-4 or abs(r["frequency"] - 12.0 * math.sqrt(1 - zeta ** 2)) > 1e-3:
            failures.append(f"pencil wrong for zeta {zeta}: {r['zeta']}, {r['frequency']}")
        if abs(r["log_decrement_zeta"] - zeta) > 2e-3:
            failures.append(f"log decrement wrong for zeta {zeta}: {r['log_decrement_zeta']}")
    # A record that starts part-way down a cycle (the fit window after a pulse): its first sample
    # is no peak. Before 2026-12-18 it was taken as one: zeta 0 read as -0.0052 here.
    t = np.arange(0, 0.25, 0.002)
    for zeta in (-0.01, 0.0, 0.02):
        w = 2 * math.pi * 20.0
        x = np.exp(-zeta * w * t) * np.cos(w * math.sqrt(1 - zeta ** 2) * t + 0.5)
        plain = log_decrement(t, x)[0]
        refined = log_decrement(t, x, centre=False, interpolate=True)[0]
        print(f"zeta {zeta:+.4f}, record starting mid-cycle: log-dec {plain:+.6f}, interpolated peaks {refined:+.7f}")
        if abs(plain - zeta) > 2e-4 or abs(refined - zeta) > 1e-6:
            failures.append(f"log decrement of a record starting mid-cycle: {plain}, {refined} for {zeta}")
    # Two modes: the pencil still finds the dominant one.
    t, x = signal(0.01, 10.0, second=(0.05, 60.0, 0.3))
    r = damping(t, x)
    print(f"two modes: pencil {r['zeta']:+.6f} at {r['frequency']:.3f} Hz (expected +0.01 at ~10 Hz)")
    if abs(r["zeta"] - 0.01) > 5e-4 or abs(r["frequency"] - 10.0) > 0.05:
        failures.append(f"two-mode signal: {r['zeta']}, {r['frequency']}")
    # A large, heavily damped transient (zeta 0.9 at 4 Hz: the settling after the excitation)
    # on top of a weakly damped oscillation: the pencil must report the oscillation — the one
    # that carries the energy of the record — not the transient that starts larger.
    t = np.arange(0, 0.12, 0.002)
    x = (np.exp(-0.002 * 2 * math.pi * 20.8 * t) * np.sin(2 * math.pi * 20.8 * t)
         + 8.0 * np.exp(-0.9 * 2 * math.pi * 4.0 * t) * np.cos(2 * math.pi * 4.0 * math.sqrt(1 - 0.81) * t))
    r = damping(t, x, modes=6)
    print(f"settling transient: pencil {r['zeta']:+.6f} at {r['frequency']:.3f} Hz (expected +0.002 at 20.8 Hz)")
    if abs(r["zeta"] - 0.002) > 2e-3 or abs(r["frequency"] - 20.8) > 0.1:
        failures.append(f"settling transient picked: {r['zeta']}, {r['frequency']}")
    # A history with a leading comment line (structure-modal writes the monitored point there).
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "history.csv")
        with open(path, "w") as f:
            f.write("# monitored point 120 at (1, 0.762, 0) m\ntime,q1,uz\n0,0,0\n0.1,1,2\n0.2,3,4\n")
        t, x = read_history(path, "uz", after=0.05, time_column="time")
        print(f"history with a comment line: t {list(t)}, uz {list(x)}")
        if list(t) != [0.1, 0.2] or list(x) != [2.0, 4.0]:
            failures.append(f"read_history with a comment line: {list(t)}, {list(x)}")
    # The command line's default time column: t for one signal, time for modal coordinates.
    with tempfile.TemporaryDirectory() as folder:
        t = np.arange(0, 1.0, 0.002)
        decaying = np.exp(-0.01 * 2 * math.pi * 10 * t) * np.cos(2 * math.pi * 10 * t)
        for name, header, extra in (("section.csv", "t,alpha", ["--column", "alpha"]),
                                    ("modal-history.csv", "# frequencies_hz: 10\ntime,q1", ["--modal", "q*"])):
            path = os.path.join(folder, name)
            with open(path, "w") as f:
                f.write(header + "\n" + "".join(f"{a},{b}\n" for a, b in zip(t, decaying)))
            tool = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tether-flutter")
            run = subprocess.run([sys.executable, tool, "damping", path] + extra, capture_output=True, text=True)
            zeta = json.loads(run.stdout)["zeta"] if run.returncode == 0 else math.nan
            print(f"tether-flutter damping {name} {' '.join(extra)}: zeta {zeta:+.5f} (expected +0.01)")
            if not abs(zeta - 0.01) < 1e-3:
                failures.append(f"command line on {name}: exit {run.returncode}, {run.stderr[-300:]}")
    if failures:
        sys.exit("\n".join(failures))
    print("damping estimators: all checks passed")


if __name__ == "__main__":
    main()
