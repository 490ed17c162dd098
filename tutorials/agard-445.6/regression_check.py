#!/usr/bin/python3
"""A regression check of the whole AGARD chain, CI-sized (ctest tutorial.agard_flutter_regression):
the coarse mesh (make_mesh.py --size coarse, 20 mm wall elements, ~4k nodes), M 0.499, the FE plate,
the tutorial's coupling and damping analysis, two coupled responses run side by side at the
regression reference's V* minus and plus BAND (5 %). The first must be damped and the second
divergent (the least damped mode, from the modal coordinates), and the crossing mode's damping
(followed by shape) must reach zero between them within ZERO_BAND (2 %) of the reference: the
check fails when the chain's flutter point moves by more.

    regression_check.py --build BUILD --workdir DIR

The reference is not a validation value (that is the experiment's, for the quick and fine
meshes: README); it is what this chain gave on the coarse mesh when the check was written:
REFERENCE_VSTAR from `agard_flutter.py --mesh coarse --mach 0.499 --tolerance 0.01` (see
README, "Regression check"). A deliberate change of the chain that moves it must say so and
update REFERENCE_VSTAR with the new search's value.
"""
import argparse
import concurrent.futures
import os
import subprocess
import sys

from tether_flutter import tracking
from tether_flutter.analysis import analyse_modal_history

from make_mesh import fresh_workdir_with_mesh

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE_VSTAR = 0.4465  # regression reference: the coarse-mesh search of 2026-12-18 (README, "Regression check")
BAND = 0.05  # relative: where the two runs are (their signs must differ)
ZERO_BAND = 0.02  # relative: the interpolated zero's (linear over the 10 % gap: 0.02 % off the search's zero here)


def run(build, workdir, mesh, vstar):
    out = os.path.join(workdir, f"V{vstar:.5f}")
    command = [sys.executable, os.path.join(HERE, "agard_case.py"), "--mach", "0.499", "--vstar", f"{vstar:.6f}",
               "--duration", "0.22", "--mesh-file", mesh, "--out", out, "--build", build, "--timeout", "240"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        raise RuntimeError(f"V* {vstar}: exit {done.returncode}\n{done.stdout[-3000:]}{done.stderr[-2000:]}")
    return analyse_modal_history(os.path.join(out, "structure-output", "modal-history.csv"), after=0.02)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", required=True)
    p.add_argument("--workdir", required=True)
    args = p.parse_args()
    mesh = fresh_workdir_with_mesh(args.workdir, "coarse")
    low, high = REFERENCE_VSTAR * (1 - BAND), REFERENCE_VSTAR * (1 + BAND)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        below, above = pool.map(lambda v: run(os.path.abspath(args.build), args.workdir, mesh, v), (low, high))
    # the zero of the crossing mode's damping, followed by shape from the divergent run down (the
    # least damped mode of the damped run is another one: the 79 Hz second torsion)
    za, zb = below["zeta"], above["zeta"]
    branch = tracking.unstable_branch([dict(below, vstar=low), dict(above, vstar=high)], low, high)
    if branch and len(branch["points"]) == 2:
        za, zb = branch["points"][0][1]["zeta"], branch["points"][1][1]["zeta"]
    zero = low + (high - low) * za / (za - zb)
    print(f"[agard regression] V* {low:.4f}: zeta {below['zeta']:+.5f} ({below['mode']}, {below['frequency']:.2f} Hz); "
          f"V* {high:.4f}: zeta {above['zeta']:+.5f} ({above['mode']}, {above['frequency']:.2f} Hz); "
          f"zero at V* {zero:.4f}, reference {REFERENCE_VSTAR:.4f} ({100 * (zero / REFERENCE_VSTAR - 1):+.2f} %)")
    failures = []
    if not below["zeta"] > 0:
        failures.append(f"V* {low:.4f} ({100 * BAND:.0f} % below the reference) is not damped: the flutter point "
                        "moved down by more than the band")
    if not above["zeta"] < 0:
        failures.append(f"V* {high:.4f} ({100 * BAND:.0f} % above the reference) is not divergent: the flutter point "
                        "moved up by more than the band")
    if not failures and not za > 0 > zb:
        failures.append("the crossing mode could not be followed from the divergent run to the damped one")
    if not failures and abs(zero / REFERENCE_VSTAR - 1) > ZERO_BAND:
        failures.append(f"the interpolated flutter V* {zero:.4f} is off the reference by more than {100 * ZERO_BAND:.0f} %")
    if failures:
        sys.exit("\n".join(failures))
    print("[agard regression] passed")


if __name__ == "__main__":
    main()
