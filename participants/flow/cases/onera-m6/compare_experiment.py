#!/usr/bin/python3
"""Compares flow-solver's ONERA M6 wing Cp with Schmitt & Charpin's measurement (AGARD-AR-138 B1,
test 2308; data/schmitt-charpin-test2308-cp.csv). The wing surface of the Gmsh mesh (its "wing"
triangles, matched by coordinates to the rows of steady-cp-wing.csv) is cut by the planes y = eta b
of the seven stations; x/c is local to each station's chord (planform of make_geometry.py).
Prints per station the upper-surface shocks and the RMS of computed minus measured Cp at the taps
(computed Cp interpolated linearly along the cut). A shock is a local maximum of dCp/d(x/c) in
0.1 <= x/c <= 0.9 of at least 3 and at least half the station's steepest, 0.1 chord or more from a
stronger one (a measured rise between neighbouring taps sits at their midpoint); "rear" is the aft
one of them (the lambda's rear shock inboard, the merged shock outboard), "steepest" the strongest.
Writes the table to results/onera-m6-experiment.csv, the figure to docs/validation/. Usage:
  /usr/bin/python3 compare_experiment.py LABEL MESH.msh OUTPUT/steady-cp-wing.csv [LABEL MESH CSV ...]"""
import csv
import math
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
semispan, root, taper = 1.1963, 0.8059, 0.562
tan_le = math.tan(math.radians(30.0))
window = (0.1, 0.9)    # where a shock is looked for (excludes the leading-edge expansion/recovery)
min_slope = 3.0        # dCp/d(x/c) that counts as a shock-like rise


def chord(y):
    return root * (1 - (1 - taper) * y / semispan)


def read_msh_wing(path):
    """Node coordinates and the triangles of the physical surface "wing" of a Gmsh 4.1 ASCII file."""
    lines = open(path).read().split("\n")
    i = lines.index("$PhysicalNames")
    wing_tag = [int(l.split()[1]) for l in lines[i + 2:i + 2 + int(lines[i + 1])]
                if l.split()[0] == "2" and l.split()[2] == '"wing"'][0]
    i = lines.index("$Entities")
    npts, ncurves, nsurf = map(int, lines[i + 1].split()[:3])
    wing_entities = set()
    for l in lines[i + 2 + npts + ncurves:i + 2 + npts + ncurves + nsurf]:
        v = l.split()
        nphys = int(v[7])
        if wing_tag in map(int, v[8:8 + nphys]):
            wing_entities.add(int(v[0]))
    i = lines.index("$Nodes")
    nblocks = int(lines[i + 1].split()[0])
    nodes, j = {}, i + 2
    for _ in range(nblocks):
        n = int(lines[j].split()[3])
        tags = [int(t) for t in lines[j + 1:j + 1 + n]]
        for t, l in zip(tags, lines[j + 1 + n:j + 1 + 2 * n]):
            nodes[t] = tuple(map(float, l.split()[:3]))
        j += 1 + 2 * n
    i = lines.index("$Elements")
    nblocks = int(lines[i + 1].split()[0])
    tris, j = [], i + 2
    for _ in range(nblocks):
        dim, entity, kind, n = map(int, lines[j].split())
        if dim == 2 and kind == 2 and entity in wing_entities:
            tris += [tuple(map(int, l.split()[1:4])) for l in lines[j + 1:j + 1 + n]]
        j += 1 + n
    return nodes, tris


def computed_sections(mesh, cp_csv, etas):
    """{eta: (xc_upper, cp_upper, xc_lower, cp_lower)} cut from the piecewise-linear surface Cp."""
    def key(p):  # coordinates on a 1e-6 m lattice (the solver renumbers nodes, so match by place)
        return tuple(round(float(c) * 1e6) for c in p)

    cp_at = {key((r["x"], r["y"], r["z"])): float(r["Cp"]) for r in csv.DictReader(open(cp_csv))}
    near = [(i, j, k) for i in (0, -1, 1) for j in (0, -1, 1) for k in (0, -1, 1)]
    nodes, tris = read_msh_wing(mesh)
    cp = {}
    for t in {n for tri in tris for n in tri}:
        k = key(nodes[t])
        match = [cp_at[m] for m in (tuple(a + b for a, b in zip(k, d)) for d in near) if m in cp_at]
        if not match:
            sys.exit("%s: wing node %s of %s not in %s" % (sys.argv[0], nodes[t], mesh, cp_csv))
        cp[t] = match[0]
    edges = {tuple(sorted(e)) for a, b, c in tris for e in ((a, b), (b, c), (c, a))}
    out = {}
    for eta in etas:
        y0 = eta * semispan
        pts = []
        for a, b in edges:
            ya, yb = nodes[a][1] - y0, nodes[b][1] - y0
            if ya * yb < 0:
                s = ya / (ya - yb)
                x = nodes[a][0] + s * (nodes[b][0] - nodes[a][0])
                z = nodes[a][2] + s * (nodes[b][2] - nodes[a][2])
                pts.append(((x - y0 * tan_le) / chord(y0), z, cp[a] + s * (cp[b] - cp[a])))
        up = sorted((p[0], p[2]) for p in pts if p[1] >= 0)
        lo = sorted((p[0], p[2]) for p in pts if p[1] < 0)
        out[eta] = tuple(np.array(v) for v in (*zip(*up), *zip(*lo)))
    return out


def shocks(x, slope):
    """x of the shock-like rises (local slope maxima in the window of at least min_slope and half
    the steepest, each at least 0.1 chord from a stronger one), fore to aft, and x of the steepest."""
    peaks = [k for k in range(1, len(x) - 1) if window[0] <= x[k] <= window[1]
             and slope[k] >= min_slope and slope[k] >= slope[k - 1] and slope[k] >= slope[k + 1]]
    kept = []
    for k in sorted(peaks, key=lambda k: -slope[k]):
        if not kept or (slope[k] >= 0.5 * slope[kept[0]] and all(abs(x[k] - x[m]) >= 0.1 for m in kept)):
            kept.append(k)
    return sorted(x[k] for k in kept), (x[kept[0]] if kept else float("nan"))


rows = [r for r in csv.DictReader(l for l in open(os.path.join(here, "data",
        "schmitt-charpin-test2308-cp.csv")) if not l.startswith("#"))]
etas = sorted({float(r["station_eta"]) for r in rows})
measured = {}
for eta in etas:
    sel = [r for r in rows if float(r["station_eta"]) == eta]
    measured[eta] = {s: np.array(sorted((float(r["x_over_c"]), float(r["cp"])) for r in sel
                                        if r["surface"] == s)) for s in ("upper", "lower")}

runs = sys.argv[1:]
if not runs or len(runs) % 3:
    sys.exit(__doc__)
runs = [(runs[k], computed_sections(runs[k + 1], runs[k + 2], etas)) for k in range(0, len(runs), 3)]

table, grid = [], np.arange(0.0, 1.0, 0.002)
for eta in etas:
    up = measured[eta]["upper"]
    xm = 0.5 * (up[1:, 0] + up[:-1, 0])
    all_m, xs_m = shocks(xm, np.diff(up[:, 1]) / np.diff(up[:, 0]))
    for label, sections in runs:
        xu, cu, xl, cl = sections[eta]
        all_c, xs_c = shocks(grid, np.gradient(np.interp(grid, xu, cu), grid))
        lo = measured[eta]["lower"]
        diff = np.concatenate([np.interp(up[:, 0], xu, cu) - up[:, 1], np.interp(lo[:, 0], xl, cl) - lo[:, 1]])
        table.append({"mesh": label, "station_eta": "%.2f" % eta,
                      "shocks_measured": " ".join("%.3f" % v for v in all_m),
                      "shocks_computed": " ".join("%.3f" % v for v in all_c),
                      "rear_measured": "%.3f" % all_m[-1] if all_m else "",
                      "rear_computed": "%.3f" % all_c[-1] if all_c else "",
                      "steepest_measured": "%.3f" % xs_m, "steepest_computed": "%.3f" % xs_c,
                      "rms_dcp": "%.4f" % math.sqrt(np.mean(diff ** 2)),
                      "rms_dcp_upper": "%.4f" % math.sqrt(np.mean(diff[:len(up)] ** 2)),
                      "max_abs_dcp": "%.3f" % np.max(np.abs(diff))})

os.makedirs(os.path.join(here, "results"), exist_ok=True)
result = os.path.join(here, "results", "onera-m6-experiment.csv")
with open(result, "w", newline="") as f:
    f.write("# compare_experiment.py; meshes: %s\n" % ", ".join(label for label, _ in runs))
    w = csv.DictWriter(f, fieldnames=list(table[0]))
    w.writeheader()
    w.writerows(table)
widths = {k: max(len(k), *(len(r[k]) for r in table)) for k in table[0]}
print("  ".join(k.ljust(widths[k]) for k in table[0]))
for r in table:
    print("  ".join(r[k].ljust(widths[k]) for k in r))

fig, axes = plt.subplots(2, 4, figsize=(17, 8))
styles = ["-", "--", ":", "-."]
for ax, eta in zip(axes.flat, etas):
    for (label, sections), ls in zip(runs, styles):
        xu, cu, xl, cl = sections[eta]
        ax.plot(xu, cu, "r" + ls, lw=1.2, label="Euler, %s, upper" % label)
        ax.plot(xl, cl, "b" + ls, lw=1.2, label="Euler, %s, lower" % label)
    ax.plot(*measured[eta]["upper"].T, "ko", ms=4, label="experiment, upper")
    ax.plot(*measured[eta]["lower"].T, "ks", ms=4, mfc="none", label="experiment, lower")
    ax.invert_yaxis()
    ax.set_title("$\\eta$ = y/b = %.2f" % eta)
    ax.set_xlabel("x/c")
    ax.set_xlim(-0.02, 1.02)
    ax.grid(alpha=0.3)
for ax in axes[:, 0]:
    ax.set_ylabel("Cp")
handles, labels = axes.flat[0].get_legend_handles_labels()
axes.flat[-1].axis("off")
axes.flat[-1].legend(handles, labels, loc="center", fontsize=9,
                     title="ONERA M6, M 0.8395, $\\alpha$ 3.06°\nexperiment: AGARD-AR-138 B1, test 2308")
fig.tight_layout()
figure = os.path.join(here, "..", "..", "..", "..", "docs", "validation", "onera-m6-experiment.png")
fig.savefig(figure, dpi=110, bbox_inches="tight")
print("wrote", os.path.relpath(result), "and", os.path.relpath(os.path.normpath(figure)))
