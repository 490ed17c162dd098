#!/usr/bin/python3
"""Checks of the kept runs (tether_flutter.runs; run by ctest): a finished run is not repeated
for the same command, is for another one, an unfinished or failed one is run again, and the
run summary counts the flow's unconverged steps and dropped warm starts."""
import os
import sys
import tempfile

from tether_flutter.runs import RunFailed, read_run_summary, run_once, write_run_summary


def counting_command(counter, extra=""):
    # Appends a line to `counter` each time it runs: the number of lines is the number of runs.
    return [sys.executable, "-c", f"open({counter!r}, 'a').write('run\\n'){extra}"]


def runs(counter):
    return len(open(counter).readlines()) if os.path.exists(counter) else 0


def main():
    failures = []

    def check(ok, what):
        print(("ok    " if ok else "FAIL  ") + what)
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as work:
        counter, folder = os.path.join(work, "count"), os.path.join(work, "run")
        run_once(counting_command(counter), folder)
        run_once(counting_command(counter), folder)
        check(runs(counter) == 1, "the same command finds its finished run and does not run again")
        run_once(counting_command(counter, " or 1"), folder)
        check(runs(counter) == 2, "another command in the same folder runs again")
        os.remove(os.path.join(folder, "done"))  # as if interrupted
        run_once(counting_command(counter, " or 1"), folder)
        check(runs(counter) == 3, "a run without its 'done' mark (interrupted) runs again")
        failing = counting_command(counter, "; raise SystemExit(3)")
        try:
            run_once(failing, folder)
            check(False, "a failing command raises RunFailed")
        except RunFailed as e:
            check("exit 3" in str(e) and "runner.log" in str(e), "a failing command raises RunFailed naming its log")
        try:
            run_once(failing, folder)
        except RunFailed:
            pass
        check(runs(counter) == 5, "a failed run is not taken for a finished one")

        os.makedirs(os.path.join(folder, "fluid-output"))
        with open(os.path.join(folder, "fluid-output", "coupled-history.csv"), "w") as f:
            f.write("window,time,CL,CD,CM,newton,gmres,iterations,unconverged,fallbacks\n"
                    "1,0.1,0,0,0,2,10,3,0,0\n2,0.2,0,0,0,10,80,3,2,1\n3,0.3,0,0,0,3,12,3,1,0\n4,0.4,0,0")  # cut short
        write_run_summary(folder, 12.34)
        summary = read_run_summary(folder)
        check(summary == {"windows": 3, "unconverged_flow_steps": 3, "newton_fallbacks": 1, "sub_iterations": 9,
                          "seconds": 12.3}, f"the run summary counts complete windows only: {summary}")
        check(read_run_summary(work) == {}, "no summary: an empty one")
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")


if __name__ == "__main__":
    main()
