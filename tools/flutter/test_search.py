#!/usr/bin/python3
"""Checks of the automated flutter search against responses of known damping (run by ctest).

The runner is this script itself (--respond CASE V* DIR [DURATION]): it writes a response whose
damping is a known function of V*, so the search must find the right zero to the tolerance with
a bounded number of runs. Cases:
  curved      one signal, curved zeta(V*) crossing at FLUTTER; started below, above (divergent
              first runs), from the envelope's low end, and with failing runs above 0.64;
  hump        modal coordinates; the least damped mode dips below zero between 0.471 and 0.529
              (a hump mode) where the coarse scan steps over it, recovers, and crosses for good at
              0.825: the hump's lower edge is the flutter point;
  crossing    two modes whose frequencies cross at V* 0.5; the one made of structural mode 2
              goes unstable at 0.7, below the other's frequency there: named by shape, mode 2
              (no start given: from the envelope's low end, 0.1);
  fast        the least damped mode (40 Hz, flat damping) is not the one that crosses (12 Hz, its
              damping falling to zero at 0.5): the scan follows each mode's trend, not the minimum's;
  estimated   the crossing case started from a cheap model's estimate: a model flutters 4 % higher,
              searched first by the tool itself;
  slow        the measured mode is slower than the --frequency guess: the record is run again
              longer until it holds --cycles cycles.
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
FLUTTER = 0.6137  # where the curved case's zeta(V*) changes sign


def frequency_of(vstar):
    """Hz, rising steeply with V* (so the flutter frequency must be interpolated, not averaged)."""
    return 5.0 + 50.0 * vstar


def zeta(vstar):
    d = vstar - FLUTTER
    return -0.05 * d - 0.3 * d * d


def hump_zeta(vstar):
    """A hump mode: a narrow dip below zero around V* 0.5 (between 0.4714 and 0.5286), damped
    again above it, and the crossing for good at 0.825."""
    return min(0.03 - 0.05 * math.exp(-((vstar - 0.5) / 0.04) ** 2), 0.03 - 0.4 * (vstar - 0.75))


HUMP_ZERO = 0.5 - 0.04 * math.sqrt(math.log(0.05 / 0.03))


def oscillation(t, zeta_, frequency, amplitude=1.0, phase=0.0):
    w = 2 * math.pi * frequency
    return amplitude * np.exp(-zeta_ * w * t) * np.cos(w * math.sqrt(1 - zeta_ ** 2) * t + phase)


def write_modal(folder, t, q, frequencies):
    with open(os.path.join(folder, "modal-history.csv"), "w") as f:
        f.write("# frequencies_hz: " + " ".join(str(x) for x in frequencies) + "\n")
        f.write("time," + ",".join(f"q{k + 1}" for k in range(q.shape[1])) + "\n")
        for k, row in enumerate(q):
            f.write(f"{t[k]:.6f}," + ",".join(f"{v:.9e}" for v in row) + "\n")


def respond(case, vstar, folder, duration=None, fail_above=None, blow_up=False):
    os.makedirs(folder, exist_ok=True)
    dt = 1e-3
    if case == "curved":
        frequency = frequency_of(vstar)
        fails = fail_above is not None and vstar > fail_above
        t = np.arange(0, (5 if fails and not blow_up else 8) / frequency, dt)
        x = oscillation(t, zeta(vstar), frequency)
        if fails and blow_up:  # the last excursion before the failure, far outside the linear range
            k = int(0.15 * len(x))
            x[-k:] = x[-k] - 40 * np.max(np.abs(x)) * np.linspace(0, 1, k)
        with open(os.path.join(folder, "section.csv"), "w") as f:
            f.write("t,alpha\n")
            for a, b in zip(t, x):
                f.write(f"{a:.6f},{b:.9e}\n")
        if fails:
            sys.exit(3)
        return
    t = np.arange(0, float(duration) if duration else 0.6, dt)
    if case == "hump":  # mode 1 (10 Hz) the hump mode, mode 2 (30 Hz) well damped
        a, b = oscillation(t, hump_zeta(vstar), 12.0), oscillation(t, 0.08, 28.0, 0.5, 0.3)
        write_modal(folder, t, np.column_stack([a + 0.2 * b, 0.1 * a + b]), [10.0, 30.0])
    elif case == "crossing":  # branch A (mode 1) rises 10 -> 25 Hz, branch B (mode 2) falls 30 -> 15 Hz
        fa, fb = 10.0 + 15.0 * vstar / 1.0, 30.0 - 15.0 * vstar / 1.0
        za, zb = 0.06, 0.04 - 0.2 * (vstar - 0.5)  # B: zero at 0.7
        a, b = oscillation(t, za, fa), oscillation(t, zb, fb, 0.7, 0.4)
        write_modal(folder, t, np.column_stack([a + 0.3 * b, 0.2 * a + b]), [10.0, 30.0])
    elif case == "fast":  # the least damped mode (40 Hz, mode 2) is not the one that crosses (12 Hz, mode 1)
        a = oscillation(t, 0.1 - 0.5 * (vstar - 0.3), 12.0)
        b = oscillation(t, 0.02, 40.0, 0.5, 0.2)
        write_modal(folder, t, np.column_stack([a + 0.1 * b, 0.1 * a + b]), [10.0, 42.0])
    elif case == "slow":  # 6 Hz mode, the caller guessed 20 Hz
        a = oscillation(t, 0.02 - 0.1 * (vstar - 0.5), 6.0)
        write_modal(folder, t, np.column_stack([a, 0.05 * a]), [6.0, 30.0])


def search(workdir, options, runner_case="curved", extra_runner="", expect_failure=False):
    runner = f"/usr/bin/python3 {os.path.abspath(__file__)} --respond {runner_case} {{vstar}} {{dir}} {extra_runner}"
    out = subprocess.run([TOOL, "search", "--runner", runner, "--workdir", workdir, *options],
                         capture_output=True, text=True, timeout=240)
    if expect_failure:
        return out.returncode, out.stdout + out.stderr
    if out.returncode != 0:
        sys.exit(f"search failed ({out.returncode}):\n{out.stdout}\n{out.stderr}")
    with open(os.path.join(workdir, "flutter.json")) as f:
        return json.load(f), out.stdout


def check_curved(root, failures):
    cases = (("start 0.5, 2 jobs", ["--start", "0.5", "--factor", "1.1"], 2, 10),
             ("start 0.5, 1 job", ["--start", "0.5", "--factor", "1.1"], 1, 10),
             ("start 0.75 (divergent), 2 jobs", ["--start", "0.75", "--factor", "1.1"], 2, 12),
             ("an estimate 2 % high", ["--estimate", "0.626"], 2, 6))
    for name, options, jobs, most in cases:
        work = os.path.join(root, name.replace(" ", "_"))
        result, log = search(work, options + ["--jobs", str(jobs)])
        error = result["flutter_vstar"] / FLUTTER - 1
        lo, hi = result["bracket"]
        print(f"{name}: flutter V* {result['flutter_vstar']:.5f} ({100 * error:+.3f} %), band "
              f"{result['band'][0]:.5f}-{result['band'][1]:.5f}, {result['frequency_hz']:.4f} Hz, {result['runs']} runs")
        if not lo < FLUTTER < hi or (hi - lo) / hi > 0.005 or abs(error) > 0.001:
            failures.append(f"{name}: flutter V* {result['flutter_vstar']}, bracket {lo}-{hi}")
        if abs(result["frequency_hz"] - frequency_of(FLUTTER)) > 0.01:
            failures.append(f"{name}: flutter frequency {result['frequency_hz']} Hz")
        if result["runs"] > most:
            failures.append(f"{name}: {result['runs']} runs (at most {most} expected)")
        again, log = search(work, options + ["--jobs", str(jobs)])
        if "running V*" in log or again["runs"] != result["runs"]:
            failures.append(f"{name}: the resumed search ran again:\n{log}")
    # the cache key: another runner option is another run, never the old result
    work = os.path.join(root, "start_0.5,_2_jobs")
    _, log = search(work, ["--start", "0.5", "--factor", "1.1", "--jobs", "2"], extra_runner="--fail-above 5")
    if "running V*" not in log:
        failures.append("a changed runner command reused the old runs")
    # failing runs above 0.64 grew before they failed: divergent, not errors
    result, log = search(os.path.join(root, "runaway"), ["--start", "0.5", "--factor", "1.1", "--jobs", "2"],
                         extra_runner="--fail-above 0.64")
    lo, hi = result["bracket"]
    print(f"runs above V* 0.64 fail: flutter V* {result['flutter_vstar']:.5f}, "
          f"{log.count('counted as divergent')} failed run(s) counted as divergent")
    if not lo < FLUTTER < hi or "counted as divergent" not in log:
        failures.append(f"a divergent run that failed stopped or misled the search:\n{log}")
    # ... also when the last excursion before the failure hides the growth from the estimators
    result, log = search(os.path.join(root, "runaway-blow-up"), ["--start", "0.5", "--factor", "1.1", "--jobs", "2"],
                         extra_runner="--fail-above 0.64 --blow-up", expect_failure=True)
    print(f"runs above V* 0.64 fail after a blow-up: exit {result}, "
          f"{log.count('counted as divergent')} failed run(s) counted as divergent")
    if result != 0 or "counted as divergent" not in log:
        failures.append(f"a divergent run that blew up before it failed stopped the search:\n{log}")
    code, log = search(os.path.join(root, "damped-failure"), ["--start", "0.5", "--jobs", "2"], extra_runner="--fail-above 0.52",
                       expect_failure=True)
    if code == 0 or "does not show a runaway" not in log:
        failures.append(f"a failed damped run did not stop the search (exit {code}):\n{log}")


def check_confirmation(root, failures):
    """A trusted estimate (0.5 % high) confirmed in two runs: --estimate-spread 0.01 with --tolerance 0.02."""
    result, log = search(os.path.join(root, "confirmation"), ["--estimate", f"{1.005 * FLUTTER:.5f}",
                                                              "--estimate-spread", "0.01", "--tolerance", "0.02",
                                                              "--jobs", "2"])
    lo, hi = result["bracket"]
    error = result["flutter_vstar"] / FLUTTER - 1
    print(f"a confirmation of an estimate 0.5 % high: flutter V* {result['flutter_vstar']:.5f} "
          f"({100 * error:+.3f} %), bracket {lo:.5f}-{hi:.5f}, {result['runs']} runs")
    if result["runs"] != 2 or not lo < FLUTTER < hi or abs(error) > 0.002:
        failures.append(f"the confirmation: {result['runs']} runs, bracket {lo}-{hi}, V* {result['flutter_vstar']}")


def check_modal(root, failures):
    modal = ["--history", "modal-history.csv", "--modal", "q*", "--time-column", "time", "--after", "0.01",
             "--jobs", "2"]
    hump_zero = HUMP_ZERO
    result, log = search(os.path.join(root, "hump"), modal + ["--start", "0.3"], "hump")
    print(f"hump mode: flutter V* {result['flutter_vstar']:.4f} (the dip starts at {hump_zero:.4f}), "
          f"mode {result['flutter_mode']}, {result['runs']} runs, crossings "
          f"{[round(c['vstar'], 4) for c in result['crossings']]}")
    if abs(result["flutter_vstar"] / hump_zero - 1) > 0.006 or "probing" not in log:
        failures.append(f"hump mode: flutter V* {result['flutter_vstar']}, expected {hump_zero:.4f}:\n{log}")
    result, log = search(os.path.join(root, "crossing"), modal, "crossing")  # from the envelope's low end
    print(f"two branches crossing in frequency: flutter V* {result['flutter_vstar']:.4f} (0.7), "
          f"{result['frequency_hz']:.2f} Hz, mode {result['flutter_mode']}")
    if abs(result["flutter_vstar"] / 0.7 - 1) > 0.005 or not result["flutter_mode"].startswith("mode 2"):
        failures.append(f"crossing branches: {result['flutter_vstar']}, {result['flutter_mode']}")
    # re-analysed from its results.json alone (tether-flutter crossings): the same crossing
    out = subprocess.run([sys.executable, os.path.join(HERE, "tether-flutter"), "crossings",
                          os.path.join(root, "crossing", "results.json")], capture_output=True, text=True)
    table = json.loads(out.stdout) if out.returncode == 0 else []
    lowest = table[0] if table else None
    print(f"  re-analysed: {[(c['branch'], round(c['vstar'], 4)) for c in table]}")
    if not lowest or abs(lowest["vstar"] / result["flutter_vstar"] - 1) > 1e-9 or \
            not lowest["branch"].startswith("mode 2"):
        failures.append(f"tether-flutter crossings disagrees with the search: {table} {out.stderr}")
    result, log = search(os.path.join(root, "fast"), modal + ["--start", "0.3"], "fast")
    print(f"the least damped mode is not the one that crosses: flutter V* {result['flutter_vstar']:.4f} (0.5), "
          f"mode {result['flutter_mode']}, {result['runs']} runs")
    if abs(result["flutter_vstar"] / 0.5 - 1) > 0.005 or not result["flutter_mode"].startswith("mode 1") \
            or result["runs"] > 6:
        failures.append(f"fast least-damped mode: {result['flutter_vstar']}, {result['flutter_mode']}, "
                        f"{result['runs']} runs:\n{log}")
    # a cheap model flutters 4 % higher (its responses are the case's at V*/1.04): searched first
    cheap = f"/usr/bin/python3 {os.path.abspath(__file__)} --respond crossing {{vstar}} {{dir}} --scale 1.04"
    result, log = search(os.path.join(root, "estimated"), modal + ["--estimate-runner", cheap], "crossing")
    main_runs = result["runs"]
    print(f"from a cheap model's estimate: flutter V* {result['flutter_vstar']:.4f} (0.7), {main_runs} runs "
          f"after the cheap model's search")
    if abs(result["flutter_vstar"] / 0.7 - 1) > 0.005 or main_runs > 6 or "the cheap model flutters at V* 0.72" not in log:
        failures.append(f"the estimate from a cheap model: {result['flutter_vstar']}, {main_runs} runs:\n{log}")
    work = os.path.join(root, "slow")
    result, log = search(work, modal + ["--start", "0.5", "--frequency", "20", "--cycles", "4"], "slow",
                         extra_runner="{duration}")
    print(f"slow mode: {result['fewest_cycles']:.2f} cycles in the bracket's records "
          f"({log.count('again with')} runs repeated longer)")
    if result["fewest_cycles"] < 3.95 or "again with" not in log:
        failures.append(f"slow mode: {result['fewest_cycles']} cycles:\n{log}")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--respond", nargs="+", metavar="CASE VSTAR DIR [DURATION]")
    p.add_argument("--fail-above", type=float)
    p.add_argument("--blow-up", action="store_true", help="with --fail-above: a huge last excursion before failing")
    p.add_argument("--scale", type=float, default=1.0, help="respond at V* as the case does at V*/scale")
    args = p.parse_args()
    if args.respond:
        case, vstar, folder = args.respond[:3]
        respond(case, float(vstar) / args.scale, folder, args.respond[3] if len(args.respond) > 3 else None,
                args.fail_above, args.blow_up)
        return
    failures = []
    with tempfile.TemporaryDirectory() as root:
        from tether_flutter.search import Search
        s = Search(argparse.Namespace(workdir=root, tolerance=0.005, jobs=2))
        for lo, hi, estimate in ((0.75, 0.825, 0.8213), (0.75, 0.825, 0.7501), (0.60, 0.62, 0.61)):
            pair = s.straddling(lo, hi, estimate)
            width = (pair[1] - pair[0]) / estimate
            if not lo < pair[0] < pair[1] < hi or not 0.004 < width < 0.005:
                failures.append(f"pair {pair} for the bracket {lo}-{hi} and the estimate {estimate}")
    with tempfile.TemporaryDirectory() as root:
        check_curved(root, failures)
        check_confirmation(root, failures)
        check_modal(root, failures)
    if failures:
        sys.exit("\n".join(failures))
    print("flutter search: all checks passed")


if __name__ == "__main__":
    main()
