#!/usr/bin/python3
"""The reduced-order model against coupled time-domain responses of the same structure at one Mach number.

    rom_validation.py [--mach 0.499] [--vstars 0.422561 0.433324 0.441194] [--workdir runs/rom-validation]

Runs (each once, kept by its command line in WORKDIR):
- the forced-motion run of agard_rom.py (the plate's four modes, noise) at --reference V*, and the
  same at half the amplitude (the linearity check);
- a free response of the same four-mode structure (agard_case.py --structure plate-modes) at each
  of --vstars, long enough for >= 6 cycles of the flutter mode after the pulse (--duration).
Then every mode's damping and frequency of each response (tether_flutter.analysis, the search's
own analysis) against the ROM's branch of the same shape at that V* — the ROM's structure stepped
by the responses' own three-level Newmark, and exactly — and the ROM's flutter V* from each
record. Writes results/rom-validation-M<mach>.csv (one row per response and mode) and .json.
The default V* are the time-domain sweep's runs about M 0.499's crossing (results/sweep-quick-plate).
"""
import argparse
import csv
import json
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import agard_rom
import experiment
from agard_flutter import wind_off_modes
from tether_flutter import rom_analysis, rom_flutter
from tether_flutter.analysis import analyse_modal_history
from tether_flutter.modal import mac
from tether_flutter.rom_records import read_forced_motion
from tether_flutter.runs import run_once

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")


def free_response(args, mesh, modes, vstar):
    return [sys.executable, os.path.join(HERE, "agard_case.py"), "--mach", str(args.mach), "--vstar", f"{vstar:.6f}",
            "--duration", str(args.duration), "--mesh-file", mesh, "--structure", "plate-modes", "--modes-file", modes,
            "--build", os.path.abspath(args.build)]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, default=0.499)
    p.add_argument("--vstars", type=float, nargs="+", default=[0.422561, 0.433324, 0.441194])
    p.add_argument("--reference", type=float, default=0.4375, help="V* (density) of the forced runs")
    p.add_argument("--duration", type=float, default=0.35, help="s of each free response")
    p.add_argument("--workdir", default=os.path.join(HERE, "runs", "rom-validation"))
    p.add_argument("--plate-file", default=os.path.join(ROOT, "tutorials", "agard-445.6", "data",
                                                        "agard-plate-12x20-spain-g12.bdf"))
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--results", default=os.path.join(HERE, "results"))
    args = p.parse_args()
    workdir = os.path.abspath(args.workdir)
    os.makedirs(workdir, exist_ok=True)
    mesh = os.path.join(HERE, "mesh", "agard-quick.msh")
    modes = wind_off_modes(args, workdir)
    jobs = {"forced": agard_rom.forced_case(args, args.mach, mesh, modes, args.reference),
            "forced-half": agard_rom.forced_case(args, args.mach, mesh, modes, args.reference,
                                                 amplitude=agard_rom.AMPLITUDE / 2)}
    for v in args.vstars:
        jobs[f"free-V{v:.6f}"] = free_response(args, mesh, modes, v)

    def run(name):
        folder = os.path.join(workdir, name)
        seconds = run_once(jobs[name] + ["--out", folder], folder)
        print(f"rom-validation: {name} done ({seconds:.0f} s)", flush=True)
        return seconds

    with ThreadPoolExecutor(2) as pool:
        seconds = dict(zip(jobs, pool.map(run, list(jobs))))
    density = experiment.conditions(args.mach, args.reference)["density"]
    full = read_forced_motion(os.path.join(workdir, "forced", "structure-output", "forced-motion.csv"))
    half = read_forced_motion(os.path.join(workdir, "forced-half", "structure-output", "forced-motion.csv"))
    model, result = rom_analysis.analyse([full], density, args.reference, agard_rom.ARX_ORDER,
                                         vmax=2 * args.reference, linearity_records=[half])
    responses = {v: analyse_modal_history(os.path.join(workdir, f"free-V{v:.6f}", "structure-output", "history.csv"),
                                          0.02, "time", "q*") for v in args.vstars}
    rows = []
    for integrator in ("newmark3", "exact"):
        branches = rom_flutter.sweep(model, full.structure(integrator), args.reference, args.vstars)
        for v, response in responses.items():
            for mode in response["modes"]:
                shape = [complex(a, b) for a, b in mode["shape"]]
                at = lambda b: dict(b["points"])[v]
                best = max(branches, key=lambda b: mac([complex(x, y) for x, y in at(b)["shape"]], shape))
                rom = at(best)
                rows.append({"structure_integrator": integrator, "vstar": v, "time_domain_frequency_hz": mode["frequency"],
                             "time_domain_zeta": mode["zeta"], "rom_branch": best["name"], "rom_frequency_hz": rom["frequency"],
                             "rom_zeta": rom["zeta"], "zeta_difference": rom["zeta"] - mode["zeta"],
                             "frequency_difference_percent": 100 * (rom["frequency"] / mode["frequency"] - 1),
                             "cycles": response.get("cycles")})
    newmark = rom_flutter.flutter_point(model, full.structure("newmark3"), args.reference, 2 * args.reference)
    summary = {"mach": args.mach, "reference_vstar": args.reference, "model_order": model.order,
               "fit_error": model.fit_error, "linearity_change": result["linearity_change"],
               "flutter_vstar_exact": result["flutter"]["vstar"], "flutter_frequency_exact": result["flutter"]["frequency"],
               "flutter_vstar_newmark3": newmark["vstar"], "flutter_frequency_newmark3": newmark["frequency"],
               "flutter_vstar_half_amplitude": result["linearity_flutter_vstar"], "run_seconds": seconds}
    os.makedirs(args.results, exist_ok=True)
    stem = os.path.join(args.results, f"rom-validation-M{args.mach:.3f}")
    with open(stem + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    with open(stem + ".json", "w") as f:
        json.dump(summary, f, indent=1)
    for r in rows:
        if r["structure_integrator"] == "newmark3":
            print(f"V* {r['vstar']:.4f} {r['rom_branch']}: time domain {r['time_domain_frequency_hz']:.2f} Hz "
                  f"zeta {r['time_domain_zeta']:+.4f}; ROM {r['rom_frequency_hz']:.2f} Hz {r['rom_zeta']:+.4f} "
                  f"(d zeta {r['zeta_difference']:+.4f}, d f {r['frequency_difference_percent']:+.2f} %)")
    print(json.dumps(summary, indent=1))
    print(f"rom-validation: {stem}.csv, .json")


if __name__ == "__main__":
    main()
