#!/usr/bin/python3
"""The Isogai case-A flutter boundary: one automated flutter search per Mach number.

    flutter_boundary.py [--mach 0.70 0.825 ...] [--mesh thesis] [--jobs 2] [--workdir runs]
    flutter_boundary.py --plot-only results/boundary-warm-start.csv --output images/flutter-boundary.png
    flutter_boundary.py --keep results/boundary    # also copy the table, the plot and each search's runs

Each search (tools/flutter/tether-flutter search) starts without the answer — from Possio's linear
flat-plate flutter point up to M 0.8, from the previous Mach number's answer above — and keeps every run
in WORKDIR/M<mach>/, so an interrupted boundary resumes. Writes WORKDIR/boundary.csv and
WORKDIR/flutter-boundary.png (with the thesis' points and linear flat-plate theory, Possio's,
up to M 0.8: tools/flutter/possio.py).
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
FLUTTER = os.path.join(HERE, "..", "..", "tools", "flutter", "tether-flutter")
MACH = (0.70, 0.75, 0.80, 0.825, 0.85, 0.875, 0.88, 0.89, 0.90)
# Where linear theory is a fair first guess (Possio's flat plate); above it each search starts
# from the previous Mach number's answer.
LINEAR_START_UP_TO = 0.8
THESIS = [(0.70, 1.23), (0.825, 0.682), (0.875, 0.52)]
from isogai_case import RELEASE, SECTION  # noqa: E402  (Isogai case A)
LINEAR_MACH = (0.6, 0.65, 0.7, 0.75, 0.8)


def linear_boundary():
    """Possio's flat-plate flutter points (tools/flutter/possio.py), 100 panels: ~0.1 % in V*."""
    from tether_flutter import possio

    return [(m, possio.flutter_point(m, panels=100, samples=80, k_max=0.5, k_min=0.05, **SECTION)["vstar"])
            for m in LINEAR_MACH]


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = sorted(rows)
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-", label="Tether (Euler, automated search)")
    linear = linear_boundary()
    ax.plot([m for m, _ in linear], [v for _, v in linear], "--", color="0.4",
            label="linear theory, flat plate (Possio)")
    ax.errorbar([m for m, _ in THESIS], [v for _, v in THESIS], yerr=[0.1 * v for _, v in THESIS], fmt="s",
                mfc="none", ms=9, capsize=4, label="Zheng 2005 (thesis), ±10 % (the acceptance band)")
    ax.set_xlabel("Mach number")
    ax.set_ylabel("flutter speed index V*")
    ax.set_title("Isogai case A, NACA 64A010: transonic dip")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, nargs="+", default=list(MACH))
    p.add_argument("--mesh", default="thesis", choices=["thesis", "coarse"])
    p.add_argument("--periods", type=float, default=10)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--workdir", default=os.path.join(HERE, "runs"))
    p.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"), help="Tether build folder")
    p.add_argument("--plot-only", metavar="CSV", help="only plot a boundary.csv this script wrote before")
    p.add_argument("--output", default=None, help="the plot's path (default WORKDIR/flutter-boundary.png)")
    p.add_argument("--extra", default="", help="more isogai_case.py options, e.g. '--acceleration iqn-ils'")
    p.add_argument("--keep", metavar="DIR", help="copy boundary.csv, the plot, and per Mach number the search's "
                                                 "results.json and flutter.json there (e.g. results/boundary)")
    args = p.parse_args()
    if args.plot_only:
        with open(args.plot_only) as f:
            rows = [(float(r["mach"]), float(r["flutter_vstar"])) for r in csv.DictReader(f)]
        output = args.output or os.path.join(os.path.dirname(os.path.abspath(args.plot_only)), "flutter-boundary.png")
        plot(rows, output)
        print(f"wrote {output}")
        return
    rows = []
    begin = time.time()
    previous = None
    for mach in sorted(args.mach):
        # The start, without the answer: Possio's flat-plate flutter point (100 panels) up to
        # M 0.8, the previous Mach number's Euler answer above; the search brackets from there.
        if mach <= LINEAR_START_UP_TO or previous is None:
            from tether_flutter import possio
            start = possio.flutter_point(min(mach, LINEAR_START_UP_TO), panels=100, samples=80, k_max=0.5,
                                         k_min=0.05, **SECTION)["vstar"]
            how = f"Possio's flat plate at M {min(mach, LINEAR_START_UP_TO):g}"
        else:
            start = previous
            how = "the previous Mach number's flutter V*"
        work = os.path.join(args.workdir, f"M{mach:.3f}")
        runner = (f"{os.path.join(HERE, 'isogai_case.py')} --mach {mach} --vstar {{vstar}} --out {{dir}} "
                  f"--mesh {args.mesh} --periods {args.periods} --build {os.path.abspath(args.build)} {args.extra}")
        started = time.time()
        print(f"M {mach}: the search starts at V* {start:.4f}", flush=True)
        code = subprocess.call([FLUTTER, "search", "--runner", runner, "--estimate", f"{start:.6f}", "--factor", "1.1",
                                "--workdir", work, "--after", str(RELEASE), "--jobs", str(args.jobs)])
        if code != 0:
            sys.exit(f"flutter search at M {mach} failed (exit {code}); its runs are in {work}")
        with open(os.path.join(work, "flutter.json")) as f:
            result = json.load(f)
        rows.append({"mach": mach, "flutter_vstar": result["flutter_vstar"], "frequency_hz": result["frequency_hz"],
                     "runs": result["runs"], "seconds": round(time.time() - started, 1),
                     "band_low": result["band"][0], "band_high": result["band"][1],
                     "bracket_low": result["bracket"][0], "bracket_high": result["bracket"][1],
                     "crossings": len(result["crossings"]), "start": round(start, 6), "start_from": how,
                     "unconverged_flow_steps": result.get("unconverged_flow_steps", ""),
                     "newton_fallbacks": result.get("newton_fallbacks", ""),
                     "estimators_disagree_at": " ".join(f"{v:.4f}" for v in result.get("estimators_disagree_at", []))})
        previous = result["flutter_vstar"]
        print(f"M {mach}: flutter V* {result['flutter_vstar']:.4f}, {result['frequency_hz']:.2f} Hz, "
              f"{result['runs']} runs, {time.time() - started:.0f} s", flush=True)
    with open(os.path.join(args.workdir, "boundary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    picture = args.output or os.path.join(args.workdir, "flutter-boundary.png")
    plot([(r["mach"], r["flutter_vstar"]) for r in rows], picture)
    print(f"boundary: {len(rows)} Mach numbers in {time.time() - begin:.0f} s; "
          f"{args.workdir}/boundary.csv, {picture}")
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        shutil.copy(os.path.join(args.workdir, "boundary.csv"), args.keep)
        shutil.copy(picture, args.keep)
        for r in rows:
            for name in ("results.json", "flutter.json"):
                shutil.copy(os.path.join(args.workdir, f"M{r['mach']:.3f}", name),
                            os.path.join(args.keep, f"M{r['mach']:.3f}-{name}"))
        print(f"boundary: kept in {args.keep}")


if __name__ == "__main__":
    main()
