#!/usr/bin/python3
"""A convergence study of the AGARD chain at one speed index: the same response with one setting
changed at a time (mesh, time step, sub-iterations, ...), the crossing mode's damping of each.

    convergence_study.py --mach 0.96 --vstar 0.31 --duration 0.3 \
        --variant "base=" --variant "dt 0.001=--dt 0.001" --variant "fine=--mesh fine" \
        --csv results/convergence-M0.960.csv [--jobs 2] [--workdir runs/convergence]

Each variant is NAME=AGARD_CASE_OPTIONS (agard_case.py's options on top of the study's). Runs are
kept in WORKDIR/<name>/ and not run again when their command is the same (runner.log's first
line); the CSV (one row per variant: name, options, zeta of the mode that crosses — the least
damped one in the base run, followed into each variant by shape and frequency — its band, the
frequency, the run's seconds and flow summary) is what the README's tables are made from.
"""
import argparse
import concurrent.futures
import csv
import os
import shlex
import sys

from tether_flutter.analysis import analyse_modal_history
from tether_flutter.modal import match
from tether_flutter.runs import RunFailed, read_run_summary, run_once
from tether_flutter.tracking import shape_of

HERE = os.path.dirname(os.path.abspath(__file__))


def command_of(args, options, folder):
    return ([sys.executable, os.path.join(HERE, "agard_case.py"), "--mach", str(args.mach), "--vstar", str(args.vstar),
             "--duration", str(args.duration), "--build", os.path.abspath(args.build)] + shlex.split(args.common)
            + shlex.split(options) + ["--out", folder])


def run(args, name, options):
    folder = os.path.join(os.path.abspath(args.workdir), name.replace(" ", "_"))
    try:
        run_once(command_of(args, options, folder), folder)
    except RunFailed as e:
        sys.exit(f"convergence study: {name}: {e}")
    return folder


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mach", type=float, required=True)
    p.add_argument("--vstar", type=float, required=True)
    p.add_argument("--duration", type=float, required=True, help="s of response (>= 4 cycles after --after)")
    p.add_argument("--after", type=float, default=0.02)
    p.add_argument("--variant", action="append", required=True, metavar="NAME=OPTIONS",
                   help="the first is the base; OPTIONS are agard_case.py's")
    p.add_argument("--common", default="", help="agard_case.py options every variant gets")
    p.add_argument("--csv", required=True)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--workdir", default=os.path.join(HERE, "runs", "convergence"))
    p.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"))
    args = p.parse_args()
    variants = [v.split("=", 1) for v in args.variant]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        folders = list(pool.map(lambda v: run(args, *v), variants))
    analyses = [analyse_modal_history(os.path.join(f, "structure-output", "modal-history.csv"), args.after)
                for f in folders]
    base = analyses[0]["modes"][0]  # the base run's least damped mode: the one followed
    rows = []
    for (name, extra), folder, result in zip(variants, folders, analyses):
        mode = match(dict(base, shape=shape_of(base)), [dict(m, shape=shape_of(m)) for m in result["modes"]])
        with open(os.path.join(folder, "done")) as f:
            seconds = float(f.read() or 0)
        summary = read_run_summary(folder)
        damping = ({"zeta": mode["zeta"], "zeta_low": mode["zeta_band"][0], "zeta_high": mode["zeta_band"][1],
                    "frequency_hz": mode["frequency"], "mode": mode["structural_mode"]} if mode else
                   {"zeta": "", "zeta_low": "", "zeta_high": "", "frequency_hz": "", "mode": "not found"})
        rows.append({"variant": name, "options": extra.strip(), **damping, "seconds": seconds,
                     "unconverged_flow_steps": summary.get("unconverged_flow_steps", ""),
                     "newton_fallbacks": summary.get("newton_fallbacks", "")})
        if mode:
            print(f"{name:>18}: zeta {mode['zeta']:+.5f} [{mode['zeta_band'][0]:+.5f}, {mode['zeta_band'][1]:+.5f}] "
                  f"at {mode['frequency']:.3f} Hz ({mode['structural_mode']}), {seconds:.0f} s")
        else:
            print(f"{name:>18}: the base run's mode not found, {seconds:.0f} s")
    os.makedirs(os.path.dirname(os.path.abspath(args.csv)), exist_ok=True)
    with open(args.csv, "w", newline="") as f:
        f.write(f"# convergence_study.py --mach {args.mach} --vstar {args.vstar} --duration {args.duration} "
                f"--common '{args.common}'\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {args.csv}")


if __name__ == "__main__":
    main()
