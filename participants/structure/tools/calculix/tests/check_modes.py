#!/usr/bin/env python3
"""CalculiX against the native plate solver on the same geometry (issue #10, tests).

Writes the AGARD 445.6 plate with quadrilaterals (make-agard-plate --quads --material spain),
computes its modes with the native FE solver (structure-plate, analysis = modes) and with
CalculiX through the adapter (calculix-modes, S8R), and compares modes 1-4: frequencies within
--tolerance (2 %), shapes by MAC of the displacements and of the rotations (CalculiX gives no
rotations: the adapter derives them from the shape slopes) and the scale of the mass-normalized
shapes. Prints the table and exits 1 on a miss.

    check_modes.py --build BUILD --workdir DIR [--chordwise 24 --spanwise 40] [--element S8R]
"""
import argparse
import os
import shutil
import subprocess
import sys

import numpy as np


def read_mode_table(path):
    """Frequencies and the (points x columns) table of a tether-modes CSV file."""
    lines = [l.strip() for l in open(path) if l.strip() and not l.startswith("#")]
    header, rows, i = {}, None, 0
    while i < len(lines):
        fields = [f.strip() for f in lines[i].split(",")]
        if fields[0] == "x":
            count = int(header["points"][0])
            rows = np.array([[float(v) for v in lines[i + 1 + k].split(",")] for k in range(count)])
            i += 1 + count
            continue
        header[fields[0]] = fields[1:]
        i += 1
    return np.array(header["frequency_hz"], float), rows, header["rotations"][0] == "yes"


def mac(a, b):
    return (a @ b) ** 2 / ((a @ a) * (b @ b))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--build", required=True)
    p.add_argument("--workdir", required=True)
    p.add_argument("--chordwise", type=int, default=24)
    p.add_argument("--spanwise", type=int, default=40)
    p.add_argument("--element", default="S8R", choices=["S8R", "S4"])
    p.add_argument("--tolerance", type=float, default=0.02, help="relative, on the frequencies")
    p.add_argument("--modes", type=int, default=4, help="modes compared")
    args = p.parse_args()
    build, work = os.path.abspath(args.build), os.path.abspath(args.workdir)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    structure = os.path.join(build, "participants", "structure")
    plate = os.path.join(work, "plate.bdf")
    subprocess.run([os.path.join(build, "tutorials", "agard-445.6", "plate-model", "make-agard-plate"), "--chordwise", str(args.chordwise),
                    "--spanwise", str(args.spanwise), "--quads", "--material", "spain", plate],
                   check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(work, "native.in"), "w") as f:
        f.write(f"model.file = {plate}\nanalysis = modes\nmodes.count = 6\n"
                f"output.directory = {work}/native\n")
    subprocess.run([os.path.join(structure, "structure-plate"), os.path.join(work, "native.in")],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run([os.path.join(build, "participants", "structure", "tools", "calculix", "calculix-modes"), "--plate", plate,
                    "--out", os.path.join(work, "calculix"), "--element", args.element, "--modes", "6"],
                   check=True)

    f_native, native, _ = read_mode_table(os.path.join(work, "native", "modes.csv"))
    f_ccx, ccx, rotations = read_mode_table(os.path.join(work, "calculix", "modes.csv"))
    if not rotations or native.shape != ccx.shape:
        print("the CalculiX mode table has no rotations or another size than the native one")
        return 1
    failures = 0
    print(f"AGARD plate {args.chordwise} x {args.spanwise} quadrilaterals, CalculiX {args.element}:")
    print(" mode   native Hz   CalculiX Hz   error    MAC(u)   MAC(rot)   |u| ratio")
    for m in range(args.modes):
        cols = slice(3 + 6 * m, 9 + 6 * m)
        u_n, r_n = native[:, cols][:, :3].ravel(), native[:, cols][:, 3:].ravel()
        u_c, r_c = ccx[:, cols][:, :3].ravel(), ccx[:, cols][:, 3:].ravel()
        error = f_ccx[m] / f_native[m] - 1
        mac_u, mac_r = mac(u_n, u_c), mac(r_n, r_c)
        scale = np.linalg.norm(u_c) / np.linalg.norm(u_n)
        ok = abs(error) <= args.tolerance and mac_u > 0.99 and mac_r > 0.98 and abs(scale - 1) < 0.02
        failures += not ok
        print(f" {m + 1:4d}   {f_native[m]:9.4f}   {f_ccx[m]:11.4f}   {100 * error:+5.2f} %   "
              f"{mac_u:.4f}   {mac_r:.4f}     {scale:.4f}   {'ok' if ok else 'MISS'}")
    print(f"{failures} mode(s) outside: frequency {100 * args.tolerance:g} %, MAC(u) 0.99, "
          f"MAC(rot) 0.98, scale 2 %")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
