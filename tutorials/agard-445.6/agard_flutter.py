#!/usr/bin/python3
"""The AGARD 445.6 flutter boundary from one command: a flutter search per Mach number.

    agard_flutter.py [--mach 0.499 [0.678 ...]] [--method time|rom|both] [--mesh quick|fine]
                     [--structure plate|modal|calculix] [--jobs 2] [--workdir runs/quick-plate] [--build ../../build]

--method rom: per Mach number one forced-motion run and its reduced-order model (agard_rom.py) instead
of the search; --method both: the ROM first, then two time-domain runs straddling its flutter
point by 1 % confirm it (the search goes on from them if they do not straddle).

Per Mach number (experiment.py: the test speed; the density sets V*):
1. the flow mesh (make_mesh.py, Gmsh) unless it is there; the plate's wind-off modes;
2. a start without knowing the answer: the doublet-lattice p-k estimate (doublet_estimate.py) at
   the first Mach number; at the next ones the previous Mach number's flutter V* times the ratio
   of the two estimates; the first records sized for the estimate's crossing branch;
3. tether-flutter search: coupled responses (agard_case.py) two at a time, every mode's damping
   from the plate's response in its wind-off modes (modal-history.csv) with a band, each record
   holding --cycles cycles of the slowest lightly damped mode after the pulse, runs cached by a
   fingerprint of their inputs and programs (WORKDIR/M<mach>/), until the bracket is below
   --tolerance;
4. the table (V*, band, omega_f/omega_alpha, flutter dynamic pressure, the mode that goes
   unstable, runs, minutes; against the experiment at M 0.499 only), WORKDIR/boundary.csv,
   WORKDIR/flutter-boundary.png, and per Mach number V-g/V-f, tip response and steady Cp
   (plot_agard.py).

    agard_flutter.py --plot-only results/sweep-quick-plate/boundary.csv \
        --point "fine mesh=0.96:results/fine-M0.960/crossings.json" --output flutter-boundary.png

draws a boundary again, with other searches' crossings as extra points.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

import agard_rom
import doublet_estimate
import experiment
import quasi_steady
from tether_flutter.search import SPREAD

# --method both: the search's first runs straddle the ROM's flutter point by this fraction either
# side and the bracket is accepted at twice it, so a confirmation takes two runs. 1 %: the ROM
# (Newmark-stepped structure) and the searches agreed within 0.9 % at five Mach numbers (README).
CONFIRM = 0.01

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
FLUTTER = os.path.join(ROOT, "tools", "flutter", "tether-flutter")
VSTAR_THESIS = experiment.VSTAR_0499 * math.sqrt(1.075)  # 107.5 % of the experimental pressure


def calculix_modes(args, workdir):
    """The plate with quadrilaterals (CalculiX's S3 triangles lock), its G12 fitted to Yates'
    frequencies by the native solver, and CalculiX's modes of it: WORKDIR/calculix/modes.csv."""
    folder = os.path.join(workdir, "calculix")
    modes = os.path.join(folder, "modes.csv")
    if os.path.exists(modes):
        return modes
    os.makedirs(folder, exist_ok=True)
    build = os.path.abspath(args.build)
    plate = os.path.join(folder, "agard-plate-12x20-quads-spain-g12.bdf")
    subprocess.run([os.path.join(build, "tutorials", "agard-445.6", "plate-model", "make-agard-plate"), "--quads",
                    "--material", "spain", "--fit-parameters", "G12", plate], check=True)
    subprocess.run([os.path.join(build, "participants", "structure", "tools", "calculix", "calculix-modes"), "--plate", plate,
                    "--out", folder, "--modes", str(args.calculix_modes)], check=True)
    return modes


def wind_off_modes(args, workdir):
    """The plate's first four modes (structure-plate analysis = modes): WORKDIR/wind-off/modes.csv.
    The estimate and the first records' length come from them (Yates' and CalculiX's modes are of
    the same wing)."""
    folder = os.path.join(workdir, "wind-off")
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "modes.in"), "w") as f:
        f.write(f"model.file = {os.path.abspath(args.plate_file)}\nanalysis = modes\nmodes.count = 4\n"
                f"output.directory = {folder}\n")
    subprocess.run([os.path.join(os.path.abspath(args.build), "participants", "structure", "structure-plate"),
                    os.path.join(folder, "modes.in")], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(folder, "modes.csv")


def search(args, mach, mesh, estimate, frequency, extra, workdir, spread=SPREAD, tolerance=None):
    """The time-domain search from `estimate`: its first runs at estimate x (1 -+ spread), the
    bracket narrowed to `tolerance` (default --tolerance)."""
    case = (f"{sys.executable} {os.path.join(HERE, 'agard_case.py')} --mach {mach} --vstar {{vstar}} "
            f"--duration {{duration}} --mesh-file {mesh} --structure {args.structure} "
            f"--plate-file {os.path.abspath(args.plate_file)} --build {os.path.abspath(args.build)} {extra}")
    history = "modal-history.csv" if args.structure == "plate" else "history.csv"
    command = [sys.executable, FLUTTER, "search", "--runner", case + " --out {dir}",
               "--fingerprint", case + " --fingerprint", "--estimate", f"{estimate:.6f}",
               "--workdir", workdir, "--history", os.path.join("structure-output", history), "--modal", "q*",
               "--time-column", "time", "--after", str(args.after), "--cycles", str(args.cycles),
               "--frequency", f"{frequency:.4f}", "--max-duration", str(args.max_duration),
               "--factor", str(args.factor), "--tolerance", str(tolerance or args.tolerance), "--jobs", str(args.jobs),
               "--estimate-spread", str(spread)]
    code = subprocess.call(command)
    if code != 0:
        sys.exit(f"agard: the search at M {mach} failed (exit {code}); its runs are in {workdir}")
    with open(os.path.join(workdir, "flutter.json")) as f:
        return json.load(f)


def row_of(mach, summary, seconds, lattice):
    """One line of the boundary table; `lattice`: the doublet-lattice estimate at this Mach number
    (subsonic only; None above M 1 or without flutter in it)."""
    flow = experiment.conditions(mach, summary["flutter_vstar"])
    return {"mach": mach, "vstar": summary["flutter_vstar"], "vstar_low": summary["band"][0],
            "vstar_high": summary["band"][1],
            "frequency_ratio": 2 * math.pi * summary["frequency_hz"] / experiment.OMEGA_ALPHA,
            "frequency_hz": summary["frequency_hz"], "dynamic_pressure_pa": flow["dynamic_pressure"],
            "density": flow["density"], "mode": summary["flutter_mode"], "runs": summary["runs"],
            "minutes": seconds / 60, "fewest_cycles": summary["fewest_cycles"],
            "estimators_disagree_at": " ".join(f"{v:.4f}" for v in summary["estimators_disagree_at"]),
            "speed_assumed": experiment.speed(mach)[1],
            "lattice_vstar": lattice["vstar"] if lattice else "",
            "lattice_frequency_ratio": 2 * math.pi * lattice["frequency_hz"] / experiment.OMEGA_ALPHA if lattice else "",
            "rom_newmark3_vstar": summary.get("newmark3_vstar", ""),
            "rom_newmark3_frequency_hz": summary.get("newmark3_frequency_hz", "")}


def print_table(rows, args, minutes, model=None):
    """model: what the rows were computed with (default: the search's --structure)."""
    print(f"\nAGARD 445.6 weakened, {args.mesh} mesh, {model or args.structure}: {sum(r['runs'] for r in rows)} coupled "
          f"runs, {minutes:.1f} min")
    print("%6s %8s %17s %9s %9s %10s %5s %6s  %s" % ("M", "V*", "band", "wf/wa", "f [Hz]", "q_f [Pa]", "runs",
                                                   "min", "unstable mode"))
    for r in rows:
        note = " (a = 335 m/s assumed)" if r["speed_assumed"] else ""
        flag = f"  estimators disagree at V* {r['estimators_disagree_at']}" if r["estimators_disagree_at"] else ""
        print("%6.3f %8.4f  [%6.4f, %6.4f] %9.4f %9.2f %10.1f %5d %6.1f  %s%s%s" % (
            r["mach"], r["vstar"], r["vstar_low"], r["vstar_high"], r["frequency_ratio"], r["frequency_hz"],
            r["dynamic_pressure_pa"], r["runs"], r["minutes"], r["mode"], note, flag))
    newmark = [r for r in rows if r.get("rom_newmark3_vstar") not in (None, "")]
    if newmark:
        print("the ROM with the structure stepped as in the coupled runs (three-level Newmark): " +
              ", ".join(f"M {r['mach']:g} V* {float(r['rom_newmark3_vstar']):.4f} at "
                        f"{float(r['rom_newmark3_frequency_hz']):.2f} Hz" for r in newmark))
    for r in rows:
        if abs(r["mach"] - 0.499) < 5e-4:
            pressure = (r["vstar"] / experiment.VSTAR_0499) ** 2
            print("\nM 0.499 against the experiment (Yates):")
            print("%-40s %10s %11s %8s" % ("", "Tether", "experiment", "error"))
            for name, value, reference in (("speed index V*", r["vstar"], experiment.VSTAR_0499),
                                           ("flutter dynamic pressure / experiment", pressure, 1.0),
                                           ("frequency ratio omega_f / omega_alpha", r["frequency_ratio"],
                                            experiment.FREQUENCY_RATIO_0499)):
                print("%-40s %10.4f %11.4f %+7.1f %%" % (name, value, reference, 100 * (value / reference - 1)))
            print("%-40s %10.4f (+7.5 %% pressure, V* %+.1f %%)" % (
                "thesis (Zheng 2005): V*", VSTAR_THESIS, 100 * (VSTAR_THESIS / experiment.VSTAR_0499 - 1)))


def write_rows(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def plot_boundary(rows, path, points=()):
    """V* and omega_f/omega_alpha against M: the searches with their bands, the doublet lattice's
    estimates (where the table has them), the experiment at M 0.499, and `points`: more results
    as (label, mach, vstar, frequency_ratio) — another mesh's, say."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = sorted(rows, key=lambda r: r["mach"])
    m = [r["mach"] for r in rows]
    fig, (av, af) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    av.errorbar(m, [r["vstar"] for r in rows],
                yerr=[[r["vstar"] - r["vstar_low"] for r in rows], [r["vstar_high"] - r["vstar"] for r in rows]],
                fmt="o-", capsize=4, label="Tether (Euler + plate, automated search; band: damping bands)")
    af.plot(m, [r["frequency_ratio"] for r in rows], "o-")
    lattice = [r for r in rows if r.get("lattice_vstar") not in (None, "")]
    if lattice:
        av.plot([r["mach"] for r in lattice], [float(r["lattice_vstar"]) for r in lattice], "--", color="0.45",
                label="doublet lattice (linear, the search's start)")
        af.plot([r["mach"] for r in lattice], [float(r["lattice_frequency_ratio"]) for r in lattice], "--",
                color="0.45")
    for (label, mach, vstar, ratio), marker in zip(points, "sD^v<>"):
        av.plot([mach], [vstar], marker, ms=8, mfc="none", label=label)
        af.plot([mach], [ratio], marker, ms=8, mfc="none")
    av.plot([0.499], [experiment.VSTAR_0499], "g*", ms=13, label="experiment (Yates), M 0.499")
    af.plot([0.499], [experiment.FREQUENCY_RATIO_0499], "g*", ms=13)
    av.set_ylabel("flutter speed index V*")
    af.set_ylabel("ω_f / ω_α")
    af.set_xlabel("Mach number")
    av.set_title("AGARD 445.6 weakened: flutter boundary")
    for ax in (av, af):
        ax.grid(True, alpha=0.3)
    av.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def read_point(text):
    """--point LABEL=MACH:CROSSINGS_JSON: the lowest crossing a search (tether-flutter crossings)
    found, as a plot point."""
    label, _, rest = text.partition("=")
    mach, _, path = rest.partition(":")
    with open(path) as f:
        lowest = min(json.load(f), key=lambda c: c["vstar"])
    return (label, float(mach), lowest["vstar"], 2 * math.pi * lowest["frequency_hz"] / experiment.OMEGA_ALPHA)


def plot_only(args):
    rows = []
    for path in args.plot_only:
        with open(path) as f:
            rows += list(csv.DictReader(f))
    for r in rows:
        for key in ("mach", "vstar", "vstar_low", "vstar_high", "frequency_ratio"):
            r[key] = float(r[key])
    output = args.output or os.path.join(os.path.dirname(os.path.abspath(args.plot_only[0])), "flutter-boundary.png")
    plot_boundary(rows, output, [read_point(p) for p in args.point])
    print(f"agard: wrote {output}")


def keep(workdir, target, machs, structure):
    """What a result can be re-analysed from, copied to `target` (e.g. results/): per Mach number
    the search's results.json and flutter.json, and per run its damping inputs (the modal
    history), run-summary.json and the command that ran it; the boundary table and the plots."""
    history = "modal-history.csv" if structure == "plate" else "history.csv"
    for mach in machs:
        source = os.path.join(workdir, f"M{mach:.3f}")
        folder = os.path.join(target, f"M{mach:.3f}")
        os.makedirs(folder, exist_ok=True)
        for name in ("results.json", "flutter.json", "vg-vf.png", "tip-response.png", "steady-cp.png"):
            if os.path.exists(os.path.join(source, name)):
                shutil.copy(os.path.join(source, name), folder)
        for rom in ("rom", "rom-newmark3"):
            if os.path.isdir(os.path.join(source, rom)):
                shutil.copytree(os.path.join(source, rom), os.path.join(folder, rom), dirs_exist_ok=True)
        for run in sorted(os.listdir(source)):
            if not run.startswith(("V", "forced-")):
                continue
            out = os.path.join(folder, run)
            os.makedirs(out, exist_ok=True)
            inputs = "forced-motion.csv" if run.startswith("forced-") else history
            for name in (os.path.join("structure-output", inputs), "run-summary.json", "runner.log"):
                path = os.path.join(source, run, name)
                if os.path.exists(path):
                    shutil.copy(path, out)
    for name in ("boundary.csv", "boundary-rom.csv", "flutter-boundary.png", "result.json"):
        if os.path.exists(os.path.join(workdir, name)):
            shutil.copy(os.path.join(workdir, name), target)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, nargs="+", default=[0.499],
                   help=f"Mach numbers (the experiment's: {' '.join(f'{m:g}' for m in experiment.MACH_NUMBERS)})")
    p.add_argument("--method", choices=["time", "rom", "both"], default="time",
                   help="time: the flutter search of coupled responses; rom: the reduced-order model of one "
                        "forced-motion run per Mach number (agard_rom.py); both: the ROM, then the search "
                        "started from the ROM's flutter point")
    p.add_argument("--mesh", choices=["coarse", "quick", "fine"], default="quick")
    p.add_argument("--structure", choices=["plate", "modal", "calculix"], default="plate",
                   help="calculix: the plate written with quadrilaterals (make-agard-plate --quads, "
                        "Spain et al. with G12 fitted), its modes computed by CalculiX (calculix-modes)")
    p.add_argument("--plate-file", default=os.path.join(ROOT, "tutorials", "agard-445.6", "data",
                                                        "agard-plate-12x20-spain-g12.bdf"))
    p.add_argument("--calculix-modes", type=int, default=6, help="--structure calculix: modes kept")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--workdir", help="default: runs/<mesh>-<structure>")
    p.add_argument("--factor", type=float, default=1.10, help="growth of V* per scan step")
    p.add_argument("--tolerance", type=float, default=0.02, help="final bracket width relative to V*")
    p.add_argument("--cycles", type=float, default=4, help="cycles of the slowest lightly damped mode per record")
    p.add_argument("--max-duration", type=float, default=0.6, help="longest record, s")
    p.add_argument("--after", type=float, default=0.02, help="s skipped before the damping fit (the pulse)")
    p.add_argument("--start", type=float, help="the first Mach number's start V* instead of the estimate (e.g. a "
                                               "coarser mesh's answer; later Mach numbers scale it as usual)")
    p.add_argument("--frequency", type=float, help="the first records' mode frequency, Hz, instead of the estimate's")
    p.add_argument("--extra", default="", help="more agard_case.py options, e.g. '--dt 0.001'")
    p.add_argument("--keep", metavar="DIR", help="copy the searches' results and every run's damping inputs "
                                                 "there (e.g. results/quick-plate), so a result can be re-analysed")
    p.add_argument("--plot-only", metavar="CSV", nargs="+",
                   help="only draw the boundary of the boundary.csv files this script wrote (their rows together)")
    p.add_argument("--point", action="append", default=[], metavar="LABEL=MACH:CROSSINGS_JSON",
                   help="with --plot-only: one more result on the plot, the lowest crossing of a search's "
                        "crossings.json (tether-flutter crossings), e.g. 'fine mesh=0.96:results/fine-M0.960/crossings.json'")
    p.add_argument("--output", help="with --plot-only: the plot's path (default: beside the CSV)")
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--mesh-dir", default=os.path.join(HERE, "mesh"), help="where the flow mesh is (made if missing)")
    args = p.parse_args()
    if args.plot_only:
        return plot_only(args)
    for mach in args.mach:
        try:
            experiment.speed(mach)
        except ValueError as error:
            p.error(str(error))
    workdir = os.path.abspath(args.workdir or os.path.join(HERE, "runs", f"{args.mesh}-{args.structure}"))
    os.makedirs(workdir, exist_ok=True)
    begin = time.time()
    mesh = os.path.join(os.path.abspath(args.mesh_dir), f"agard-{args.mesh}.msh")
    if not os.path.exists(mesh):
        subprocess.run([sys.executable, os.path.join(HERE, "make_mesh.py"), "--size", args.mesh, "--out",
                        os.path.dirname(mesh)], check=True)
    modes = wind_off_modes(args, workdir)
    _, frequencies, _, _ = quasi_steady.read_mode_table(modes)
    extra = args.extra
    if args.structure == "calculix":
        extra += " --modes-file " + calculix_modes(args, workdir)
    print(f"agard: mesh {mesh}; {args.structure}; wind-off modes {', '.join(f'{f:.2f}' for f in frequencies)} Hz; "
          f"searches in {workdir} ({args.jobs} runs at a time)", flush=True)
    rows, rom_rows, previous = [], [], None
    # The doublet lattice is subsonic only: above M 1 its estimate at M 0.499 stands in as the
    # wing's scale of V* for a first Mach number, and the ratio is taken as 1.
    estimates = {m: doublet_estimate.estimate(m if m < 1 else 0.499, modes) for m in args.mach}
    if args.method in ("rom", "both"):
        # a linear model does not depend on the density it was identified at: every Mach number's
        # forced run at its own lattice estimate, all of them before the analysis, --jobs at a time
        if not args.start and None in estimates.values():
            sys.exit("agard: the doublet lattice finds no flutter at some Mach number up to 20 kg/m^3: give --start")
        agard_rom.run_forced(args, [(m, args.start or e["vstar"]) for m, e in estimates.items()],
                             mesh, modes, workdir, args.jobs, args.extra)
    for mach in args.mach:
        started = time.time()
        cheap = estimates[mach]
        if cheap is None and not (previous or args.start):
            sys.exit(f"agard: the doublet lattice finds no flutter at M {mach:g} up to 20 kg/m^3: give --start")
        ratio = cheap["vstar"] / previous[0] if previous and previous[0] and cheap and mach < 1 else 1.0
        chained = previous and args.method == "time"
        start = previous[1] * ratio if chained else (args.start or cheap["vstar"])
        how = (f"M {previous[2]:g}'s flutter V* x the estimates' ratio" if chained
               else "--start" if args.start
               else "the doublet-lattice estimate" + (" at M 0.499 (subsonic only)" if mach >= 1 else ""))
        lattice = f"doublet lattice V* {cheap['vstar']:.4f} at {cheap['frequency_hz']:.2f} Hz" if cheap else \
            "no flutter in the doublet lattice"
        what = "the forced-motion run" if args.method in ("rom", "both") else "starting"
        print(f"\nagard: M {mach:g}: {what} at V* {start:.4f} ({how}; {lattice})", flush=True)
        # the first records' mode: the lattice's crossing branch at the pair's lower run, or the
        # wind-off bending and torsion's harmonic mean without a lattice estimate; into the dip the
        # flutter mode slows below the lattice's (no shocks there): the previous Mach number's
        # flutter frequency, less 5 %, where lower
        guess = args.frequency or (doublet_estimate.branch_frequency(cheap, start * (1 - SPREAD)) if cheap
                                   else 2 * frequencies[0] * frequencies[1] / (frequencies[0] + frequencies[1]))
        if rows:
            guess = min(guess, 0.95 * rows[-1]["frequency_hz"])
        if args.method in ("rom", "both"):
            rom = agard_rom.rom_at(args, mach, mesh, modes, start, os.path.join(workdir, f"M{mach:.3f}"), args.extra)
            rom_rows.append(row_of(mach, rom, time.time() - started, cheap if mach < 1 else None))
            start, guess = rom["flutter_vstar"], rom["frequency_hz"]
        if args.method == "rom":
            summary = rom
            rows.append(rom_rows[-1])
        elif args.method == "both":  # a confirmation: two runs straddling the ROM's point
            print(f"agard: M {mach:g}: confirming the ROM's flutter V* {start:.4f} with runs at -+{100 * CONFIRM:g} %",
                  flush=True)
            summary = search(args, mach, mesh, start, guess, extra, os.path.join(workdir, f"M{mach:.3f}"),
                             spread=CONFIRM, tolerance=max(args.tolerance, 2 * CONFIRM))
        else:
            summary = search(args, mach, mesh, start, guess, extra, os.path.join(workdir, f"M{mach:.3f}"))
        if args.method != "rom":
            rows.append(row_of(mach, summary, time.time() - started, cheap if mach < 1 else None))
        left = len(args.mach) - len(rows)
        if left:
            spent = (time.time() - begin) / 60
            print(f"agard: M {mach:g} done ({rows[-1]['minutes']:.1f} min); {left} Mach number(s) to go, "
                  f"~{spent / len(rows) * left:.0f} min more at this pace", flush=True)
        previous = (cheap["vstar"] if cheap else None, summary["flutter_vstar"], mach)
        if args.method == "rom":
            continue
        plots = subprocess.run([sys.executable, os.path.join(HERE, "plot_agard.py"),
                                os.path.join(workdir, f"M{mach:.3f}"), "--mach", str(mach), "--structure",
                                args.structure], capture_output=True, text=True)
        sys.stdout.write(plots.stdout)
        if plots.returncode != 0:
            sys.stderr.write("agard: plots failed: " + plots.stderr[-2000:])
    minutes = (time.time() - begin) / 60
    rom_model = "the plate's 4 modes, reduced-order model"
    if args.method == "both":
        print("\nthe reduced-order model's flutter points (the searches' starts):")
        print_table(rom_rows, args, minutes, rom_model)
        write_rows(rom_rows, os.path.join(workdir, "boundary-rom.csv"))
    print_table(rows, args, minutes, rom_model if args.method == "rom" else None)
    write_rows(rows, os.path.join(workdir, "boundary.csv"))
    plot_boundary(rows, os.path.join(workdir, "flutter-boundary.png"))
    with open(os.path.join(workdir, "result.json"), "w") as f:
        json.dump({"rows": rows, "minutes": minutes, "mesh": args.mesh, "structure": args.structure}, f, indent=1)
    if args.keep:
        keep(workdir, os.path.abspath(args.keep), args.mach, args.structure)
        print(f"agard: results and damping inputs kept in {args.keep}")
    per_mach = "M*/rom/vg-vf.png, vg-vf.csv, rom.json" if args.method == "rom" else \
        "M*/vg-vf.png, tip-response.png, steady-cp.png" + (", M*/rom/vg-vf.png" if args.method == "both" else "")
    print(f"agard: {workdir}/boundary.csv, flutter-boundary.png; per Mach number {per_mach}")


if __name__ == "__main__":
    main()
