"""What the Isogai ctests share: run responses with isogai_case.py and check that each one's
damping has the expected sign by both estimators (matrix pencil and logarithmic decrement).

    sign_check.run(cases, isogai_options, build, workdir)  ->  list of failure messages
    sign_check.main(cases, isogai_options, passed)  the ctest entry: --build, --workdir; exits 1 on failure

cases: (vstar, label, damped) triples; a NaN estimate (too few peaks to judge) is a failure.
"""
import argparse
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
from tether_flutter.damping import damping, read_history  # noqa: E402
from isogai_case import RELEASE  # noqa: E402



def response(vstar, options, build, workdir):
    folder = os.path.join(workdir, f"V{vstar:.4f}")
    command = [sys.executable, os.path.join(HERE, "isogai_case.py"), "--vstar", f"{vstar:.6f}", "--out", folder,
               "--build", build] + options
    with open(os.path.join(workdir, f"V{vstar:.4f}.log"), "w") as log:
        if subprocess.call(command, stdout=log, stderr=subprocess.STDOUT) != 0:
            sys.exit(f"the run at V* {vstar} failed; see {log.name}")
    t, x = read_history(os.path.join(folder, "section.csv"), "alpha", RELEASE)
    return damping(t, x)


def run(cases, options, build, workdir):
    os.makedirs(workdir, exist_ok=True)
    failures = []
    for vstar, label, damped in cases:
        r = response(vstar, options, build, workdir)
        print(f"V* {vstar:.4f} ({label}): zeta {r['zeta']:+.5f} (matrix pencil), "
              f"{r['log_decrement_zeta']:+.5f} (log decrement), {r['frequency']:.2f} Hz", flush=True)
        for name in ("zeta", "log_decrement_zeta"):
            if not math.isfinite(r[name]) or (r[name] > 0) != damped:
                failures.append(f"V* {vstar:.4f}: {name} = {r[name]:+.5f}, expected {'> 0' if damped else '< 0'}")
    return failures


def main(cases, options, passed):
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--workdir", required=True)
    args = p.parse_args()
    failures = run(cases, options, args.build, args.workdir)
    if failures:
        sys.exit("\n".join(failures))
    print(passed)
