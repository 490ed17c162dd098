#!/usr/bin/python3
"""The Isogai ROM in a ctest: on the coarse C-mesh at M 0.3, one forced-noise run (and its half-
amplitude twin) identifies the section's aerodynamics (section_rom.py), and two coupled
time-domain responses at the ROM's flutter V* (Newmark-stepped structure, as they are) -1 % and
+1 % must be damped and divergent by both estimators — the ROM predicts the time domain's
flutter point to 1 % without any reference value. The coarse mesh is far too dissipative for the
physics (its flutter V* is ~9 % above Theodorsen's); this checks the chain: prescribed motion,
record, identification, the stiffness sweep, the similarity to the time-domain runs' V*.

    rom_check.py --build BUILD_DIR --workdir DIR
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--workdir", required=True)
    args = p.parse_args()
    code = subprocess.call([sys.executable, os.path.join(HERE, "section_rom.py"), "--mach", "0.3", "--mesh", "coarse",
                            "--confirm", "--keep", args.workdir, "--build", args.build])
    with open(os.path.join(args.workdir, "rom-summary.json")) as f:
        summary = json.load(f)
    failures = [] if code == 0 else ["section_rom.py failed or the runs do not straddle the ROM's V*"]
    for run in summary.get("time_domain", {}).get("runs", []):
        damped = run["vstar"] < summary["newmark3"]["flutter"]["vstar"]
        for name in ("zeta", "log_decrement_zeta"):
            if not math.isfinite(run[name]) or (run[name] > 0) != damped:
                failures.append(f"V* {run['vstar']:.4f}: {name} {run[name]:+.5f}, expected {'> 0' if damped else '< 0'}")
    if failures:
        sys.exit("\n".join(failures))
    print("Isogai ROM check: the coupled responses 1 % below and above the ROM's flutter point are damped and divergent")
