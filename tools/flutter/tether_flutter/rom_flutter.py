"""Flutter of a modal structure with an identified aerodynamic model (rom_identify.AeroModel).

The structure is M q'' + C_s q' + K q = f (its own modes, or any coordinates the model's inputs
are), f = (rho / rho_ref) y with y the aerodynamic model's output.
The two are coupled at the model's step dt: the structure exactly for a force linear over each
step (first-order hold: x_{k+1} = Phi x_k + Gamma_0 f_k + Gamma_1 f_{k+1}, from the matrix
exponential of the augmented system; Franklin, Powell & Workman, "Digital Control of Dynamic
Systems", sec. 6.3), the force at k+1 from the model at k+1 (as in an implicit coupling). The
coupled system's eigenvalues z give s = ln(z) / dt, zeta = -Re s / |s|, f = Im s / (2 pi). Or
(Structure(..., integrator="newmark3")) the structure stepped by the three-level Newmark of a
coupled time-domain run, which carries that run's structural period error.

How V* varies (`by`): at fixed Mach number and speed either the density sets it (by="density":
V* proportional to sqrt(rho), the experiment's sweep; V* = V*_ref sqrt(rho / rho_ref), V*_ref the
records' own), or the structure's stiffness at fixed mass ratio (by="stiffness": V* proportional
to 1/omega, so K scales by (V*_ref/V*)^2 and the structural damping C by V*_ref/V*, its damping
ratios kept; the typical section's V* = U/(b omega_alpha sqrt(mu)) at Isogai's fixed mu; its
frequencies are reported for the records' structure with the speed following V*, frequency_scale). Both
are exact similarity transformations of a sweep at fixed mass ratio or fixed stiffness: the
aerodynamic model stays the one identified, at the records' speed and step.

Every structural mode's root is followed from zero density (where it is the mode itself) up in V*
by continuity of the eigenvalue and of its shape (the q part of the eigenvector): the V-g and V-f
branches are modes, named after the structural mode they start from. A stiffness sweep starts at
its lowest V* with the aerodynamics switched on in small steps from zero.

p_k() solves the same structure with the model's GAF at real frequencies (Q(i omega) of the
discrete model) by the p-k iteration (Hassig 1971, J. Aircraft 8(11)): exact where the damping
is zero for a continuous structure, so near the state-space crossing it is a check on it — up to
the hold's sampling of the force (the Hodges-Pierce section at 300 steps per cycle: zeta -7e-6;
AGARD M 0.499 at 23 steps per cycle: -0.0066, where p-k also puts two modes on one coalesced root).
"""
import numpy as np
from scipy.linalg import expm

from .modal import mac


class Structure:
    """M q'' + C q' + K q = f in the coordinates the aerodynamic model's inputs are (modal
    coordinates, or h and alpha of a section)."""

    INTEGRATORS = ("exact", "newmark3")

    def __init__(self, M, K, C=None, integrator="exact"):
        """integrator: how the structure is stepped with the model — "exact" (first-order hold of
        the force: the structure's own continuous dynamics) or "newmark3" (the three-level
        beta = 1/3 Newmark of NASTRAN's direct transient and structure-plate, thesis eq. 3.26: a
        coupled time-domain run's own discretization, for comparing with one)."""
        self.M, self.K = np.atleast_2d(np.asarray(M, dtype=float)), np.atleast_2d(np.asarray(K, dtype=float))
        self.C = np.zeros_like(self.M) if C is None else np.atleast_2d(np.asarray(C, dtype=float))
        if integrator not in self.INTEGRATORS:
            raise ValueError(f"integrator '{integrator}'; valid: {', '.join(self.INTEGRATORS)}")
        self.integrator = integrator
        self._holds = {}  # dt -> first_order_hold: the same for every density of a sweep
        self._stiffened = {}  # scale -> Structure (a stiffness sweep)

    def stiffened(self, scale):
        """The structure with its frequencies times `scale` (K scale^2, C scale), masses kept."""
        if scale not in self._stiffened:
            self._stiffened[scale] = Structure(self.M, self.K * scale ** 2, self.C * scale, self.integrator)
        return self._stiffened[scale]

    def frequencies_hz(self):
        return [s.imag / (2 * np.pi) for s, _ in self.modes()]

    @classmethod
    def modal(cls, frequencies_hz, masses=None, damping=None, integrator="exact"):
        """Uncoupled modes: generalized masses (1: mass-normalized), frequencies, damping ratios."""
        omega = 2 * np.pi * np.asarray(frequencies_hz, dtype=float)
        m = np.ones(len(omega)) if masses is None else np.asarray(masses, dtype=float)
        zeta = np.zeros(len(omega)) if damping is None else np.asarray(damping, dtype=float)
        return cls(np.diag(m), np.diag(m * omega ** 2), np.diag(2 * m * zeta * omega), integrator)

    @property
    def size(self):
        return len(self.M)

    def continuous(self):
        """(A_c, B_c) of the state [q, q'] with the force as input."""
        n = self.size
        Minv = np.linalg.inv(self.M)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ self.K, -Minv @ self.C]])
        B = np.vstack([np.zeros((n, n)), Minv])
        return A, B

    def modes(self):
        """[(s, shape)] of the structure alone, Im s > 0, by frequency."""
        lam, vectors = np.linalg.eig(self.continuous()[0])
        found = [(lam[k], vectors[:self.size, k]) for k in range(len(lam)) if lam[k].imag > 0]
        return sorted(found, key=lambda r: r[0].imag)


SWEEPS = ("density", "stiffness")


def at_vstar(structure, reference_vstar, vstar, by="density"):
    """(structure, density ratio rho / rho_ref) of the coupled problem at vstar."""
    if by == "density":
        return structure, (vstar / reference_vstar) ** 2
    if by == "stiffness":
        return structure.stiffened(reference_vstar / vstar), 1.0
    raise ValueError(f"V* by '{by}'; valid: {', '.join(SWEEPS)}")


def lowest_vstar(model, structure, reference_vstar, vmax, points, by="density"):
    """The sweep's first V*: vmax / points, or for a stiffness sweep no lower than where the
    highest mode takes 8 steps of the model per cycle (below, stiffer modes alias in discrete time)."""
    low = vmax / points
    if by == "stiffness":
        low = max(low, reference_vstar * max(structure.frequencies_hz()) * model.dt * 8.0)
    return low


def first_order_hold(structure, dt):
    """(Phi, Gamma_0, Gamma_1): the exact step of the structure for a force linear over it (computed
    once per structure and step)."""
    if dt not in structure._holds:
        structure._holds[dt] = _first_order_hold(structure, dt)
    return structure._holds[dt]


def _first_order_hold(structure, dt):
    Ac, Bc = structure.continuous()
    ns, nf = Bc.shape
    # exp of [[A, B, 0], [0, 0, I/dt], [0, 0, 0]] dt holds Phi, Gamma_0 + Gamma_1 and Gamma_1
    big = np.zeros((ns + 2 * nf, ns + 2 * nf))
    big[:ns, :ns] = Ac * dt
    big[:ns, ns:ns + nf] = Bc * dt
    big[ns:ns + nf, ns + nf:] = np.eye(nf)
    E = expm(big)
    phi, gamma_sum, gamma_1 = E[:ns, :ns], E[:ns, ns:ns + nf], E[:ns, ns + nf:]
    return phi, gamma_sum - gamma_1, gamma_1


def coupled_matrix(model, structure, density_ratio):
    """The one-step matrix of the structure and the model at rho / rho_ref: of [q, q', x]
    ("exact") or [q_n, q_{n-1}, x_n, x_{n-1}] ("newmark3"); q comes first in both."""
    n = structure.size
    if model.B.shape[1] != n or model.C.shape[0] != n:
        raise ValueError(f"the aerodynamic model has {model.B.shape[1]} inputs and {model.C.shape[0]} "
                         f"outputs; the structure has {n} modes")
    if structure.integrator == "newmark3":
        return _newmark3_matrix(model, structure, density_ratio)
    phi, g0, g1 = first_order_hold(structure, model.dt)
    E = np.hstack([np.eye(n), np.zeros((n, n))])  # q from [q, q']
    C, D = density_ratio * model.C, density_ratio * model.D
    # x_{k+1} = A x_k + B q_k; xi_{k+1} (I - G1 D E) = (Phi + G0 D E + G1 C B E) xi_k + (G0 C + G1 C A) x_k
    left = np.eye(2 * n) - g1 @ D @ E
    xi_xi = np.linalg.solve(left, phi + g0 @ D @ E + g1 @ C @ model.B @ E)
    xi_x = np.linalg.solve(left, g0 @ C + g1 @ C @ model.A)
    top = np.hstack([xi_xi, xi_x])
    bottom = np.hstack([model.B @ E, model.A])
    return np.vstack([top, bottom])


def _newmark3_matrix(model, structure, ratio):
    # L q_{n+1} = (2M/dt^2 - K/3) q_n + (-M/dt^2 + C_s/(2dt) - K/3) q_{n-1} + (P_{n+1} + P_n + P_{n-1})/3,
    # L = M/dt^2 + C_s/(2dt) + K/3, P_k = ratio (C x_k + D q_k), x_{n+1} = A x_n + B q_n
    n, r, dt = structure.size, model.order, model.dt
    M, K, Cs = structure.M, structure.K, structure.C
    C, D = ratio * model.C / 3.0, ratio * model.D / 3.0
    left = M / dt ** 2 + Cs / (2 * dt) + K / 3.0 - D
    q_now = 2 * M / dt ** 2 - K / 3.0 + D + C @ model.B
    q_before = -M / dt ** 2 + Cs / (2 * dt) - K / 3.0 + D
    x_now = C @ (model.A + np.eye(r))
    x_before = C
    rows_q = np.linalg.solve(left, np.hstack([q_now, q_before, x_now, x_before]))
    out = np.zeros((2 * n + 2 * r, 2 * n + 2 * r))
    out[:n] = rows_q
    out[n:2 * n, :n] = np.eye(n)
    out[2 * n:2 * n + r, :n] = model.B
    out[2 * n:2 * n + r, 2 * n:2 * n + r] = model.A
    out[2 * n + r:, 2 * n:2 * n + r] = np.eye(r)
    return out


def structural_roots(model, structure):
    """The structure's own roots in the coupled step at zero density, by frequency: exact for
    "exact", the scheme's (shifted) frequencies for "newmark3"."""
    if structure.integrator == "exact":
        return structure.modes()
    found = [(s, shape) for s, shape in roots(model, structure, 0.0) if np.linalg.norm(shape) > 1e-8]
    return sorted(found, key=lambda r: r[0].imag)[:structure.size]


def roots(model, structure, density_ratio):
    """[(s [1/s], q part of the eigenvector)] of the coupled system, oscillatory roots only (Im s > 0)."""
    z, vectors = np.linalg.eig(coupled_matrix(model, structure, density_ratio))
    out = []
    for k, zk in enumerate(z):
        if abs(zk) == 0:
            continue
        s = np.log(zk) / model.dt
        if s.imag > 0:
            out.append((s, vectors[:structure.size, k]))
    return out


def frequency_scale(reference_vstar, vstar, by="density"):
    """Factor from the coupled roots' frequencies to the reported ones: 1 for a density sweep; for a
    stiffness sweep V*/V*_ref — the frequencies of the same problem with the records' structure at
    the speed U_ref V*/V*_ref (Isogai's frame: the structure fixed, the speed following V*)."""
    return vstar / reference_vstar if by == "stiffness" else 1.0


def _describe(s, shape, scale=1.0):
    return {"zeta": float(-s.real / abs(s)), "frequency": float(scale * s.imag / (2 * np.pi)), "s": s,
            "shape": [(float(c.real), float(c.imag)) for c in shape / (np.linalg.norm(shape) or 1.0)]}


def _closest(candidates, s, shape):
    """Index of the candidate root continuing (s, shape): near in s, alike in shape."""
    def distance(c):
        cs, cshape = c
        return abs(cs - s) / abs(s) + (1.0 - mac(cshape, shape))
    return min(range(len(candidates)), key=lambda k: distance(candidates[k]))


def _follow(model, structure, ratio, current):
    """The roots at `ratio` continuing `current` (one per branch), in its order."""
    found = roots(model, structure, ratio)
    taken, out = set(), list(current)
    for j in range(len(current)):
        free = [k for k in range(len(found)) if k not in taken]
        if not free:
            break
        k = free[_closest([found[i] for i in free], *current[j])]
        taken.add(k)
        out[j] = found[k]
    return out


def _origin(model, structure, reference_vstar, v_first, by):
    """(v0, roots per branch) where a sweep starts: zero density, or (stiffness) v_first with the
    aerodynamics ramped in from zero."""
    if by == "density":
        return 0.0, structural_roots(model, structure)
    stiff, ratio = at_vstar(structure, reference_vstar, v_first, by)
    current = structural_roots(model, stiff)
    for r in np.linspace(0.0, ratio, 101)[1:]:
        current = _follow(model, stiff, r, current)
    return v_first, current


def sweep(model, structure, reference_vstar, vstars, start=None, by="density"):
    """V-g/V-f branches [{name, points: [(vstar, {zeta, frequency, shape, s})]}] over increasing vstars,
    followed from zero density (a stiffness sweep: from the lowest vstar, the aerodynamics ramped in),
    or from start = (v0, [(s, shape) per branch]) at v0 < min(vstars)."""
    vstars = sorted(vstars)
    v0, current = start if start else _origin(model, structure, reference_vstar, vstars[0], by)
    current = list(current)
    branches = [{"name": f"mode {j + 1}", "points": []} for j in range(structure.size)]
    if not start and by == "stiffness":  # the first V* is the origin itself
        for j in range(structure.size):
            branches[j]["points"].append((v0, _describe(*current[j], frequency_scale(reference_vstar, v0, by))))
    # steps small enough (1/400 of the range from zero) that no root jumps to a neighbour
    count = max(10, int(round(400 * (vstars[-1] - v0) / vstars[-1])))
    path = sorted(set(np.linspace(v0, vstars[-1], count + 1)[1:]) | set(vstars) - {v0})
    wanted = set(vstars)
    for v in path:
        current = _follow(model, *at_vstar(structure, reference_vstar, v, by), current)
        if v in wanted:
            for j in range(structure.size):
                branches[j]["points"].append((v, _describe(*current[j], frequency_scale(reference_vstar, v, by))))
    return branches


def _state(branches, index):
    """Every branch's (s, shape) at its point `index`: where a sweep goes on from."""
    return [(b["points"][index][1]["s"], np.array([complex(a, c) for a, c in b["points"][index][1]["shape"]]))
            for b in branches]


def flutter_point(model, structure, reference_vstar, vmax, steps=200, tolerance=1e-6, by="density"):
    """The lowest V* (to tolerance, relative) where a branch's damping crosses zero below vmax:
    {vstar, frequency, branch, crossings: every crossing seen} or None."""
    low = lowest_vstar(model, structure, reference_vstar, vmax, steps, by)
    grid = list(np.linspace(low, vmax, steps))
    branches = sweep(model, structure, reference_vstar, grid, by=by)
    seen = []
    for j, branch in enumerate(branches):
        points = branch["points"]
        for i, ((v0, m0), (v1, m1)) in enumerate(zip(points, points[1:])):
            if m0["zeta"] > 0 >= m1["zeta"]:
                crossing = {"branch": branch["name"], "bracket": [v0, v1]}
                crossing.update(_refine(model, structure, reference_vstar, v0, v1, _state(branches, i), j, tolerance,
                                        by))
                seen.append(crossing)
    if not seen:
        return None
    seen.sort(key=lambda c: c["vstar"])
    first = seen[0]
    return {"vstar": first["vstar"], "frequency": first["frequency"], "branch": first["branch"],
            "crossings": seen}


def _refine(model, structure, reference_vstar, lo, hi, state, index, tolerance, by):
    """Bisection of branch `index` between lo (damped; every branch's state there) and hi,
    following the branches on from lo only."""
    point = None
    while hi - lo > tolerance * hi:
        middle = 0.5 * (lo + hi)
        branches = sweep(model, structure, reference_vstar, [middle], start=(lo, state), by=by)
        point = branches[index]["points"][-1][1]
        if point["zeta"] > 0:
            lo, state = middle, _state(branches, -1)
        else:
            hi = middle
    return {"vstar": 0.5 * (lo + hi), "frequency": point["frequency"] if point else None}


def p_k(model, structure, reference_vstar, vstar, iterations=100, tolerance=1e-10, by="density"):
    """Every mode's (zeta, frequency Hz) at vstar by the p-k iteration on the model's GAF."""
    n = structure.size
    structure, ratio = at_vstar(structure, reference_vstar, vstar, by)
    scale = frequency_scale(reference_vstar, vstar, by)
    Minv, K, Cs = np.linalg.inv(structure.M), structure.K, structure.C
    out = []
    for s0, shape in structure.modes():
        omega = abs(s0)
        for _ in range(iterations):
            Q = ratio * model.gaf(omega / (2 * np.pi))
            companion = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ (K - Q), -Minv @ Cs]])
            p, vectors = np.linalg.eig(companion)
            candidates = [(p[k], vectors[:n, k]) for k in range(2 * n) if p[k].imag > 0]
            k = _closest(candidates, complex(0.0, omega), shape)
            root, shape = candidates[k]
            if abs(root.imag - omega) <= tolerance * omega:
                omega = root.imag
                break
            omega = root.imag
        out.append({"zeta": float(-root.real / abs(root)), "frequency": float(scale * root.imag / (2 * np.pi))})
    return out
