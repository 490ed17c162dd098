#!/usr/bin/python3
"""The AGARD tutorial's pipeline end to end, small (ctest tutorial.agard_smoke): a very coarse
Gmsh mesh, the steady flow, three coupled time windows with the plate (node-to-element with
rotations, IQN-ILS), three with Yates' modes (plate spline) and three with CalculiX's modes of
the quadrilateral plate (make-agard-plate --quads, calculix-modes; node-to-element). Asserts that every run finishes,
writes a history row per window, and that the pulse moved the tip — not physics, plumbing.

    smoke_check.py --build BUILD --workdir DIR
"""
import argparse
import csv
import math
import os
import subprocess
import sys

from make_mesh import fresh_workdir_with_mesh

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", required=True)
    p.add_argument("--workdir", required=True)
    args = p.parse_args()
    mesh = fresh_workdir_with_mesh(args.workdir, "smoke")
    failures = []
    ccx = os.path.join(args.workdir, "calculix")
    plate = os.path.join(ccx, "plate-quads.bdf")
    os.makedirs(ccx)
    subprocess.run([os.path.join(args.build, "tutorials", "agard-445.6", "plate-model", "make-agard-plate"), "--quads",
                    "--material", "spain", plate], check=True, stdout=subprocess.DEVNULL, timeout=60)
    subprocess.run([os.path.join(args.build, "participants", "structure", "tools", "calculix", "calculix-modes"), "--plate", plate,
                    "--out", ccx, "--modes", "4"], check=True, stdout=subprocess.DEVNULL, timeout=120)
    for structure, column in (("plate", "w_240"), ("modal", "uz"), ("calculix", "uz")):
        out = os.path.join(args.workdir, structure)
        extra = ["--modes-file", os.path.join(ccx, "modes.csv")] if structure == "calculix" else []
        run = subprocess.run([sys.executable, os.path.join(HERE, "agard_case.py"), "--vstar", "0.45", "--out", out,
                              "--mesh-file", mesh, "--structure", structure, "--duration", "0.006",
                              "--impulse-duration", "0.006", "--build", args.build, "--timeout", "240", *extra],
                             capture_output=True, text=True, timeout=300)
        if run.returncode != 0:
            failures.append(f"{structure}: exit {run.returncode}\n{run.stdout[-3000:]}{run.stderr[-2000:]}")
            continue
        with open(os.path.join(out, "structure-output", "history.csv")) as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        tip = [float(r[column]) for r in rows]
        print(f"[agard smoke] {structure}: {len(rows)} history rows, tip {column} {tip}")
        if len(rows) != 4:
            failures.append(f"{structure}: {len(rows)} history rows, expected 4 (t = 0 and 3 windows)")
        if not all(math.isfinite(w) for w in tip) or max(abs(w) for w in tip) < 1e-7:
            failures.append(f"{structure}: the tip did not move (or NaN): {tip}")
    if failures:
        sys.exit("\n".join(failures))
    print("[agard smoke] passed")


if __name__ == "__main__":
    main()
