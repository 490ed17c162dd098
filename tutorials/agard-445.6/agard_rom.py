"""The reduced-order flutter analysis of the AGARD wing at one Mach number (agard_flutter.py --method rom).

One coupled run with prescribed motion — the plate's first four wind-off modes (the mode table
structure-plate wrote) all moving at once, each by its own band-limited noise (agard_case.py
--forced noise) — records the generalized aerodynamic forces; `tether-flutter rom` identifies a
discrete-time model of them (ARX, then ERA) and solves the flutter problem of the four modes
over V* (density sweep at the Mach number's test speed, as the experiment): every mode's V-g and
V-f, the flutter point, p-k at it — once with the structure stepped exactly (the answer) and once
with the three-level Newmark the coupled time-domain runs use at their step (the number to hold
against a time-domain search: it has the same structural time-discretization error). The run is kept in a folder named after the fingerprint of its
inputs and programs, so it is not repeated while nothing changed.

Settings (README, "Reduced-order model"): the motion's amplitude AMPLITUDE (a modal coordinate:
largest interface displacement 0.22 mm in mode 1 and 0.64 mm in mode 4, below the free
responses' 0.6 mm tip deflection of mode 1), knots every WIDTH s (up to about 125 Hz, above the
highest mode's 92 Hz), DURATION s of record (300 windows of 2 ms for the 4 x 4 ARX of order
ARX_ORDER), the ARX order raised by 4 giving the band.
"""
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import experiment
from tether_flutter.runs import finished, run_once

HERE = os.path.dirname(os.path.abspath(__file__))
FLUTTER = os.path.join(HERE, "..", "..", "tools", "flutter", "tether-flutter")
AMPLITUDE, WIDTH, DURATION, ARX_ORDER = 1e-4, 0.004, 0.6, 8


def forced_case(args, mach, mesh, modes, vstar, extra="", amplitude=AMPLITUDE):
    return ([sys.executable, os.path.join(HERE, "agard_case.py"), "--mach", str(mach), "--vstar", f"{vstar:.6f}",
             "--duration", str(DURATION), "--mesh-file", mesh, "--structure", "plate-modes", "--modes-file", modes,
             "--forced", "noise", "--forced-amplitude", repr(amplitude), "--forced-width", repr(WIDTH),
             "--build", os.path.abspath(args.build)] + extra.split())


def forced_folder(args, mach, mesh, modes, vstar, workdir, extra=""):
    """(command, folder) of the forced run at mach and vstar: the folder named by its fingerprint."""
    case = forced_case(args, mach, mesh, modes, vstar, extra)
    fingerprint = subprocess.run(case + ["--fingerprint"], capture_output=True, text=True, check=True).stdout.strip()
    return case, os.path.join(workdir, f"M{mach:.3f}", f"forced-V{vstar:.6f}-{fingerprint[:10]}")


def run_forced(args, runs, mesh, modes, workdir, jobs, extra=""):
    """The forced runs of several (mach, vstar) at once, `jobs` at a time (each kept: rom_at finds it)."""
    def one(run):
        case, folder = forced_folder(args, run[0], mesh, modes, run[1], workdir, extra)
        print(f"  ROM: forced motion of modes 1-4 at M {run[0]:g}, V* {run[1]:.4f} ({folder})", flush=True)
        return run_once(case + ["--out", folder], folder)

    with ThreadPoolExecutor(max(1, jobs)) as pool:
        list(pool.map(one, runs))


def rom_at(args, mach, mesh, modes, vstar, workdir, extra=""):
    """The ROM's flutter point at `mach` from one forced run at `vstar` (its density: a linear model
    scales with it, so any V* in the linear range serves): a summary like the search's."""
    case, run = forced_folder(args, mach, mesh, modes, vstar, os.path.dirname(workdir), extra)
    print(f"  ROM: forced motion of modes 1-4 at V* {vstar:.4f} ({run})", flush=True)
    kept = finished(case + ["--out", run], run)
    seconds = run_once(case + ["--out", run], run)
    analysing = time.time()
    density = experiment.conditions(mach, vstar)["density"]
    found = {}
    for integrator, folder in (("exact", "rom"), ("newmark3", "rom-newmark3")):
        out = os.path.join(workdir, folder)
        analysis = subprocess.run([sys.executable, FLUTTER, "rom", os.path.join(run, "structure-output", "forced-motion.csv"),
                                   "--density", repr(density), "--vstar", repr(vstar), "--vmax", repr(2.5 * vstar),
                                   "--arx-order", str(ARX_ORDER), "--structure-integrator", integrator, "--out", out,
                                   "--title", f"AGARD 445.6, M {mach:g}, ROM ({integrator} structure)"],
                                  capture_output=True, text=True)
        if analysis.returncode != 0:
            sys.exit(f"agard: the ROM at M {mach:g} failed: {analysis.stderr.strip()}")
        with open(os.path.join(out, "rom.json")) as f:
            found[integrator] = json.load(f)
    rom, out = found["exact"], os.path.join(workdir, "rom")
    newmark = found["newmark3"]["flutter"]
    flutter = rom["flutter"]
    if not flutter:
        sys.exit(f"agard: the ROM at M {mach:g} finds no crossing up to V* {2.5 * vstar:.3f}; see {out}/vg-vf.png")
    band = sorted([flutter["vstar"], rom.get("order_flutter_vstar") or flutter["vstar"]])
    print(f"  ROM: flutter V* {flutter['vstar']:.4f} (ARX order {ARX_ORDER} + 4: {band[0]:.4f}-{band[1]:.4f}) at "
          f"{flutter['frequency']:.2f} Hz, {flutter['branch']}; model order {rom['order']}, fit error "
          f"{rom['fit_error']:.1e}; forced run {seconds:.0f} s{' (already done)' if kept else ''}, analysis "
          f"{time.time() - analysing:.0f} s", flush=True)
    if newmark:
        print(f"  ROM with the coupled runs' three-level Newmark at dt {found['newmark3']['dt']:g} s: V* "
              f"{newmark['vstar']:.4f} at {newmark['frequency']:.2f} Hz (to hold against a time-domain search)", flush=True)
    return {"flutter_vstar": flutter["vstar"], "band": band, "frequency_hz": flutter["frequency"],
            "flutter_mode": flutter["branch"], "runs": 1, "fewest_cycles": "", "estimators_disagree_at": [],
            "crossings": flutter["crossings"], "rom": out,
            "newmark3_vstar": newmark["vstar"] if newmark else "", "newmark3_frequency_hz": newmark["frequency"] if newmark else ""}
