"""Aeroelastic modes followed across the runs of a search by their shapes, as V-g/V-f branches.

Going up in V*, each run's modes join the branch whose latest member has the same shape
(modal assurance criterion >= SAME_SHAPE) and the nearest frequency; a mode that matches none
starts a branch, named after the structural mode it is made of most where it first appears. Two
branches whose frequencies cross stay apart, because their shapes differ.
"""
from .modal import SAME_SHAPE, mac


def shape_of(mode):
    return [complex(re, im) for re, im in mode["shape"]]


def branches(results):
    """[{name, points: [(vstar, mode)]}] from the results (each with vstar and modes)."""
    found = []
    for run in sorted(results, key=lambda r: r["vstar"]):
        free = list(found)
        for mode in sorted(run.get("modes", []), key=lambda m: -max(m["participation"])):
            best, gap = None, None
            for branch in free:
                last = branch["points"][-1][1]
                if "shape" not in last or mac(shape_of(last), shape_of(mode)) < SAME_SHAPE:
                    continue
                g = abs(last["frequency"] - mode["frequency"]) / last["frequency"]
                if gap is None or g < gap:
                    best, gap = branch, g
            if best is None:
                best = {"name": f"mode {mode['structural_mode']}", "points": [],
                        "first_seen": f"{mode['frequency']:.2f} Hz at V* {run['vstar']:.4f}"}
                found.append(best)
            else:
                free.remove(best)
            best["points"].append((run["vstar"], mode))
    return found


def crossings(points, key=lambda p: p[1]["zeta"]):
    """(v_low, v_high, v_zero) for every damped-to-divergent sign change along a branch."""
    out = []
    for a, b in zip(points, points[1:]):
        za, zb = key(a), key(b)
        if za > 0 >= zb:
            out.append((a[0], b[0], a[0] + (b[0] - a[0]) * za / (za - zb)))
    return out


def unstable_branch(results, lo, hi):
    """The branch that is divergent at hi and damped at lo (or the least damped at hi)."""
    candidates = []
    for branch in branches(results):
        at = dict((v, m) for v, m in branch["points"])
        if hi in at:
            damped_below = lo in at and at[lo]["zeta"] > 0
            candidates.append((at[hi]["zeta"], not damped_below, branch))
    if not candidates:
        return None
    candidates.sort(key=lambda c: (c[1], c[0]))
    return candidates[0][2]


def _zero(v0, v1, z0, z1):
    return v0 + (v1 - v0) * z0 / (z0 - z1) if (z0 > 0) != (z1 > 0) else None


def crossing_table(results):
    """Every damped-to-divergent crossing of every branch in a search's results (linear in V*
    between the two runs): [{branch, bracket, vstar, band, frequency_hz, zeta}] sorted by V*; the
    band is where the runs' damping bands' edges reach zero (the bracket's end where an edge
    keeps its sign). For re-analysing a search that was stopped before its bracket closed."""
    rows = []
    for branch in branches(results):
        points = branch["points"]
        for (v0, m0), (v1, m1) in zip(points, points[1:]):
            if not (m0["zeta"] > 0 >= m1["zeta"]):
                continue
            vstar = _zero(v0, v1, m0["zeta"], m1["zeta"])
            edges = [_zero(v0, v1, m0["zeta_band"][k], m1["zeta_band"][k]) for k in (0, 1)]
            band = sorted(e if e is not None else (v0 if k == 0 else v1) for k, e in enumerate(edges))
            share = (vstar - v0) / (v1 - v0)
            rows.append({"branch": branch["name"], "bracket": [v0, v1], "vstar": vstar, "band": band,
                         "frequency_hz": m0["frequency"] + share * (m1["frequency"] - m0["frequency"]),
                         "zeta": [m0["zeta"], m1["zeta"]]})
    return sorted(rows, key=lambda r: r["vstar"])

