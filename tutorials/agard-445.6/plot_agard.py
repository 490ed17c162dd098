#!/usr/bin/python3
"""Plots of one AGARD 445.6 flutter search (agard_flutter.py):

    plot_agard.py WORKDIR --mach 0.499 [--structure plate|modal|calculix]

  WORKDIR/vg-vf.png        V-g and V-f: every aeroelastic mode's damping ratio (with its band)
                           and frequency against V*, modes followed by shape from run to run
                           (tether_flutter.tracking); at M 0.499 the experiment's flutter point
  WORKDIR/tip-response.png tip leading- and trailing-edge displacement of the runs on both sides
                           of the flutter point (damped and divergent)
  WORKDIR/steady-cp.png    steady Cp at the span stations y = 0.2, 0.4 and 0.6 m (the thesis'
                           fig. 5-8 labels them z = 0.2, 0.4, 0.6; read here as metres from the
                           root, i.e. 26, 52 and 79 % of the 0.762 m semi-span), upper and lower
                           surface as lines
Needs Debian's python3-matplotlib.
"""
import argparse
import csv
import json
import os

import experiment
from tether_flutter import tracking

ROOT_CHORD, TIP_CHORD, SEMISPAN, TIP_LE = 0.5587, 0.3682, 0.762, 0.8094


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def vg_vf(plt, results, mach, path):
    fig, (ag, af) = plt.subplots(2, 1, figsize=(7, 7.5), sharex=True)
    for branch in tracking.branches(results):
        if len(branch["points"]) < 2:
            continue
        v = [p[0] for p in branch["points"]]
        z = [p[1]["zeta"] for p in branch["points"]]
        low = [p[1]["zeta_band"][0] for p in branch["points"]]
        high = [p[1]["zeta_band"][1] for p in branch["points"]]
        line, = ag.plot(v, z, "o-", ms=4, label=branch["name"])
        ag.fill_between(v, low, high, color=line.get_color(), alpha=0.2)
        af.plot(v, [p[1]["frequency"] for p in branch["points"]], "o-", ms=4, color=line.get_color())
    ag.axhline(0, color="k", lw=0.8)
    if abs(mach - 0.499) < 5e-4:
        for ax in (ag, af):
            ax.axvline(experiment.VSTAR_0499, color="g", ls="--", label="experiment (Yates)" if ax is ag else None)
        af.plot([experiment.VSTAR_0499], [experiment.FREQUENCY_RATIO_0499 * experiment.OMEGA_ALPHA / 6.283185307],
                "g*", ms=12)
    ag.set_ylabel("damping ratio ζ (band: fit windows, orders)")
    af.set_ylabel("frequency [Hz]")
    af.set_xlabel("speed index V*")
    ag.set_title(f"AGARD 445.6 weakened, M {mach:g}: V-g and V-f")
    for ax in (ag, af):
        ax.grid(True, alpha=0.3)
    ag.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def tip_response(plt, results, plate, mach, path):
    damped = [r for r in results if r["zeta"] > 0]
    divergent = [r for r in results if r["zeta"] <= 0]
    chosen = ([damped[-1]] if damped else []) + ([divergent[0]] if divergent else [])
    if not chosen:
        return False
    fig, axes = plt.subplots(len(chosen), 1, figsize=(7, 3 * len(chosen)), squeeze=False)
    for ax, r in zip(axes[:, 0], chosen):
        h = columns(os.path.join(r["folder"], "structure-output", "history.csv"))
        if plate:
            ax.plot(h["time"], [1e3 * w for w in h["w_229"]], label="tip leading edge")
            ax.plot(h["time"], [1e3 * w for w in h["w_240"]], label="tip trailing edge")
        else:
            ax.plot(h["time"], [1e3 * w for w in h["uz"]], label="tip trailing edge")
        ax.set_title(f"M {mach:g}, V* = {r['vstar']:.4f}: ζ {r['zeta']:+.4f} ({r['mode']}), {r['frequency']:.1f} Hz")
        ax.set_ylabel("w [mm]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return True


def steady_cp(plt, folder, mach, path):
    """Cp along the chord at three stations; the steady flow does not depend on V* (the density
    only scales it), so the first run's serves."""
    cp_file = os.path.join(folder, "fluid-output", "steady-cp-wing.csv")
    if not os.path.exists(cp_file):
        return False
    cp = columns(cp_file)
    fig, axes = plt.subplots(1, 3, figsize=(12, 4), sharey=True)
    for ax, station in zip(axes, (0.2, 0.4, 0.6)):
        le = TIP_LE * station / SEMISPAN
        chord = ROOT_CHORD + (TIP_CHORD - ROOT_CHORD) * station / SEMISPAN
        for surface, name in ((1, "upper"), (0, "lower")):
            pts = sorted(((x - le) / chord, c) for x, y, c, u in zip(cp["x"], cp["y"], cp["Cp"], cp["upper"])
                         if abs(y - station) < 0.012 and int(u) == surface)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", lw=1.2, label=name)
        ax.set_title(f"y = {station:.1f} m ({100 * station / SEMISPAN:.0f} % span)")
        ax.set_xlabel("x/c")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("Cp")
    axes[0].invert_yaxis()
    axes[0].legend()
    fig.suptitle(f"AGARD 445.6, M {mach:g}, α = 0: steady Cp (mesh nodes within 12 mm of the station)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return True


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("workdir")
    p.add_argument("--mach", type=float, required=True)
    p.add_argument("--structure", default="plate", choices=["plate", "modal", "calculix"])
    args = p.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(os.path.join(args.workdir, "results.json")) as f:
        results = sorted((r for r in json.load(f).values() if r.get("zeta") is not None), key=lambda r: r["vstar"])
    written = [os.path.join(args.workdir, "vg-vf.png")]
    vg_vf(plt, results, args.mach, written[-1])
    if tip_response(plt, results, args.structure == "plate", args.mach, os.path.join(args.workdir, "tip-response.png")):
        written.append(os.path.join(args.workdir, "tip-response.png"))
    if results and steady_cp(plt, results[0]["folder"], args.mach, os.path.join(args.workdir, "steady-cp.png")):
        written.append(os.path.join(args.workdir, "steady-cp.png"))
    for path in written:
        print("plot: " + path)


if __name__ == "__main__":
    main()
