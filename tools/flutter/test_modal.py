#!/usr/bin/python3
"""Checks of the modal damping estimator on modal coordinates of known modes (run by ctest).

Two aeroelastic modes mixed into three structural channels, with noise: every mode's damping
and frequency, the structural mode it is named after, its band, the second estimator, and a
record too short to separate them."""
import math
import sys

import numpy as np

from tether_flutter.modal import modal_damping

OMEGA = [2 * math.pi * f for f in (9.6, 38.0, 48.0)]  # wind-off modes: the channels' weights


def mode(t, zeta, frequency, amplitude, phase=0.0):
    w = 2 * math.pi * frequency
    return amplitude * np.exp(-zeta * w * t) * np.cos(w * math.sqrt(1 - zeta ** 2) * t + phase)


def record(t, zeta_a, zeta_b, noise=1e-5):
    a = mode(t, zeta_a, 12.0, 1.0)  # mostly the first structural mode
    b = mode(t, zeta_b, 20.0, 0.3, 0.5)  # mostly the second
    q = np.column_stack([a + 0.4 * b, 0.1 * a + b, 0.02 * a + 0.05 * b])
    return q + noise * np.random.default_rng(1).standard_normal(q.shape)


def main():
    failures = []
    t = np.arange(0, 0.25, 0.002)
    for za, zb in ((0.05, -0.01), (0.03, 0.0), (0.08, 0.02)):
        found = modal_damping(t, record(t, za, zb), weights=OMEGA)
        for m in found:
            print(f"zeta {m['zeta']:+.6f} band [{m['zeta_band'][0]:+.6f}, {m['zeta_band'][1]:+.6f}] "
                  f"log-dec {m['log_decrement_zeta'] if m['log_decrement_zeta'] is None else round(m['log_decrement_zeta'], 6)} at {m['frequency']:.3f} Hz, mode {m['structural_mode']}, "
                  f"{m['cycles']:.1f} cycles, disagree {m['estimators_disagree']}")
        if len(found) != 2:
            failures.append(f"{len(found)} modes found for ({za}, {zb}), 2 expected")
            continue
        least, other = found  # least damped first
        for got, zeta, frequency, label in ((least, zb, 20.0, "2"), (other, za, 12.0, "1")):
            exact_f = frequency * math.sqrt(1 - zeta ** 2)
            if abs(got["zeta"] - zeta) > 1e-4 or abs(got["frequency"] - exact_f) > 0.01:
                failures.append(f"mode of zeta {zeta}: {got['zeta']}, {got['frequency']} Hz")
            if got["structural_mode"] != label:
                failures.append(f"mode of zeta {zeta} named {got['structural_mode']}, expected {label}")
            if not got["zeta_band"][0] <= got["zeta"] <= got["zeta_band"][1] or got["uncertainty"] > 1e-4:
                failures.append(f"mode of zeta {zeta}: band {got['zeta_band']}")
            # 12 Hz over 0.25 s: three cycles, two peaks after the first negative excursion — too
            # few for the decrement, which must then say nothing rather than guess.
            if label == "1":
                if got["log_decrement_zeta"] is not None:
                    failures.append(f"mode of zeta {zeta}: a decrement from two peaks")
            elif got["log_decrement_zeta"] is None or abs(got["log_decrement_zeta"] - zeta) > 2e-4:
                failures.append(f"mode of zeta {zeta}: second estimator {got['log_decrement_zeta']}")
            if got["estimators_disagree"]:
                failures.append(f"mode of zeta {zeta}: estimators flagged as disagreeing on a clean record")
    # Noise of 3 % of the weaker mode: the band widens, and still holds the answer.
    noisy = modal_damping(t, record(t, 0.05, -0.01, noise=0.01), weights=OMEGA)
    least = noisy[0]
    print(f"noisy: zeta {least['zeta']:+.5f} band [{least['zeta_band'][0]:+.5f}, {least['zeta_band'][1]:+.5f}], "
          f"mode {least['structural_mode']}")
    if least["structural_mode"] != "2" or abs(least["zeta"] + 0.01) > 2e-3:
        failures.append(f"noisy record: {least['zeta']} (mode {least['structural_mode']})")
    if not least["uncertainty"] > 1e-5:
        failures.append(f"noisy record: no uncertainty reported ({least['uncertainty']})")
    if failures:
        sys.exit("\n".join(failures))
    print("modal damping: all checks passed")


if __name__ == "__main__":
    main()
