#!/usr/bin/python3
"""The runs behind the README's tables and checks, one study per results file.

    studies.py [STUDY ...] [--jobs 2] [--workdir runs/studies] [--list]

Each study is a list of responses (isogai_case.py's options) and writes results/<study>.csv:
one row per response with its damping (matrix pencil and logarithmic decrement of alpha after
the release), its frequency, its wall time and what the flow did (unconverged steps, warm starts
dropped). Responses are kept in WORKDIR/<options>/ and shared between studies: the same command is
not run twice (tether_flutter.runs), another one (any option changed) is. Without STUDY: all.
`thickness-to-linear` also writes results/thickness-to-linear.csv, the table plot_thickness.py
draws, from its straddling pairs and the searches already in results/.
"""
import argparse
import concurrent.futures
import csv
import hashlib
import json
import math
import os
import re
import shlex
import sys
import time

import numpy as np

from isogai_case import RELEASE, SECTION
from tether_flutter import possio
from tether_flutter.damping import damping, read_history
from tether_flutter.runs import RunFailed, read_run_summary, run_once
from tether_flutter.tracking import crossings

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")

# (label, Mach, V*, isogai_case.py options); `analysis` keys per row: after (s), max_alpha_deg.
M0825 = (0.825, 0.589)  # the 2-sub-iteration flutter point at M 0.825 (results/boundary-warm-start.csv)
M070 = (0.70, 1.383)    # the same at M 0.70
STUDIES = {
    "coupling-study-M0.825": {
        "about": "time step, sub-iterations, acceleration and the flow's warm starts at M 0.825, V* 0.589 "
                 "(12 plunge periods, 3 forced; thesis §4.4.5-4.4.6)",
        "common": "--periods 12",
        "runs": [
            ("100 steps, 1 sub-iteration", *M0825, "--subiterations 1"),
            ("100 steps, 2 sub-iterations (default)", *M0825, ""),
            ("100 steps, 3 sub-iterations", *M0825, "--subiterations 3"),
            ("100 steps, 4 sub-iterations", *M0825, "--subiterations 4"),
            ("100 steps, 6 sub-iterations", *M0825, "--subiterations 6"),
            ("50 steps, 2 sub-iterations", *M0825, "--steps-per-period 50"),
            ("200 steps, 2 sub-iterations", *M0825, "--steps-per-period 200"),
            ("100 steps, 2 sub-iterations, IQN-ILS", *M0825, "--acceleration iqn-ils"),
            ("100 steps, 4 sub-iterations, IQN-ILS", *M0825, "--subiterations 4 --acceleration iqn-ils"),
            ("cold starts", *M0825,
             "--flow-option coupling.warm_start=false --flow-option pitching.extrapolate=false"),
            ("warm start, no extrapolation", *M0825, "--flow-option pitching.extrapolate=false"),
            ("warm start, preconditioner assembled again", *M0825,
             "--flow-option coupling.keep_preconditioner=false"),
        ],
    },
    "numerical-checks": {
        "about": "the numerical parameters against the M 0.825 point (12 periods) and the far field at M 0.70 "
                 "(10 periods): Newton tolerance, mesh motion, record length, mesh, far-field distance",
        "common": "",
        "runs": [
            ("base M 0.825", *M0825, "--periods 12"),
            ("base M 0.825, V* 0.62", 0.825, 0.62, "--periods 12"),
            ("Newton drop 1e-6, V* 0.62", 0.825, 0.62, "--periods 12 --newton-drop 1e-6"),
            ("two-zone Laplace mesh motion", *M0825, "--periods 12 --deformation two-zone-laplace"),
            ("20 periods, from the release", *M0825, "--periods 20"),
            ("20 periods, after 0.5 s", *M0825, "--periods 20", {"after": 0.5}),
            ("20 periods, after 0.8 s", *M0825, "--periods 20", {"after": 0.8}),
            ("C-mesh refined by 2 (541 x 61, wake 50, first cell 0.002)", *M0825,
             "--periods 12 --flow-option mesh.airfoil_points=541 --flow-option mesh.wake_points=50 "
             "--flow-option mesh.normal_points=61 --flow-option mesh.first_cell=0.002 "
             "--flow-option steady.cfl_start=2 --flow-option steady.cfl_max=1e3"),
            ("base M 0.70", *M070, "--periods 10"),
            ("far field 80 chords", *M070, "--periods 10 --flow-option mesh.farfield=80 "
             "--flow-option mesh.normal_points=36 --flow-option mesh.wake_points=30"),
        ],
    },
    "jst-comparison": {
        "about": "the thesis' JST-type scheme (kappa2 0.5, kappa4 0.02) against Roe at Roe's flutter points "
                 "(10 periods)",
        "common": "--periods 10",
        "runs": [
            ("Roe", *M0825, ""),
            ("JST", *M0825, "--flux jst"),
            ("JST, 30 Newton iterations", *M0825, "--flux jst --max-newton 30"),
            ("Roe", *M070, ""),
            ("JST", *M070, "--flux jst"),
            ("Roe", 0.70, 1.30, ""),
            ("JST", 0.70, 1.30, "--flux jst"),
        ],
    },
    "thickness-and-amplitude": {
        "about": "the thesis' 10.6 % thickness (the standard ordinates scaled) and the forced pitch amplitude "
                 "(10 periods)",
        "common": "--periods 10",
        "runs": [
            ("10 %, 1 deg", *M0825, ""),
            ("10.6 %, 1 deg", *M0825, "--thickness 0.106"),
            ("10.6 %, 1 deg", 0.825, 0.65, "--thickness 0.106"),
            ("10 %, 0.25 deg", *M0825, "--forcing-amplitude 0.25"),
            ("10 %, 2 deg", *M0825, "--forcing-amplitude 2"),
            ("10 %, 1 deg", *M070, ""),
            ("10 %, 0.25 deg", *M070, "--forcing-amplitude 0.25"),
            ("10.6 %, 1 deg", 0.70, 1.30, "--thickness 0.106"),
            ("10.6 %, 1 deg", *M070, "--thickness 0.106"),
        ],
    },
    "low-mach-theodorsen": {
        "about": "M 0.3 against linear theory (200 steps per plunge period, 8 periods); the record is cut "
                 "where |alpha| first exceeds 5 deg (beyond it the response is far from linear)",
        "common": "--steps-per-period 200 --periods 8",
        "runs": [("Euler", 0.3, v, "", {"max_alpha_deg": 5.0}) for v in (2.2, 2.3, 2.4)],
    },
    "thickness-to-linear-runs": {
        "about": "the pairs of runs straddling the flutter point of thinner sections (10 periods); "
                 "their crossing is linear in between (thickness-to-linear.csv)",
        "common": "--periods 10",
        "runs": [(f"t/c {t}", m, v, f"--thickness {t}")
                 for m, t, pair in ((0.5, 0.02, (2.040, 2.055)), (0.5, 0.05, (2.000, 2.020)),
                                    (0.7, 0.01, (1.640, 1.665)), (0.825, 0.02, (1.160, 1.168)),
                                    (0.825, 0.05, (0.990, 1.000)))
                 for v in pair],
    },
}
# The searched rows of thickness-to-linear.csv: results files of tether-flutter search.
THICKNESS_SEARCHES = [(0.7, 0.02, "search-thin-M0.70-t0.02.json"), (0.7, 0.05, "search-thin-M0.70-t0.05.json"),
                      (0.5, 0.10, "search-thin-M0.50-t0.10.json")]
BOUNDARY = "boundary-warm-start.csv"  # the 10 % rows at M 0.70 and 0.825


def slug(mach, vstar, options):
    """A readable folder name of the response; a long one cut short, with a hash of the whole."""
    text = f"M{mach}-V{vstar}" + ("-" + options.strip() if options.strip() else "")
    name = re.sub(r"[^A-Za-z0-9.=-]+", "_", text.replace("--", "").replace(" ", "_"))
    return name if len(name) <= 120 else name[:110] + "-" + hashlib.sha1(text.encode()).hexdigest()[:9]


def rows_of(name):
    """The study's responses: label, Mach, V*, isogai_case.py options (the common ones first), analysis."""
    study = STUDIES[name]
    return [dict(label=r[0], mach=r[1], vstar=r[2], options=(study["common"] + " " + r[3]).strip(),
                 analysis=r[4] if len(r) > 4 else {}) for r in study["runs"]]


def response(args, mach, vstar, options):
    """Runs (once) the response and returns (folder, seconds, exit code)."""
    folder = os.path.join(os.path.abspath(args.workdir), slug(mach, vstar, options))
    command = ([sys.executable, os.path.join(HERE, "isogai_case.py"), "--mach", str(mach), "--vstar", str(vstar),
                "--build", os.path.abspath(args.build)] + shlex.split(options) + ["--out", folder])
    try:
        return folder, run_once(command, folder), 0
    except RunFailed as e:  # kept: a run that stopped has a record up to there
        print(f"  {e}", flush=True)
        return folder, math.nan, 1


def analyse(folder, after=RELEASE, max_alpha_deg=None):
    t, alpha = read_history(os.path.join(folder, "section.csv"), "alpha", after)
    if max_alpha_deg is not None:
        beyond = np.nonzero(np.abs(alpha) > math.radians(max_alpha_deg))[0]
        if len(beyond):
            t, alpha = t[:beyond[0]], alpha[:beyond[0]]
    r = damping(t, alpha)
    return {"zeta_pencil": r["zeta"], "zeta_log_decrement": r["log_decrement_zeta"], "frequency_hz": r["frequency"],
            "peaks": r["peaks"], "alpha_amplitude": r["pencil_amplitude"], "record_from_s": t[0], "record_to_s": t[-1]}


def run_study(args, name):
    study = STUDIES[name]
    rows = rows_of(name)
    # A response analysed twice (other record windows) runs once.
    keys = list(dict.fromkeys((r["mach"], r["vstar"], r["options"]) for r in rows))
    print(f"{name}: {len(keys)} responses", flush=True)
    started = time.time()
    done = [0]

    def one(key):
        result = response(args, *key)
        done[0] += 1
        spent = time.time() - started
        print(f"  [{done[0]}/{len(keys)}] M {key[0]} V* {key[1]} {key[2]}: {result[1]:.0f} s; "
              f"ETA {spent / done[0] * (len(keys) - done[0]) / 60:.1f} min", flush=True)
        return result

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        by_key = dict(zip(keys, pool.map(one, keys)))
    results = [by_key[(r["mach"], r["vstar"], r["options"])] for r in rows]
    table = []
    for row, (folder, seconds, code) in zip(rows, results):
        summary = read_run_summary(folder)
        damped = analyse(folder, **row["analysis"])
        table.append({"label": row["label"], "mach": row["mach"], "vstar": row["vstar"], "options": row["options"],
                      **{k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in damped.items()},
                      "seconds": summary.get("seconds", seconds), "completed": code == 0,
                      "unconverged_flow_steps": summary.get("unconverged_flow_steps", ""),
                      "newton_fallbacks": summary.get("newton_fallbacks", "")})
        print(f"  {row['label']:>50}: zeta {damped['zeta_pencil']:+.5f} (log dec. {damped['zeta_log_decrement']:+.5f}) "
              f"{damped['frequency_hz']:.3f} Hz", flush=True)
    path = os.path.join(RESULTS, name + ".csv")
    with open(path, "w", newline="") as f:
        f.write(f"# Isogai case A: {study['about']}. Thesis mesh, Roe, 100 steps per plunge period, 2 sub-iterations, "
                f"+-1 deg forcing unless the options say otherwise; zeta of alpha after the release (t > {RELEASE:.4f} s) "
                f"unless record_from_s says otherwise. Written by studies.py {name}.\n")
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    print(f"{name}: wrote {path} ({(time.time() - started) / 60:.1f} min)", flush=True)
    return table


def first_crossing(points):
    """(V*, frequency) of the lowest damped-to-divergent sign change of zeta along V*, linear
    between the two runs; NaNs where the runs do not straddle one."""
    found = crossings(points)
    if not found:
        return math.nan, math.nan
    low, high, vstar = found[0]
    at = dict(points)
    w = (vstar - low) / (high - low)
    return vstar, (1 - w) * at[low]["frequency"] + w * at[high]["frequency"]


def thickness_table(runs):
    """thickness-to-linear.csv: the straddling pairs' crossings, the searches' and the boundary's points."""
    rows = []
    for a, b in zip(runs[::2], runs[1::2]):
        points = [(float(r["vstar"]), {"zeta": float(r["zeta_pencil"]), "frequency": float(r["frequency_hz"])})
                  for r in (a, b)]
        thickness = float(a["label"].split()[-1])
        rows.append((a["mach"], thickness, *first_crossing(points), f"interpolated {a['vstar']} / {b['vstar']}"))
    for mach, thickness, name in THICKNESS_SEARCHES:
        with open(os.path.join(RESULTS, name)) as f:
            runs_of_search = json.load(f)
        points = sorted((r["vstar"], r) for r in runs_of_search.values())
        rows.append((mach, thickness, *first_crossing(points), f"search ({len(points)} runs, {name})"))
    with open(os.path.join(RESULTS, BOUNDARY)) as f:
        for r in csv.DictReader(f):
            if float(r["mach"]) in (0.7, 0.825):
                rows.append((float(r["mach"]), 0.10, float(r["flutter_vstar"]), float(r["frequency_hz"]),
                             f"search ({r['runs']} runs, {BOUNDARY})"))
    path = os.path.join(RESULTS, "thickness-to-linear.csv")
    with open(path, "w", newline="") as f:
        f.write("# Isogai case A: flutter V* against the airfoil's thickness (NACA 64A010 ordinates scaled: isogai_case.py "
                "--thickness), thesis mesh, Roe, 100 steps per plunge period, 2 sub-iterations, +-1 deg, 10 periods.\n"
                "# Written by studies.py thickness-to-linear-runs: 'interpolated' = linear between the two straddling "
                "runs of thickness-to-linear-runs.csv; 'search' = tether-flutter search to 0.5 %.\n")
        for mach in sorted({r[0] for r in rows}):
            linear = possio.flutter_point(mach, **SECTION)
            f.write(f"# Possio's flat plate (tools/flutter/possio.py) at M {mach:g}: V* {linear['vstar']:.4f} at "
                    f"{linear['frequency_ratio_to_alpha']:.2f} w_a\n")
        w = csv.writer(f)
        w.writerow(["mach", "thickness", "flutter_vstar", "frequency_hz", "how"])
        for r in sorted(rows):
            w.writerow([r[0], f"{r[1]:.2f}", f"{r[2]:.4f}", f"{r[3]:.2f}", r[4]])
    print(f"wrote {path}")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", nargs="*", help=f"of: {', '.join(STUDIES)} (default: all)")
    p.add_argument("--jobs", type=int, default=2, help="responses at a time (each is 2 processes)")
    p.add_argument("--workdir", default=os.path.join(HERE, "runs", "studies"))
    p.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"))
    p.add_argument("--list", action="store_true", help="list the studies and their responses")
    args = p.parse_args()
    unknown = [s for s in args.study if s not in STUDIES]
    if unknown:
        p.error(f"unknown study {', '.join(unknown)}; the studies: {', '.join(STUDIES)}")
    names = args.study or list(STUDIES)
    if args.list:
        for name in names:
            print(f"{name}: {STUDIES[name]['about']}")
            for r in rows_of(name):
                print(f"    M {r['mach']} V* {r['vstar']} {r['label']}: {r['options']}")
        return
    for name in names:
        table = run_study(args, name)
        if name == "thickness-to-linear-runs":
            thickness_table(table)


if __name__ == "__main__":
    main()
