#!/usr/bin/python3
"""The reduced-order flutter analysis of the Isogai section at one Mach number, and its checks.

    section_rom.py --mach 0.3 [--mesh thesis] [--vstar-run V] [--confirm] --keep DIR

1. **Forced motion**: one coupled run with h and alpha driven by separable noise (isogai_case.py
   --forced noise) and one at half the amplitude (the linearity check). Amplitudes: alpha
   ALPHA_AMPLITUDE deg — the small forcing of the low-Mach check — and h = b x that angle, so
   both move the leading edge alike; knots every WIDTH s (up to about 125 Hz, above case A's
   85 Hz wind-off pitch mode, as for the AGARD wing); the run at --vstar-run (default:
   Theodorsen's flutter point, the blind linear estimate), DURATION s of record.
2. **The ROM**: `tether-flutter rom --vstar-by stiffness` — mu = 60 fixed, V* set by omega_alpha
   as in the tutorial's sweeps — with the structure stepped exactly, and by the three-level
   Newmark of the coupled runs at their step (the number to hold against them).
3. **Checks**: against linear theory (Theodorsen; Possio at the Mach number) and, with --confirm,
   against the coupled time-domain runs straddling the ROM's V* by +-SPREAD (forced start of
   +-ALPHA_AMPLITUDE deg, the same record as the low-Mach study): damped below, divergent above,
   the crossing interpolated linearly between the two — a confirmation in two runs.

Every run is kept in DIR (the same command is not run again); DIR/rom-summary.json holds the table
printed at the end. Frequencies are given as multiples of omega_alpha at the flutter point.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

from isogai_case import OMEGA_ALPHA, RELEASE, SECTION
from tether_flutter import possio, theodorsen
from tether_flutter.damping import damping, read_history
from tether_flutter.runs import run_once

HERE = os.path.dirname(os.path.abspath(__file__))
FLUTTER = os.path.join(HERE, "..", "..", "tools", "flutter", "tether-flutter")
ALPHA_AMPLITUDE, WIDTH, DURATION, SPREAD = 0.25, 0.004, 0.5, 0.01
SEMICHORD = 0.5


def case(args, vstar, folder, extra):
    periods = DURATION * OMEGA_ALPHA / (2 * math.pi)
    return ([sys.executable, os.path.join(HERE, "isogai_case.py"), "--mach", repr(args.mach), "--vstar",
             f"{vstar:.6f}", "--mesh", args.mesh, "--steps-per-period", str(args.steps_per_period),
             "--periods", f"{periods:.6f}", "--build", os.path.abspath(args.build), "--out", folder] + extra)


def forced_runs(args):
    """The forced-motion records at full and half amplitude (run two at a time)."""
    runs = []
    for scale in (1.0, 0.5):
        alpha = ALPHA_AMPLITUDE * scale
        h = SEMICHORD * math.radians(alpha)
        folder = os.path.join(args.keep, f"forced-amplitude{scale:g}")
        runs.append((case(args, args.vstar_run, folder, ["--forced", "noise", "--forced-h-amplitude", f"{h:.6g}",
                                                          "--forced-alpha-amplitude", f"{alpha:g}",
                                                          "--forced-width", repr(WIDTH)]), folder))
    print(f"forced motion at M {args.mach:g}, V* {args.vstar_run:.4f}: alpha +-{ALPHA_AMPLITUDE} and "
          f"+-{ALPHA_AMPLITUDE / 2} deg ({args.keep})", flush=True)
    with ThreadPoolExecutor(2) as pool:
        seconds = list(pool.map(lambda r: run_once(*r), runs))
    return [os.path.join(folder, "forced-motion.csv") for _, folder in runs], seconds


def rom(args, records, integrator):
    out = os.path.join(args.keep, f"rom-{integrator}")
    command = [sys.executable, FLUTTER, "rom", records[0], "--linearity", records[1], "--density", "1",
               "--vstar", repr(args.vstar_run), "--vstar-by", "stiffness", "--structure-integrator", integrator,
               "--title", f"Isogai case A, M {args.mach:g} ({integrator})", "--out", out]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "rom.json")) as f:
        result = json.load(f)
    flutter = result["flutter"]
    if flutter:  # reported for the records' structure (omega_alpha = OMEGA_ALPHA), the speed following V*
        flutter["frequency_ratio"] = flutter["frequency"] * 2 * math.pi / OMEGA_ALPHA
    return result


def response(args, vstar):
    folder = os.path.join(args.keep, f"time-V{vstar:.5f}")
    seconds = run_once(case(args, vstar, folder, ["--forcing-amplitude", repr(ALPHA_AMPLITUDE)]), folder)
    t, x = read_history(os.path.join(folder, "section.csv"), "alpha", RELEASE)
    found = damping(t, x)
    return {"vstar": vstar, "zeta": found["zeta"], "log_decrement_zeta": found["log_decrement_zeta"],
            "frequency_ratio": found["frequency"] * 2 * math.pi / OMEGA_ALPHA, "seconds": seconds}


def confirm(args, vstar):
    pair = [vstar * (1 - SPREAD), vstar * (1 + SPREAD)]
    print(f"time-domain confirmation: V* {pair[0]:.4f} and {pair[1]:.4f}", flush=True)
    with ThreadPoolExecutor(2) as pool:
        low, high = pool.map(lambda v: response(args, v), pair)
    out = {"runs": [low, high], "straddles": low["zeta"] > 0 > high["zeta"]}
    # by both estimators: where the matrix pencil's dominant mode changes between the two (a
    # heavily damped one below, on the coarse mesh) the log decrement's crossing is the one to read
    for name, key in (("crossing", "zeta"), ("crossing_log_decrement", "log_decrement_zeta")):
        if low[key] != high[key]:
            out[name] = low["vstar"] + low[key] * (high["vstar"] - low["vstar"]) / (low[key] - high[key])
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, required=True)
    p.add_argument("--mesh", choices=["coarse", "thesis"], default="thesis")
    p.add_argument("--steps-per-period", type=int, default=200,
                   help="per plunge period (200: the low-Mach flutter mode is 2.3 times faster than at M 0.70)")
    p.add_argument("--vstar-run", type=float, help="V* of the forced runs (default: Theodorsen's flutter point)")
    p.add_argument("--confirm", action="store_true", help="two time-domain runs straddling the ROM's V*")
    p.add_argument("--keep", required=True, help="folder of the runs and results")
    p.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"))
    args = p.parse_args()
    started = time.time()
    linear = {"theodorsen": theodorsen.flutter_point(**SECTION)}
    if 0 < args.mach < 1:
        linear["possio"] = possio.flutter_point(args.mach, **SECTION)
    args.vstar_run = args.vstar_run or linear["theodorsen"]["vstar"]
    os.makedirs(args.keep, exist_ok=True)
    records, forced_seconds = forced_runs(args)
    summary = {"mach": args.mach, "mesh": args.mesh, "vstar_run": args.vstar_run, "forced_seconds": forced_seconds,
               "linear_theory": {k: v["vstar"] for k, v in linear.items()}}
    for integrator in ("exact", "newmark3"):
        result = rom(args, records, integrator)
        summary[integrator] = {k: result.get(k) for k in ("order", "fit_error", "order_change", "order_flutter_vstar",
                                                          "linearity_change", "linearity_flutter_vstar", "flutter")}
    flutter = summary["newmark3"]["flutter"]
    if args.confirm and flutter:
        summary["time_domain"] = confirm(args, flutter["vstar"])
    summary["seconds"] = time.time() - started
    with open(os.path.join(args.keep, "rom-summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    print_table(summary)
    if args.confirm and not (flutter and summary["time_domain"]["straddles"]):
        sys.exit("section_rom.py: the time-domain runs do not straddle the ROM's flutter point")


def print_table(s):
    print(f"\nIsogai case A, M {s['mach']:g}, {s['mesh']} mesh: flutter V* (frequency / omega_alpha)")
    for name in ("exact", "newmark3"):
        r = s[name]
        f = r["flutter"]
        if not f:
            print(f"  ROM ({name}): no crossing")
            continue
        print(f"  ROM ({name:8s}) {f['vstar']:.4f} ({f['frequency_ratio']:.3f})  order {r['order']}, fit "
              f"{r['fit_error']:.1e}, ARX+4: {r['order_flutter_vstar']:.4f}, half amplitude: "
              f"{r['linearity_flutter_vstar']:.4f} (GAF change {100 * r['linearity_change']:.2f} %)")
    for name, v in s["linear_theory"].items():
        rom = s["exact"]["flutter"]
        print(f"  {name:14s} {v:.4f}" + (f"   ROM (exact) {100 * (rom['vstar'] / v - 1):+.2f} %" if rom else ""))
    td = s.get("time_domain")
    if td:
        for r in td["runs"]:
            print(f"  time domain V* {r['vstar']:.4f}: zeta {r['zeta']:+.5f} (log decrement "
                  f"{r['log_decrement_zeta']:+.5f}), {r['frequency_ratio']:.3f} omega_alpha, {r['seconds']:.0f} s")
        rom = s["newmark3"]["flutter"]["vstar"]
        for key, how in (("crossing", "matrix pencil"), ("crossing_log_decrement", "log decrement")):
            if key in td:
                print(f"  time-domain crossing {td[key]:.4f} ({how}, linear between the two): ROM (newmark3) "
                      f"{100 * (rom / td[key] - 1):+.2f} %")
    print(f"  {s['seconds']:.0f} s in all (forced runs {', '.join(f'{x:.0f}' for x in s['forced_seconds'])} s)")


if __name__ == "__main__":
    main()
