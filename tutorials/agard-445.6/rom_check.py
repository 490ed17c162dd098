#!/usr/bin/python3
"""The reduced-order model against the time-domain search, CI-sized (ctest tutorial.agard_rom_check).

The coarse mesh (as regression_check.py), M 0.499, the plate's four wind-off modes: one forced-motion
run (agard_rom.py's settings) and its model, the structure stepped by the coupled runs'
three-level Newmark. Its flutter V* must lie within BAND of the coarse-mesh time-domain search's
(regression_check.REFERENCE_VSTAR, the full plate, 4-cycle records): two methods, one chain — the
check fails when the forced-motion path, the identification or the flutter solution breaks, or
when the two methods drift apart. (On the quick mesh the two agree to 0.0-0.9 % at five Mach
numbers: README, "Reduced-order model".)

    rom_check.py --build BUILD --workdir DIR
"""
import argparse
import os
import sys
import types

import agard_rom
import experiment
from agard_flutter import wind_off_modes
from make_mesh import fresh_workdir_with_mesh
from regression_check import REFERENCE_VSTAR
from tether_flutter import rom_analysis, rom_flutter
from tether_flutter.rom_records import read_forced_motion
from tether_flutter.runs import run_once

HERE = os.path.dirname(os.path.abspath(__file__))
BAND = 0.02  # relative: the ROM's flutter V* against the search's


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", required=True)
    p.add_argument("--workdir", required=True)
    args = p.parse_args()
    mesh = fresh_workdir_with_mesh(args.workdir, "coarse")
    options = types.SimpleNamespace(build=os.path.abspath(args.build),
                                    plate_file=os.path.join(HERE, "data", "agard-plate-12x20-spain-g12.bdf"))
    modes = wind_off_modes(options, args.workdir)
    folder = os.path.join(args.workdir, "forced")
    run_once(agard_rom.forced_case(options, 0.499, mesh, modes, REFERENCE_VSTAR) + ["--out", folder, "--timeout", "400"],
             folder)
    record = read_forced_motion(os.path.join(folder, "structure-output", "forced-motion.csv"))
    density = experiment.conditions(0.499, REFERENCE_VSTAR)["density"]
    model = rom_analysis.identify_records([record], density, agard_rom.ARX_ORDER)
    found = {}
    for integrator in ("newmark3", "exact"):
        found[integrator] = rom_flutter.flutter_point(model, record.structure(integrator), REFERENCE_VSTAR,
                                                      2 * REFERENCE_VSTAR)
    newmark, exact = found["newmark3"], found["exact"]
    if not newmark:
        sys.exit(f"[agard rom] no flutter crossing up to V* {2 * REFERENCE_VSTAR:.3f} (model order {model.order}, "
                 f"fit error {model.fit_error:.1e})")
    error = newmark["vstar"] / REFERENCE_VSTAR - 1
    print(f"[agard rom] model order {model.order}, fit error {model.fit_error:.1e}; flutter V* {newmark['vstar']:.4f} "
          f"at {newmark['frequency']:.2f} Hz (Newmark-stepped structure; exactly stepped: "
          f"{exact['vstar'] if exact else float('nan'):.4f}); the coarse-mesh search {REFERENCE_VSTAR:.4f} "
          f"({100 * error:+.2f} %)")
    if abs(error) > BAND:
        sys.exit(f"the ROM's flutter V* {newmark['vstar']:.4f} is off the search's {REFERENCE_VSTAR:.4f} by more than "
                 f"{100 * BAND:.0f} %")
    print("[agard rom] passed")


if __name__ == "__main__":
    main()
