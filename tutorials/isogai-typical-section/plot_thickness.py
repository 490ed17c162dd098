#!/usr/bin/python3
"""Flutter V* against the airfoil's thickness: the Euler searches of results/thickness-to-linear.csv,
their quadratic fit continued to zero thickness, and Possio's flat plate (tools/flutter/possio.py).

    plot_thickness.py [OUT.png]        (default images/thickness-to-linear.png)

Prints each Mach number's fit at zero thickness against Possio's value.
"""
import csv
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
from tether_flutter import possio  # noqa: E402

from isogai_case import SECTION  # noqa: E402  (Isogai case A)
THESIS = [(0.70, 0.106, 1.23), (0.825, 0.106, 0.682)]  # the thesis' points, on its 10.6 % thick Ames model


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "images", "thickness-to-linear.png")
    with open(os.path.join(HERE, "results", "thickness-to-linear.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9.5, 4.8))
    for mach in sorted({float(r["mach"]) for r in rows}):
        points = sorted((float(r["thickness"]), float(r["flutter_vstar"])) for r in rows if float(r["mach"]) == mach)
        t, v = np.array(points).T
        linear = possio.flutter_point(mach, **SECTION)["vstar"]
        line = ax.plot(t, v, "o", ms=8, label=f"Tether Euler, M {mach:g}")[0]
        if len(t) >= 3:
            fit = np.polyfit(t, v, 2)
            tt = np.linspace(0, t.max(), 50)
            ax.plot(tt, np.polyval(fit, tt), ":", color=line.get_color())
            print(f"M {mach:g}: quadratic fit at zero thickness V* {np.polyval(fit, 0):.4f}, "
                  f"Possio {linear:.4f} ({100 * (np.polyval(fit, 0) / linear - 1):+.1f} %)")
        ax.plot([0], [linear], "*", ms=14, color=line.get_color(), mec="k",
                label=f"Possio (flat plate), M {mach:g}: {linear:.3f}")
    for mach, thickness, vstar in THESIS:
        ax.errorbar([thickness], [vstar], yerr=[0.1 * vstar], fmt="s", mfc="none", ms=9, capsize=4, color="C3",
                    label="Zheng 2005 (thesis), M 0.70 and 0.825, ±10 %" if mach == THESIS[0][0] else None)
    ax.set_xlabel("thickness ratio t/c (NACA 64A010 ordinates scaled)")
    ax.set_ylabel("flutter speed index V*")
    ax.set_title("Isogai case A: the Euler flutter point tends to linear theory as t/c → 0")
    ax.set_xlim(left=-0.005)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
