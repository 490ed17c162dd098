"""The reduced-order flutter analysis of forced-motion records, from identification to V-g/V-f.

analyse(): the aerodynamic model (rom_identify) from the records, its order study (the ARX order
raised by 4: the GAF's change up to 1.5 x the highest mode's frequency, and that model's flutter
V*), the optional linearity check (records at another amplitude: the GAF's change and that
model's flutter V*), every structural mode's branch over V* (rom_flutter.sweep), every crossing,
the flutter point (the lowest) and the p-k method's damping there.
"""
import csv

import numpy as np

from . import rom_flutter, rom_identify


def _gaf_change(a, b, frequencies):
    """Largest |GAF_a - GAF_b| over the frequencies, relative to the largest |GAF_b|."""
    scale = max(np.abs(b.gaf(f)).max() for f in frequencies) or 1.0
    return float(max(np.abs(a.gaf(f) - b.gaf(f)).max() for f in frequencies) / scale)


def identify_records(records, density, arx_order, until=None, tolerance=rom_identify.ERA_TOLERANCE):
    data = [r.identification_data(until) for r in records]
    dts = {round(r.dt, 12) for r in records}
    if len(dts) != 1:
        raise ValueError(f"the records have different time steps: {sorted(dts)}")
    return rom_identify.identify(data, records[0].dt, density, arx_order, tolerance=tolerance)


def analyse(records, density, reference_vstar, arx_order=8, vmax=None, points=60, linearity_records=None,
            integrator="exact", until=None, by="density", tolerance=rom_identify.ERA_TOLERANCE):
    """by: what sets V* — "density" (fixed structure) or "stiffness" (fixed mass ratio); rom_flutter.
    tolerance: ERA keeps the Hankel singular values above it times the largest."""
    structure = records[0].structure(integrator)
    for r in records[1:] + (linearity_records or []):
        other = r.structure(integrator)
        if not (np.allclose(other.M, structure.M) and np.allclose(other.K, structure.K)):
            raise ValueError(f"{r.path} and {records[0].path} have different structures")
    model = identify_records(records, density, arx_order, until, tolerance)
    if not model.is_stable():
        raise ValueError(f"the identified aerodynamic model is unstable (ARX order {arx_order}, ERA order "
                         f"{model.order}): records too short or too noisy for this order")
    frequencies = np.linspace(0.0, 1.5 * max(records[0].frequencies), 61)  # the records' structure's
    richer = identify_records(records, density, arx_order + 4, until, tolerance)
    out = {"arx_order": arx_order, "order": model.order, "fit_error": model.fit_error, "dt": model.dt,
           "density": density, "reference_vstar": reference_vstar, "structure_integrator": integrator,
           "vstar_by": by, "era_tolerance": tolerance,
           "order_change": _gaf_change(richer, model, frequencies),
           "records": [r.path for r in records], "until": until}
    vmax = vmax or 3.0 * reference_vstar

    def flutter_vstar(other):
        found = rom_flutter.flutter_point(other, structure, reference_vstar, vmax, by=by)
        return found["vstar"] if found else None

    if linearity_records:
        other = identify_records(linearity_records, density, arx_order, until, tolerance)
        out["linearity_change"] = _gaf_change(other, model, frequencies)
        out["linearity_flutter_vstar"] = flutter_vstar(other)
    flutter = rom_flutter.flutter_point(model, structure, reference_vstar, vmax, by=by)
    out["order_flutter_vstar"] = flutter_vstar(richer)
    low = rom_flutter.lowest_vstar(model, structure, reference_vstar, vmax, points, by)
    grid = list(np.linspace(low, vmax, points))
    if flutter:
        grid = sorted(set(grid) | {flutter["vstar"]})
        pk = rom_flutter.p_k(model, structure, reference_vstar, flutter["vstar"], by=by)
        flutter["p_k"] = pk
    out["flutter"] = flutter
    out["branches"] = rom_flutter.sweep(model, structure, reference_vstar, grid, by=by)
    return model, out


def write_table(result, path, density_of_vstar, stiffness_of_vstar=None):
    """V-g/V-f table: V*, density (and with a stiffness sweep the stiffness' scale), and per mode
    zeta and frequency (Hz), one row per V*."""
    branches = result["branches"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["vstar", "density"] + (["stiffness_scale"] if stiffness_of_vstar else [])
                   + [f"{b['name'].replace(' ', '')}_{k}" for b in branches for k in ("zeta", "frequency_hz")])
        for i, (v, _) in enumerate(branches[0]["points"]):
            row = [f"{v:.6f}", f"{density_of_vstar(v):.6g}"]
            if stiffness_of_vstar:
                row.append(f"{stiffness_of_vstar(v):.6g}")
            for b in branches:
                point = b["points"][i][1]
                row += [f"{point['zeta']:+.6f}", f"{point['frequency']:.4f}"]
            w.writerow(row)


def plot(result, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (g, f) = plt.subplots(2, 1, sharex=True, figsize=(7, 7))
    for b in result["branches"]:
        v = [p[0] for p in b["points"]]
        line, = g.plot(v, [p[1]["zeta"] for p in b["points"]], label=b["name"])
        f.plot(v, [p[1]["frequency"] for p in b["points"]], color=line.get_color())
    g.axhline(0.0, color="k", lw=0.8)
    flutter = result.get("flutter")
    if flutter:
        for ax in (g, f):
            ax.axvline(flutter["vstar"], color="r", ls="--", lw=0.8)
        g.set_title(f"{title}: flutter V* {flutter['vstar']:.4f} at {flutter['frequency']:.2f} Hz ({flutter['branch']})",
                    fontsize=10)
    else:
        g.set_title(f"{title}: no crossing", fontsize=10)
    g.set_ylabel("damping ratio ζ")
    g.set_ylim(max(-0.1, g.get_ylim()[0]), min(0.3, g.get_ylim()[1]))
    f.set_ylabel("frequency [Hz]")
    f.set_xlabel("speed index V*")
    g.legend(fontsize=8)
    for ax in (g, f):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def summary(result):
    """The result without the branches' shapes (for JSON)."""
    out = {k: v for k, v in result.items() if k != "branches"}
    out["branches"] = [{"name": b["name"], "points": [[v, {"zeta": p["zeta"], "frequency": p["frequency"]}]
                                                      for v, p in b["points"]]} for b in result["branches"]]
    return out
