#!/usr/bin/python3
"""Damping against V* at M 0.3: the Euler runs of results/low-mach-theodorsen.csv over linear theory.

    plot_low_mach.py [OUT.png]        (default images/low-mach-theodorsen.png)

Theodorsen's loads as in tools/flutter/theodorsen.py; the dashed curve scales their circulatory part
by Prandtl-Glauert's 1/beta at M 0.3, the first compressibility correction.
"""
import csv
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
from tether_flutter import theodorsen  # noqa: E402

from isogai_case import SECTION  # noqa: E402  (Isogai case A)


def theory(vstars, circulation_factor):
    return [theodorsen.least_damping(v, circulation_factor=circulation_factor, **SECTION)[0] for v in vstars]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "images", "low-mach-theodorsen.png")
    with open(os.path.join(HERE, "results", "low-mach-theodorsen.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    v = np.linspace(1.9, 2.5, 121)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(v, theory(v, 1.0), "-", label="Theodorsen (incompressible thin airfoil)")
    ax.plot(v, theory(v, 1 / math.sqrt(1 - 0.3 ** 2)), "--", label="Theodorsen, circulation × 1/β (M 0.3)")
    ax.plot([float(r["vstar"]) for r in rows], [float(r["zeta_pencil"]) for r in rows], "o", ms=8,
            label="Tether Euler, M 0.3 (thesis mesh)")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("speed index V*")
    ax.set_ylabel("damping ratio ζ of the least damped mode")
    ax.set_title("Isogai case A at low Mach number: Euler coupling against linear theory")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
