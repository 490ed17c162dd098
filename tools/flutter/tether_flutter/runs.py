"""Runs of a tutorial's case script, kept and summarised, for the studies that tabulate them.

run_once(command, folder) runs a case once: its folder keeps runner.log (the command on its first
line, then the output) and a `done` file with the wall time; the same command finds the run done
and is not repeated, another command (any option changed) runs it again. write_run_summary()
counts what the flow did (flow-solver's coupled-history.csv) into run-summary.json."""
import csv
import json
import os
import subprocess
import time


class RunFailed(RuntimeError):
    pass


def finished(command, folder):
    """True if `folder` holds a finished run of `command` (run_once would not run it again)."""
    log, done = os.path.join(folder, "runner.log"), os.path.join(folder, "done")
    if not (os.path.exists(log) and os.path.exists(done)):
        return False
    with open(log) as f:
        return f.readline() == "# " + " ".join(command) + "\n"


def run_once(command, folder):
    """Runs `command` (a list) with its output in folder/runner.log unless that folder holds a
    finished run of the same command; returns the run's wall time in seconds."""
    line = "# " + " ".join(command) + "\n"
    log, done = os.path.join(folder, "runner.log"), os.path.join(folder, "done")
    if finished(command, folder):
        with open(done) as d:
            return float(d.read() or 0)
    os.makedirs(folder, exist_ok=True)
    if os.path.exists(done):
        os.remove(done)
    started = time.time()
    with open(log, "w") as f:
        f.write(line)
        f.flush()
        code = subprocess.call(command, stdout=f, stderr=subprocess.STDOUT)
    if code != 0:
        raise RunFailed(f"{' '.join(command)} failed (exit {code}); see {log}")
    seconds = time.time() - started
    with open(done, "w") as f:
        f.write(f"{seconds:.1f}\n")
    return seconds


def write_run_summary(folder, seconds, history="fluid-output/coupled-history.csv"):
    """run-summary.json: the flow's windows, the flow steps that ended unconverged, the warm
    starts Newton could not use, the sub-iterations (from flow-solver's coupled history) and the
    wall time; returns the summary."""
    path = os.path.join(folder, history)
    rows = []
    if os.path.exists(path):
        with open(path) as f:
            rows = [r for r in csv.DictReader(f) if r.get("fallbacks")]  # complete rows only
    total = lambda key: sum(int(r[key]) for r in rows)
    summary = {"windows": len(rows), "unconverged_flow_steps": total("unconverged"),
               "newton_fallbacks": total("fallbacks"), "sub_iterations": total("iterations"),
               "seconds": round(seconds, 1)}
    with open(os.path.join(folder, "run-summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    return summary


def read_run_summary(folder):
    path = os.path.join(folder, "run-summary.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return json.load(f)
