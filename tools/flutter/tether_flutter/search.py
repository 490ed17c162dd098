"""Automated flutter search over a speed index, without knowing the answer.

A run is any command (a template with {vstar}, {dir} and optionally {duration}) that leaves a
response history in {dir}. The search
  * starts where the caller says (--start), or from an estimate with a pair straddling it
    (--estimate, or --estimate-runner: a cheaper model, e.g. the same chain on a coarse mesh,
    which the search first searches itself from the envelope's low end), or from the low end of
    the envelope (--envelope, default 0.1-10);
  * scans coarsely (--factor steps, `jobs` runs at a time; once two damped runs show the least
    damped mode's damping falling, the next runs straddle the crossing their line predicts),
    down while the lowest run is divergent, up until one is;
  * probes humps: where the least damped mode's damping has a local minimum between scan points
    (it falls, recovers, falls again) whose parabola dips below zero, a run at the minimum checks
    for a lower crossing;
  * refines the lowest damped-to-divergent pair by regula falsi (Illinois) to --tolerance;
  * gives each run a record of at least --cycles cycles of the mode it measures after --after
    ({duration} from the nearest run's frequency, --frequency for the first), running it again
    longer if the measured mode turned out slower.
Runs are cached by a fingerprint of everything that changes them (fingerprint.py), each in its
folder V<vstar>-<hash>/ with its log; an interrupted search resumes; every crossing seen is
reported, the flutter point with the band its runs' damping bands give, and the mode that goes
unstable, followed by shape (tracking.py).
"""
import argparse
import concurrent.futures
import json
import math
import os
import shlex
import subprocess
import time

import numpy as np

from . import fingerprint, tracking
from .analysis import analyse

# Scan runs straddle a predicted crossing by this fraction of it on either side.
SPREAD = 0.03
# A failed run whose history grew over at least this many peaks counts as divergent.
RUNAWAY_PEAKS = 4
# Hump probes per search at most.
PROBES = 4


class Search:
    def __init__(self, args):
        self.args = args
        self.workdir = args.workdir
        os.makedirs(self.workdir, exist_ok=True)
        self.results_path = os.path.join(self.workdir, "results.json")
        self.results = {}  # fingerprint -> result
        if os.path.exists(self.results_path):
            with open(self.results_path) as f:
                stored = json.load(f)
            # Only runs this configuration would make again count (their fingerprint is what it
            # would be now: another option, input or program makes other runs, and the old ones
            # stay on disk unused). Finished runs are analysed again with this search's settings,
            # so a resumed search never mixes two analyses; unfinished ones are run again.
            for key, r in stored.items():
                if key != fingerprint.of_runner(args.fingerprint, args.runner, self.values(r["vstar"], r.get("duration"))):
                    continue
                if "folder" in r and os.path.exists(os.path.join(r["folder"], "done")):
                    try:
                        r.update(self.analyse(r["folder"]))
                    except (OSError, ValueError, IndexError, np.linalg.LinAlgError):
                        if not r.get("runaway"):
                            continue
                    self.results[key] = r
        self.started = time.time()
        self.probes = 0
        self.save()

    # --- runs -------------------------------------------------------------------------------
    def save(self):
        with open(self.results_path, "w") as f:
            json.dump(self.results, f, indent=1)

    def uses_duration(self):
        return "{duration}" in self.args.runner

    def duration_for(self, vstar):
        """--after plus --cycles of the mode measured nearest in V*, rounded up to 0.01 s."""
        if not self.uses_duration():
            return None
        done = [r for r in self.results.values() if r.get("frequency", 0) > 0]
        nearest = min(done, key=lambda r: abs(r["vstar"] - vstar)) if done else None
        frequency = nearest["record_frequency"] if nearest else self.args.frequency
        lowest = sorted(done, key=lambda r: r["vstar"])[:2]
        if nearest and vstar < lowest[0]["vstar"]:
            # Below every run so far the slowest mode is slower than any measured yet (the bending
            # branch falls towards its wind-off frequency as V* falls): its frequency continued
            # along the line through the two lowest runs, and never above the first guess (AGARD
            # M 0.678 and 0.954: runs stepping down from 19.6 and 15.2 Hz records held 3.2-3.9
            # cycles of 13-16.6 Hz modes and ran again).
            frequency = min(frequency, self.args.frequency)
            if len(lowest) == 2 and lowest[1]["vstar"] > lowest[0]["vstar"]:
                fa, fb = (r["record_frequency"] for r in lowest)
                slope = (fb - fa) / (lowest[1]["vstar"] - lowest[0]["vstar"])
                if slope > 0:
                    frequency = min(frequency, max(fa + slope * (vstar - lowest[0]["vstar"]), 0.5 * fa))
        seconds = self.args.after + self.args.cycles * 1.05 / frequency
        return min(self.args.max_duration, math.ceil(seconds * 100 - 1e-9) / 100)

    def values(self, vstar, duration, folder="{dir}"):
        return {"vstar": f"{vstar:.6f}", "duration": "" if duration is None else f"{duration:g}",
                "dir": folder if folder == "{dir}" else shlex.quote(folder)}

    def run_one(self, vstar, duration=None):
        duration = duration if duration is not None else self.duration_for(vstar)
        key = fingerprint.of_runner(self.args.fingerprint, self.args.runner, self.values(vstar, duration))
        if key in self.results:
            return key, self.results[key]
        folder = os.path.join(self.workdir, f"V{vstar:.6f}-{key[:10]}")
        started = time.time()
        result = None
        if not os.path.exists(os.path.join(folder, "done")):
            command = self.args.runner.format(**self.values(vstar, duration, folder))
            os.makedirs(folder, exist_ok=True)
            with open(os.path.join(folder, "runner.log"), "w") as log:
                log.write(f"# {command}\n")
                log.flush()
                code = subprocess.call(shlex.split(command), stdout=log, stderr=subprocess.STDOUT)
            if code != 0:
                result = self.runaway(vstar, folder, code)
            open(os.path.join(folder, "done"), "w").close()
        if result is None:
            try:
                result = self.analyse(folder)
            except (OSError, ValueError, IndexError, np.linalg.LinAlgError) as error:
                raise RuntimeError(f"V* {vstar}: the run's history cannot be analysed ({error}); "
                                   f"see {folder}/runner.log") from None
        result.update({"vstar": vstar, "duration": duration, "folder": folder,
                       "seconds": time.time() - started})
        summary = os.path.join(folder, "run-summary.json")  # a runner may say what the run did
        if os.path.exists(summary):
            with open(summary) as f:
                result["run_summary"] = json.load(f)
        return key, result

    def analyse(self, folder, before=None):
        """The run's damping; `before`: only the record up to this time, s."""
        options = self.args if before is None else argparse.Namespace(**dict(vars(self.args), before=before))
        return analyse(os.path.join(folder, self.args.history), options)

    def runaway(self, vstar, folder, code):
        """A failed run counts as divergent only if its history already grew clearly (both
        estimators negative over RUNAWAY_PEAKS peaks): a response running away to large motion may
        end the flow solver, which says the wing flutters there. Any other failure stops the search."""
        reason = f"V* {vstar}: the run failed (exit {code}); see {folder}/runner.log"
        try:
            result = self.analyse(folder)
        except (OSError, ValueError, IndexError, np.linalg.LinAlgError):
            raise RuntimeError(reason + " (and it left no history to read)") from None
        grew = self.grown(result)
        # The last excursion before a failure is far outside the linear range (Isogai M 0.70 at
        # V* 1.73: alpha from 12 to 63 degrees in one cycle) and can hide the growth before it
        # from the estimators: the record without its last fifth, or its last two fifths, then.
        end = result["record_end"]
        for share in (0.8, 0.6):
            if grew:
                break
            cut = self.args.after + share * (end - self.args.after)
            try:
                shorter = self.analyse(folder, before=cut)
            except (OSError, ValueError, IndexError, np.linalg.LinAlgError):
                continue
            if self.grown(shorter):
                grew, result = True, dict(shorter, record_cut_at=cut)
        if not grew:
            raise RuntimeError(f"{reason} (its history, {result['peaks']} peaks, zeta {result['zeta']:+.5f}, "
                               "does not show a runaway)")
        print(f"  V* {vstar:.4f}: the run failed (exit {code}) after its response had grown "
              f"(zeta {result['zeta']:+.5f} over {result['peaks']} peaks): counted as divergent", flush=True)
        result["runaway"] = True
        return result

    @staticmethod
    def grown(result):
        """Both estimators negative over RUNAWAY_PEAKS peaks (the log decrement may be missing)."""
        second = result.get("log_decrement_zeta")
        return result["zeta"] < 0 and (second is None or second < 0) and result["peaks"] >= RUNAWAY_PEAKS

    def long_enough(self, key, r):
        """The same V* again with a longer record if the measured mode had too few cycles."""
        if not self.uses_duration() or r.get("runaway") or r["cycles"] >= self.args.cycles - 0.05:
            return key, r
        slowest = r["record_frequency"]
        longer = math.ceil((self.args.after + self.args.cycles * 1.05 / slowest) * 100) / 100
        if longer <= r["duration"] or longer > self.args.max_duration:
            return key, r
        print(f"  V* {r['vstar']:.4f}: {r['cycles']:.1f} cycles of the {slowest:.1f} Hz mode in "
              f"its record; again with {longer:g} s", flush=True)
        return self.run_one(r["vstar"], longer)

    def evaluate(self, values):
        """Runs these speed indices (`jobs` at a time) and returns their results."""
        values = [float(f"{v:.6f}") for v in values]
        known = {r["vstar"] for r in self.results.values()}
        todo = [v for v in values if v not in known]
        if todo:
            elapsed = time.time() - self.started
            timed = [r["seconds"] for r in self.results.values() if r.get("seconds", 0) > 1]
            eta = (f", this round ~{math.ceil(len(todo) / self.args.jobs) * sum(timed) / len(timed) / 60:.1f} min"
                   if timed else "")
            print(f"  running V* {', '.join(f'{v:.4f}' for v in todo)} ({min(len(todo), self.args.jobs)} at a "
                  f"time; {len(self.results)} runs so far, {elapsed / 60:.1f} min{eta})", flush=True)
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.args.jobs) as pool:
            done = list(pool.map(lambda v: self.long_enough(*self.run_one(v)), values))
        for key, r in done:
            self.results[key] = r
            flag = "  (estimators disagree)" if r.get("estimators_disagree") else ""
            band = r["zeta_band"]
            others = "".join(f"; {m['frequency']:.1f} Hz {m['zeta']:+.4f}" for m in r.get("modes", [])[1:4])
            run = r.get("run_summary", {})
            if run.get("unconverged_flow_steps"):  # a dropped warm start alone is harmless: a cold step follows
                flag += (f"  (flow: {run.get('unconverged_flow_steps', 0)} unconverged steps, "
                         f"{run.get('newton_fallbacks', 0)} warm starts dropped)")
            print(f"  V* {r['vstar']:.4f}: zeta {r['zeta']:+.5f} [{band[0]:+.5f}, {band[1]:+.5f}] of mode "
                  f"{r.get('mode', '?')}, f {r['frequency']:.2f} Hz{others}; {r['cycles']:.1f} cycles, "
                  f"{r['seconds']:.0f} s{flag}", flush=True)
        self.save()
        return [r for _, r in done]

    # --- strategy ---------------------------------------------------------------------------
    def points(self):
        """One result per V* (the longest record where a run was repeated longer), by V*."""
        best = {}
        for r in self.results.values():
            if r["vstar"] not in best or (r.get("duration") or 0) > (best[r["vstar"]].get("duration") or 0):
                best[r["vstar"]] = r
        return [best[v] for v in sorted(best)]

    def existing_bracket(self):
        """The lowest damped-to-divergent pair among the results so far, or None."""
        points = self.points()
        for a, b in zip(points, points[1:]):
            if a["zeta"] > 0 >= b["zeta"]:
                return a, b
        return None

    def spaced(self, low, high):
        """`jobs` speed indices evenly from low to high."""
        if self.args.jobs == 1:
            return [0.5 * (low + high)]
        return [low + (high - low) * k / (self.args.jobs - 1) for k in range(self.args.jobs)]

    def predicted_crossing(self):
        """The lowest V* where a mode's damping, continued along the line through its two highest
        damped runs, reaches zero (None if no mode's damping falls there). Per mode, followed by
        shape: the least damped mode at the top of the scan need not be the one that will cross
        (AGARD at V* 0.38-0.40: the 79 Hz second torsion, rising, above the falling flutter mode)."""
        points = self.points()
        series = [[(r["vstar"], r["zeta"]) for r in points]]  # the least damped mode's, for single signals
        series += [[(v, m["zeta"]) for v, m in b["points"]] for b in tracking.branches(points)]
        top = max(r["vstar"] for r in points)
        best = None
        for line in series:
            damped = [p for p in line if p[1] > 0]
            if len(damped) < 2 or damped[-1][0] != top or line[-1][0] != top:
                continue
            (va, za), (vb, zb) = damped[-2], damped[-1]
            if zb < za:
                zero = vb + (vb - va) * zb / (za - zb)
                best = zero if best is None else min(best, zero)
        return best

    def next_scan(self):
        """The next runs up: factor steps, or runs straddling the trend's predicted crossing where
        the steps would reach it — never past the plain steps' reach."""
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

    def steps_from(self, v):
        """`jobs` factor steps up from v."""
        return [v * self.args.factor ** k for k in range(self.args.jobs)]

    def first_batch(self):
        if self.args.start:
            return self.steps_from(self.args.start)
        if self.args.estimate:
            spread = getattr(self.args, "estimate_spread", None) or SPREAD
            return self.spaced(self.args.estimate * (1 - spread), self.args.estimate * (1 + spread))
        return self.steps_from(self.args.envelope[0])

    def hump_probe(self, below):
        """Runs around a V* where the least damped mode's damping, falling and recovering between
        scan points below `below`, may dip under zero, or None. A dip is probed at the minimum of the parabola
        through the three neighbours when that parabola goes below zero, or when the middle point
        holds less than half its neighbours' damping: three coarse points see a narrow dip only as
        a shallow one (PROBES at most, never twice at the same place)."""
        if self.probes >= PROBES:
            return None
        points = [r for r in self.points() if r["vstar"] < below]
        for a, b, c in zip(points, points[1:], points[2:]):
            if not (b["zeta"] < a["zeta"] and b["zeta"] < c["zeta"]):
                continue
            x = np.array([a["vstar"], b["vstar"], c["vstar"]])
            y = np.array([a["zeta"], b["zeta"], c["zeta"]])
            curvature, slope, offset = np.polyfit(x, y, 2)
            if curvature <= 0:
                continue
            vmin = -slope / (2 * curvature)
            dips = offset - slope ** 2 / (4 * curvature) < 0 or b["zeta"] < 0.5 * min(a["zeta"], c["zeta"])
            if dips and a["vstar"] < vmin < c["vstar"] and \
                    all(abs(r["vstar"] / vmin - 1) > self.args.tolerance for r in points):
                self.probes += 1
                print(f"  the damping dips between scan points below V* {c['vstar']:.4f}: probing V* {vmin:.4f}",
                      flush=True)
                return self.spaced(vmin * (1 - SPREAD / 3), vmin * (1 + SPREAD / 3))
        return None

    def bracket(self):
        found = self.existing_bracket()  # a resumed search starts from what it already knows
        batch = None if found else self.first_batch()
        high = self.args.envelope[1]
        while True:
            if batch:
                self.evaluate(batch)
            found = self.existing_bracket()
            if found:
                batch = self.hump_probe(found[0]["vstar"])
                if batch is None:
                    return found
                continue
            if not any(r["zeta"] > 0 for r in self.results.values()):
                v = min(r["vstar"] for r in self.results.values()) / self.args.factor ** self.args.jobs
                if v < self.args.envelope[0] / self.args.factor ** 4:
                    raise RuntimeError(f"no damped response found down to V* {v:.4g}")
                batch = self.steps_from(v)
                continue
            batch = self.hump_probe(math.inf) or self.next_scan()
            if batch[0] > high:
                raise RuntimeError(f"no flutter found up to V* {high:g} (--envelope)")

    def straddling(self, lo, hi, estimate):
        """`jobs` speed indices spanning 0.9 tolerances around the estimate, inside (lo, hi)."""
        half = 0.45 * self.args.tolerance * estimate
        margin = 0.1 * half
        low = estimate - half
        low += max(0.0, lo + margin - low)
        low -= max(0.0, low + 2 * half - (hi - margin))
        low = max(low, lo + margin)
        high = min(low + 2 * half, hi - margin)
        return self.spaced(low, high)

    def crossing_zetas(self, lo, hi):
        """The damping at the bracket's ends of the mode that crosses: the branch divergent at hi,
        followed by shape to lo — not the least damped mode's, which below the crossing may be
        another mode (AGARD at M 0.499: the 79 Hz second torsion, ζ 0.03, while the 20 Hz flutter
        mode falls from 0.09). Its zero is the flutter point; the least damped mode's line would
        mix two modes. Falls back to the least damped mode's where the branch is not found or
        its signs do not bracket."""
        branch = tracking.unstable_branch(self.points(), lo["vstar"], hi["vstar"])
        if branch:
            at = dict(branch["points"])
            if lo["vstar"] in at and hi["vstar"] in at and at[lo["vstar"]]["zeta"] > 0 >= at[hi["vstar"]]["zeta"]:
                return at[lo["vstar"]], at[hi["vstar"]], branch["name"]
        return lo, hi, None

    def refine(self, lo, hi):
        """Illinois regula falsi on the crossing mode's damping. With two or more jobs a round's
        runs straddle the secant estimate within the tolerance; a round whose runs all fall on
        one side is followed by a secant + bisection round, which always halves the bracket."""
        side, straddle = 0, self.args.jobs > 1
        while (hi["vstar"] - lo["vstar"]) / hi["vstar"] > self.args.tolerance:
            mlo, mhi, _ = self.crossing_zetas(lo, hi)
            zlo, zhi = mlo["zeta"], mhi["zeta"]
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
            for r in results:  # the bracket narrows as it goes: test each run against the new ends
                if not lo["vstar"] < r["vstar"] < hi["vstar"]:
                    continue
                if r["zeta"] > 0:
                    lo, side = r, (1 if side != 1 else side)
                else:
                    hi, side = r, (-1 if side != -1 else side)
            straddle = self.args.jobs > 1 and len(signs) == 2
        return lo, hi

    # --- summary ----------------------------------------------------------------------------
    def summary(self, lo, hi):
        def zero(za, zb):
            return lo["vstar"] + (hi["vstar"] - lo["vstar"]) * za / (za - zb) if za > 0 >= zb else None

        mlo, mhi, name = self.crossing_zetas(lo, hi)
        weight = mlo["zeta"] / (mlo["zeta"] - mhi["zeta"])
        flutter = lo["vstar"] + (hi["vstar"] - lo["vstar"]) * weight
        frequency = mlo["frequency"] + (mhi["frequency"] - mlo["frequency"]) * weight
        # The band: where the bands' lower and upper edges reach zero (an edge that does not
        # change sign in the bracket leaves the band open at the bracket's end).
        low_edge = zero(mlo["zeta_band"][0], mhi["zeta_band"][0])
        high_edge = zero(mlo["zeta_band"][1], mhi["zeta_band"][1])
        band = [low_edge if low_edge is not None else lo["vstar"],
                high_edge if high_edge is not None else hi["vstar"]]
        results = self.points()
        seen = [{"branch": b["name"], "bracket": [x, y], "vstar": v}
                for b in tracking.branches(results) for x, y, v in tracking.crossings(b["points"])]
        seen += [{"branch": "least damped", "bracket": [x, y], "vstar": v}
                 for x, y, v in tracking.crossings([(r["vstar"], r) for r in results])]
        disagree = [r["vstar"] for r, m in ((lo, mlo), (hi, mhi)) if m.get("estimators_disagree")]
        return {"flutter_vstar": flutter, "band": sorted(band), "bracket": [lo["vstar"], hi["vstar"]],
                "frequency_hz": frequency, "flutter_mode": name or hi.get("mode"),
                "crossings": sorted(seen, key=lambda c: c["vstar"]), "runs": len(self.results),
                "estimators_disagree_at": disagree,
                "fewest_cycles": min(r["cycles"] for r in (lo, hi)),
                "unconverged_flow_steps": sum(r.get("run_summary", {}).get("unconverged_flow_steps", 0)
                                              for r in self.results.values()),
                "newton_fallbacks": sum(r.get("run_summary", {}).get("newton_fallbacks", 0)
                                        for r in self.results.values()),
                "minutes": (time.time() - self.started) / 60}

    def cheap_estimate(self):
        """The flutter V* of the cheap model (--estimate-runner: e.g. the same chain on a coarse
        mesh), searched from the envelope's low end to --estimate-tolerance, in WORKDIR/estimate."""
        cheap = argparse.Namespace(**vars(self.args))
        cheap.runner, cheap.fingerprint = self.args.estimate_runner, self.args.estimate_fingerprint
        cheap.workdir = os.path.join(self.workdir, "estimate")
        cheap.tolerance = max(self.args.tolerance, self.args.estimate_tolerance)
        cheap.estimate_runner = cheap.start = cheap.estimate = None
        print(f"  the cheap model first ({cheap.workdir}):", flush=True)
        summary = Search(cheap).run()
        print(f"  the cheap model flutters at V* {summary['flutter_vstar']:.4f} ({summary['runs']} runs, "
              f"{summary['minutes']:.1f} min): the search starts there", flush=True)
        return summary

    def run(self):
        if getattr(self.args, "estimate_runner", None) and not (self.args.start or self.args.estimate):
            self.args.estimate = self.cheap_estimate()["flutter_vstar"]
            self.started = time.time()
        lo, hi = self.refine(*self.bracket())
        summary = self.summary(lo, hi)
        if summary["estimators_disagree_at"]:
            print(f"  warning: the damping estimators disagree beyond their band at V* "
                  f"{summary['estimators_disagree_at']}: the flutter V* is uncertain by more than its band", flush=True)
        with open(os.path.join(self.workdir, "flutter.json"), "w") as f:
            json.dump(summary, f, indent=1)
        return summary
