"""Automated flutter search over a speed index.

A run is any command (a template with {vstar} and {dir}) that leaves a response history in
{dir}. From a damped start the speed index grows by a factor until the damping of the dominant
mode turns negative (once two damped runs show the damping falling, the next runs straddle the
crossing their line predicts, if the factor steps would reach it); the bracket is then narrowed
by the Illinois variant of regula falsi — with two jobs, a pair of runs straddling the secant
estimate within the tolerance, or the estimate and the bisection point after a pair that
missed — until it is below the relative tolerance. Every run keeps its folder and its result in
results.json, so an interrupted search resumes where it stopped. The lowest crossing found scanning up is reported; other sign changes
seen on the way are listed too.
"""
import concurrent.futures
import json
import math
import os
import shlex
import subprocess
import time

import numpy as np

from .damping import damping, read_history

# Scan runs straddle a predicted crossing by this fraction of it on either side.
SPREAD = 0.03
# A failed run whose history grew over at least this many peaks counts as divergent.
RUNAWAY_PEAKS = 4


class Search:
    def __init__(self, args):
        self.args = args
        self.workdir = args.workdir
        os.makedirs(self.workdir, exist_ok=True)
        self.results_path = os.path.join(self.workdir, "results.json")
        self.results = {}
        if os.path.exists(self.results_path):
            with open(self.results_path) as f:
                self.results = json.load(f)
        # Finished runs are analysed again with this search's settings (column, --after, pencil
        # order), so that a resumed search never mixes two analyses; runs that never finished
        # are dropped and run again.
        for key, stored in list(self.results.items()):
            folder = stored.get("folder", os.path.join(self.workdir, f"V{key}"))
            if not os.path.exists(os.path.join(folder, "done")):
                del self.results[key]
                continue
            stored.update(self.analyse(os.path.join(folder, self.args.history)))
        self.save()  # the file always holds this analysis, even if no run is left to do

    def save(self):
        with open(self.results_path, "w") as f:
            json.dump(self.results, f, indent=1)

    def key(self, vstar):
        return f"{vstar:.6f}"

    def run_one(self, vstar):
        key = self.key(vstar)
        if key in self.results and not math.isnan(self.results[key]["zeta"]):
            return self.results[key]
        folder = os.path.join(self.workdir, f"V{key}")
        history = os.path.join(folder, self.args.history)
        result = None
        started = time.time()
        if not os.path.exists(os.path.join(folder, "done")):
            command = self.args.runner.format(vstar=vstar, dir=folder)
            os.makedirs(folder, exist_ok=True)
            with open(os.path.join(folder, "runner.log"), "w") as log:
                code = subprocess.call(shlex.split(command), stdout=log, stderr=subprocess.STDOUT)
            if code != 0:
                result = self.runaway(vstar, folder, history, code)
            open(os.path.join(folder, "done"), "w").close()
        if result is None:
            result = self.analyse(history)
        result.update({"vstar": vstar, "folder": folder, "seconds": time.time() - started})
        return result

    def analyse(self, history):
        t, x = read_history(history, self.args.column, self.args.after, self.args.time_column)
        return damping(t, x, getattr(self.args, "pencil_modes", 4))

    def runaway(self, vstar, folder, history, code):
        """The analysis of a run that failed, accepted as divergent only if its history already grew
        clearly: both estimators negative over at least RUNAWAY_PEAKS peaks. A response running away
        to large motion may end the flow solver (a cell inverts, a pressure turns negative); that says
        the section flutters there, and stopping the whole search for it would lose the bracket. Any
        other failure (no history, too short, or a damped one) still stops the search."""
        reason = f"V* {vstar}: the run failed (exit {code}); see {folder}/runner.log"
        try:
            result = self.analyse(history)
        except (OSError, ValueError, IndexError, np.linalg.LinAlgError):
            raise RuntimeError(reason + " (and it left no history to read)") from None
        grew = result["zeta"] < 0 and result["log_decrement_zeta"] < 0 and result["peaks"] >= RUNAWAY_PEAKS
        if not grew:
            raise RuntimeError(f"{reason} (its history, {result['peaks']} peaks, zeta {result['zeta']:+.5f}, "
                               "does not show a runaway)")
        print(f"  V* {vstar:.4f}: the run failed (exit {code}) after its response had grown "
              f"(zeta {result['zeta']:+.5f} over {result['peaks']} peaks): counted as divergent", flush=True)
        return result

    def evaluate(self, values):
        todo = [v for v in values if self.key(v) not in self.results]
        if todo:  # progress: a round of coupled runs takes minutes
            print(f"  running V* {', '.join(f'{v:.4f}' for v in todo)} "
                  f"({min(len(todo), self.args.jobs)} at a time) ...", flush=True)
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.args.jobs) as pool:
            done = list(pool.map(self.run_one, values))
        for r in done:
            self.results[self.key(r["vstar"])] = r
            print(f"  V* {r['vstar']:.4f}: zeta {r['zeta']:+.5f} (log-dec {r['log_decrement_zeta']:+.5f}), "
                  f"f {r['frequency']:.2f} Hz, {r['seconds']:.0f} s", flush=True)
        self.save()
        return done

    def crossings(self):
        points = sorted(self.results.values(), key=lambda r: r["vstar"])
        return [(a["vstar"], b["vstar"]) for a, b in zip(points, points[1:]) if a["zeta"] > 0 >= b["zeta"]]

    def existing_bracket(self):
        """The lowest damped-to-divergent pair among the results so far, or None."""
        points = sorted(self.results.values(), key=lambda r: r["vstar"])
        for a, b in zip(points, points[1:]):
            if a["zeta"] > 0 >= b["zeta"]:
                return a, b
        return None

    def spaced(self, low, high):
        """`jobs` speed indices evenly from low to high."""
        return [low + (high - low) * k / (self.args.jobs - 1) for k in range(self.args.jobs)]

    def predicted_crossing(self):
        """Where the line through the two highest damped runs reaches zero damping (None if the
        damping does not fall there)."""
        damped = sorted((r for r in self.results.values() if r["zeta"] > 0), key=lambda r: r["vstar"])
        if len(damped) < 2:
            return None
        a, b = damped[-2], damped[-1]
        if not b["zeta"] < a["zeta"]:
            return None
        return b["vstar"] + (b["vstar"] - a["vstar"]) * b["zeta"] / (a["zeta"] - b["zeta"])

    def next_scan(self):
        """The next runs of the upward scan: the next factor steps — or, where the damping's trend
        predicts the crossing within their reach, runs straddling the prediction. Either way the
        scan never goes past the plain scan's reach, so it skips no more of the V* axis."""
        top = max(r["vstar"] for r in self.results.values())
        reach = top * self.args.factor ** self.args.jobs
        plain = [top * self.args.factor ** (k + 1) for k in range(self.args.jobs)]
        predicted = self.predicted_crossing()
        if predicted is None or not top < predicted < reach:
            return plain
        if self.args.jobs == 1:
            return [min(reach, predicted * (1 + SPREAD))]
        low = max(predicted * (1 - SPREAD), top + 0.25 * (predicted - top))
        high = min(predicted * (1 + SPREAD), reach)
        return self.spaced(low, high)

    def bracket(self):
        found = self.existing_bracket()  # a resumed search starts from what it already knows
        if found:
            return found
        v = self.args.start
        batch = [v * self.args.factor ** k for k in range(self.args.jobs)]
        while True:
            self.evaluate(batch)
            found = self.existing_bracket()
            if found:
                return found
            below = [r for r in self.results.values() if r["zeta"] > 0]
            if not below:
                v = min(r["vstar"] for r in self.results.values()) / self.args.factor ** self.args.jobs
                if v < 1e-3:
                    raise RuntimeError("no damped response found scanning down")
                batch = [v * self.args.factor ** k for k in range(self.args.jobs)]
                continue
            batch = self.next_scan()
            if batch[0] > self.args.start * 10:
                raise RuntimeError("no flutter found up to ten times the start value")

    def straddling(self, lo, hi, estimate):
        """`jobs` speed indices spanning 0.9 tolerances around the estimate, shifted to stay
        inside the bracket (lo, hi) when the estimate lies near one of its ends."""
        half = 0.45 * self.args.tolerance * estimate
        margin = 0.1 * half
        low = estimate - half
        low += max(0.0, lo + margin - low)
        low -= max(0.0, low + 2 * half - (hi - margin))
        low = max(low, lo + margin)
        high = min(low + 2 * half, hi - margin)
        return self.spaced(low, high)

    def refine(self, lo, hi):
        """Illinois regula falsi. With two or more jobs a round's runs straddle the secant
        estimate within the tolerance, so a good estimate ends the search in one round; a round
        whose runs all fall on one side of the crossing is followed by a secant + bisection
        round, which always halves the bracket."""
        side, straddle = 0, self.args.jobs > 1
        while (hi["vstar"] - lo["vstar"]) / hi["vstar"] > self.args.tolerance:
            zlo, zhi = lo["zeta"], hi["zeta"]
            # Illinois: halve the weight of an end that stayed twice in a row.
            if side == -1:
                zlo /= 2
            if side == 1:
                zhi /= 2
            secant = lo["vstar"] + (hi["vstar"] - lo["vstar"]) * zlo / (zlo - zhi)
            if straddle:
                candidates = self.straddling(lo["vstar"], hi["vstar"], secant)
            else:
                candidates = [secant] + ([0.5 * (lo["vstar"] + hi["vstar"])] if self.args.jobs > 1 else [])
            results = sorted(self.evaluate(candidates), key=lambda r: r["vstar"])
            signs = {r["zeta"] > 0 for r in results if lo["vstar"] < r["vstar"] < hi["vstar"]}
            for r in results:
                if lo["vstar"] < r["vstar"] < hi["vstar"]:
                    if r["zeta"] > 0:
                        lo, side = r, (1 if side != 1 else side)
                    else:
                        hi, side = r, (-1 if side != -1 else side)
            straddle = self.args.jobs > 1 and len(signs) == 2
        # Linear interpolation of the damping to zero inside the final bracket.
        weight = lo["zeta"] / (lo["zeta"] - hi["zeta"])
        flutter = lo["vstar"] + (hi["vstar"] - lo["vstar"]) * weight
        frequency = lo["frequency"] + (hi["frequency"] - lo["frequency"]) * weight  # at the flutter V*
        return flutter, frequency, lo, hi

    def run(self):
        lo, hi = self.bracket()
        flutter, frequency, lo, hi = self.refine(lo, hi)
        summary = {"flutter_vstar": flutter, "bracket": [lo["vstar"], hi["vstar"]],
                   "frequency_hz": frequency, "crossings": self.crossings(),
                   "runs": len(self.results)}
        with open(os.path.join(self.workdir, "flutter.json"), "w") as f:
            json.dump(summary, f, indent=1)
        return summary
