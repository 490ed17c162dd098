#!/usr/bin/python3
"""The steady lift of the AGARD 445.6 wing at alpha = 1 deg per mesh and flux, against the
vortex lattice: the measurement that chose the JST flux (README, "Steady lift against a vortex
lattice: why JST").

    steady_lift.py [--meshes quick fine] [--build ../../build] [--out results/steady-lift.csv]

Each variant is one steady flow-solver run (`run.mode = steady`, M 0.499, alpha 1 deg, residual
drop 1e-8 or 500 iterations); CL_alpha = CL / (1 deg), the centre of pressure x = -CM l_ref / CL
(moment about the root leading edge, l_ref = b_s), CD as the solver reports it (inviscid theory:
about CL^2 / (pi A) = 0.0003 at this lift). The lattice is vortex_lattice.py's 20 x 60.
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import time

import make_mesh
import vortex_lattice

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
MACH, ALPHA_DEG = 0.499, 1.0
VARIANTS = (("roe", "van-albada"), ("roe", "venkatakrishnan"), ("jst", None))
REPORT = re.compile(r"steady: (\w[\w ]*?) after (\d+) iterations \(log10 drop ([-\d.]+)\).*CL ([-\d.e]+) "
                    r"CD ([-\d.e]+) CM ([-\d.e]+)")


def flow_input(mesh, flux, limiter, folder):
    lines = [f"mesh.file = {mesh}", "boundary.wing = wall", "boundary.symmetry = symmetry",
             "boundary.farfield = farfield", f"flow.mach = {MACH}", f"flow.alpha = {ALPHA_DEG}",
             f"scheme.flux = {flux}", "reference.length = 0.27935", "reference.area = 0.3534",
             "reference.moment_centre = 0 0 0", "steady.residual_drop = 1e-8", "steady.max_iterations = 500",
             "steady.print_every = 50", "run.mode = steady", f"output.directory = {folder}/fluid-output"]
    if limiter:
        lines.append(f"scheme.limiter = {limiter}")
    return "\n".join(lines) + "\n"


def run(build, mesh_file, flux, limiter, folder):
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "fluid.in")
    with open(path, "w") as f:
        f.write(flow_input(mesh_file, flux, limiter, folder))
    started = time.time()
    out = subprocess.run([os.path.join(build, "participants", "flow", "flow-solver"), path], capture_output=True,
                         text=True, timeout=3600)
    with open(os.path.join(folder, "flow.log"), "w") as f:
        f.write(out.stdout + out.stderr)
    match = REPORT.search(out.stdout + out.stderr)
    if out.returncode != 0 or not match:
        sys.exit(f"steady_lift: the flow solver failed in {folder} (exit {out.returncode}); see flow.log")
    status, iterations, drop, cl, cd, cm = match.groups()
    return {"converged": status == "converged", "iterations": int(iterations), "log10_drop": float(drop), "cl": float(cl), "cd": float(cd),
            "cm": float(cm), "seconds": round(time.time() - started, 1)}


def write_table(path, rows):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as f:
        f.write(f"# steady_lift.py, M {MACH}, alpha {ALPHA_DEG} deg\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0]))  # the first row is a flow run's: every column
        w.writeheader()
        w.writerows(rows)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--meshes", nargs="+", default=["quick", "fine"], choices=["coarse", "quick", "fine"])
    p.add_argument("--mesh-dir", default=os.path.join(HERE, "mesh"))
    p.add_argument("--workdir", default=os.path.join(HERE, "runs", "steady-lift"))
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--out", default=os.path.join(HERE, "results", "steady-lift.csv"))
    args = p.parse_args()
    build = os.path.abspath(args.build)
    lattice_cl, lattice_xcp = vortex_lattice.solve(MACH, 20, 60)
    lattice_row = {"mesh": "vortex lattice 20x60", "flux": "", "limiter": "", "cl_alpha": round(lattice_cl, 4),
                   "against_lattice_percent": 0.0, "x_cp_m": round(lattice_xcp, 4)}
    rows = []
    for size in args.meshes:
        mesh = os.path.join(os.path.abspath(args.mesh_dir), f"agard-{size}.msh")
        if not os.path.exists(mesh):
            subprocess.run([sys.executable, make_mesh.__file__, "--size", size, "--out", os.path.dirname(mesh)],
                           check=True)
        for flux, limiter in VARIANTS:
            name = f"{size}-{flux}" + (f"-{limiter}" if limiter else "")
            result = run(build, mesh, flux, limiter, os.path.join(os.path.abspath(args.workdir), name))
            cl_alpha = result["cl"] / math.radians(ALPHA_DEG)
            row = {"mesh": size, "flux": flux, "limiter": limiter or "", "cl_alpha": round(cl_alpha, 4),
                   "against_lattice_percent": round(100 * (cl_alpha / lattice_cl - 1), 2),
                   "x_cp_m": round(-result["cm"] * vortex_lattice.B_S / result["cl"], 4), **result}
            rows.append(row)
            print(f"steady_lift: {name}: CL_alpha {cl_alpha:.4f} /rad ({row['against_lattice_percent']:+.1f} % "
                  f"against the lattice's {lattice_cl:.4f}), x_cp {row['x_cp_m']:.4f} m, CD {result['cd']:.5f}, "
                  f"{result['iterations']} iterations (drop {result['log10_drop']}), {result['seconds']} s", flush=True)
            write_table(args.out, rows + [lattice_row])  # after every variant: a long fine run loses nothing
    print(f"steady_lift: {args.out}")


if __name__ == "__main__":
    main()
