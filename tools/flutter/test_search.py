#!/usr/bin/python3
"""Checks of the automated flutter search against responses of known damping (run by ctest).

The runner is this script itself (--respond V* DIR): it writes a decaying or growing oscillation
whose damping ratio is a known, curved function of V*, so the search must find its zero to the
tolerance, with a bounded number of runs, resume without running again, and scan down from a
divergent start. With --fail-above the runner stops part-way and exits with an error above that
V* (as the flow solver does when a divergent response runs away): the search must count such a
run as divergent if its history grew, and stop if a damped run fails.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "tether-flutter")
FLUTTER = 0.6137  # where zeta(V*) below changes sign


def frequency_of(vstar):
    """The mode's frequency, Hz, rising steeply with V* (so the flutter frequency must be
    interpolated at the flutter V*, not averaged over the bracket)."""
    return 5.0 + 50.0 * vstar


def zeta(vstar):
    """Damped below FLUTTER, divergent above, with curvature (so the secant is not exact)."""
    d = vstar - FLUTTER
    return -0.05 * d - 0.3 * d * d


def respond(vstar, folder, fail_above=None):
    os.makedirs(folder, exist_ok=True)
    frequency, dt = frequency_of(vstar), 1e-3
    w = 2 * math.pi * frequency
    fails = fail_above is not None and vstar > fail_above
    t = np.arange(0, (5 if fails else 8) / frequency, dt)
    x = np.exp(-zeta(vstar) * w * t) * np.cos(w * t)
    with open(os.path.join(folder, "section.csv"), "w") as f:
        f.write("t,alpha\n")
        for a, b in zip(t, x):
            f.write(f"{a:.6f},{b:.9e}\n")
    if fails:
        sys.exit(3)


def search(workdir, start, jobs, fail_above=None, expect_failure=False):
    runner = f"/usr/bin/python3 {os.path.abspath(__file__)} --respond {{vstar}} {{dir}}"
    if fail_above is not None:
        runner += f" --fail-above {fail_above}"
    out = subprocess.run([TOOL, "search", "--runner", runner, "--start", str(start), "--workdir", workdir,
                          "--jobs", str(jobs)], capture_output=True, text=True, timeout=120)
    if expect_failure:
        return out.returncode, out.stdout + out.stderr
    if out.returncode != 0:
        sys.exit(f"search failed ({out.returncode}):\n{out.stdout}\n{out.stderr}")
    with open(os.path.join(workdir, "flutter.json")) as f:
        return json.load(f), out.stdout


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--respond", nargs=2, metavar=("VSTAR", "DIR"))
    p.add_argument("--fail-above", type=float)
    args = p.parse_args()
    if args.respond:
        respond(float(args.respond[0]), args.respond[1], args.fail_above)
        return
    failures = []
    # The refinement pair around an estimate next to the bracket's end keeps its width (it once
    # collapsed to 0.8214, 0.8213 for the bracket 0.75-0.825 and the estimate 0.8213).
    with tempfile.TemporaryDirectory() as root:
        from tether_flutter.search import Search
        s = Search(argparse.Namespace(workdir=root, tolerance=0.005, jobs=2))
        for lo, hi, estimate in ((0.75, 0.825, 0.8213), (0.75, 0.825, 0.7501), (0.60, 0.62, 0.61)):
            pair = s.straddling(lo, hi, estimate)
            width = (pair[1] - pair[0]) / estimate
            print(f"bracket {lo}-{hi}, estimate {estimate}: pair {pair[0]:.5f}, {pair[1]:.5f} ({100 * width:.2f} %)")
            if not lo < pair[0] < pair[1] < hi or not 0.004 < width < 0.005:
                failures.append(f"pair {pair} for the bracket {lo}-{hi} and the estimate {estimate}")
    with tempfile.TemporaryDirectory() as root:
        # 0.5585: the second scan run lands just past the crossing, so the first secant estimate lies
        # next to the bracket's divergent end.
        for jobs, start, most in ((2, 0.5, 10), (1, 0.5, 10), (2, 0.75, 12), (2, 0.5585, 6)):
            work = os.path.join(root, f"jobs{jobs}-start{start}")
            result, log = search(work, start, jobs)
            error = result["flutter_vstar"] / FLUTTER - 1
            lo, hi = result["bracket"]
            print(f"jobs {jobs}, start {start}: flutter V* {result['flutter_vstar']:.5f} ({100 * error:+.3f} %), "
                  f"bracket {lo:.5f}-{hi:.5f}, {result['frequency_hz']:.4f} Hz, {result['runs']} runs")
            if not lo < FLUTTER < hi or (hi - lo) / hi > 0.005:
                failures.append(f"jobs {jobs}, start {start}: bracket {lo}-{hi} misses {FLUTTER} or is too wide")
            if abs(error) > 0.001:
                failures.append(f"jobs {jobs}, start {start}: flutter V* {result['flutter_vstar']} off by {error:.2%}")
            if abs(result["frequency_hz"] - frequency_of(FLUTTER)) > 0.01:
                failures.append(f"jobs {jobs}, start {start}: flutter frequency {result['frequency_hz']} Hz, "
                                f"expected {frequency_of(FLUTTER):.4f}")
            if result["runs"] > most:
                failures.append(f"jobs {jobs}, start {start}: {result['runs']} runs (at most {most} expected)")
            again, log = search(work, start, jobs)  # resumes: everything is already there
            if "running V*" in log or again["runs"] != result["runs"]:
                failures.append(f"jobs {jobs}, start {start}: the resumed search ran again:\n{log}")
    with tempfile.TemporaryDirectory() as root:
        # every run above 0.64 grows for 5 cycles and fails: the scan's 0.6655 is one of them
        work = os.path.join(root, "runaway")
        result, log = search(work, 0.5, 2, fail_above=0.64)
        lo, hi = result["bracket"]
        print(f"runs above V* 0.64 fail: flutter V* {result['flutter_vstar']:.5f}, bracket {lo:.5f}-{hi:.5f}, "
              f"{result['runs']} runs, {log.count('counted as divergent')} failed run(s) counted as divergent")
        if not lo < FLUTTER < hi or "counted as divergent" not in log:
            failures.append(f"a divergent run that failed stopped or misled the search:\n{log}")
        again, log = search(work, 0.5, 2, fail_above=0.64)
        if "running V*" in log:
            failures.append(f"the resumed search ran the failed, divergent run again:\n{log}")
        # a damped run that fails is an error, not a result
        code, log = search(os.path.join(root, "damped-failure"), 0.5, 2, fail_above=0.52, expect_failure=True)
        print(f"a damped run fails: the search exits {code}")
        if code == 0 or "does not show a runaway" not in log:
            failures.append(f"a failed damped run did not stop the search (exit {code}):\n{log}")
    if failures:
        sys.exit("\n".join(failures))
    print("flutter search: all checks passed")


if __name__ == "__main__":
    main()
