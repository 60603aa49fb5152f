"""Rotating square patch (Colagrossi 2005; Antuono et al. 2010; Le Touze et al. 2013), quasi-2D.

    python validation/stability/rotating_square.py --out results/validation/stability/rotating_square \\
        --json validation/stability/rotating_square_metrics.json

A free-surface square of side L = 1 m, no gravity, starts in rigid rotation u = omega (-y, x) with
omega = 1 rad/s and the pressure of the incompressible problem at t = 0: lap p = 2 rho omega^2 in the
square, p = 0 on its sides,

    p(x, y) = rho sum_{m, n odd} -32 omega^2 / (m n pi^2 ((m pi/L)^2 + (n pi/L)^2)) sin(m pi x'/L) sin(n pi y'/L)

(x', y' from a corner; the form of the SPHinXsys test ``rotation_patch``, derived again in
:func:`series_pressure`).  The whole patch is in tension (p < 0): the tensile-instability test.  The
scene is ``config/cases/rotating_square.yaml``; the schema has no initial velocity or pressure field,
so :func:`initial_state` sets ``fluid.v``, ``fluid.rho`` and ``fluid.m`` on the built scene.

Measured against the known answers: the angular momentum L_z (conserved exactly by the pairwise
central forces), the mean vorticity (Kelvin: the circulation round the free surface stays 2 omega L^2
in inviscid flow), the kinetic energy (conserved in inviscid incompressible flow: its loss is the
scheme's dissipation), the centre pressure against the analytic initial value, the arm tips' distance
from the centre, and the particle distribution (voids enclosed in the fluid, closest pair).  Rows:
delta = 0.1 at L/dx = 20 and 30, the Wendland C2 kernel and delta = 0 at L/dx = 20.  The particle
shifting is refused in this quasi-2D slab (shipwave/config/checks.py: it rearranges the slab's layers).
"""
import math
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from envelope import ROOT, Metrics, parse_args  # noqa: E402  (validation/ is not a package)

SCENE = ROOT / "config" / "cases" / "rotating_square.yaml"
L = 1.0
OMEGA = 1.0
LAYERS = 4  # particle layers across the slab (z)
SIGMA_G = 0.1801178221  # truncated Gaussian, 3D (solver/kernels/gaussian.py): the measures' kernel
H_MEASURE = 1.33  # the measures' smoothing length / dx, whatever kernel the run uses

CASES = {
    "delta = 0.1, L/dx = 20": {"n": 20, "over": {}},
    "Wendland C2, h/dx = 2, delta = 0.1, L/dx = 20": {"n": 20, "over": {"numerics.kernel": "wendland_c2",
                                                                         "numerics.h_over_dx": 2.0}},
    "delta = 0 (no density diffusion), L/dx = 20": {"n": 20, "over": {"numerics.density_diffusion": "none"}},
    "delta = 0.1, L/dx = 30": {"n": 30, "over": {}},
}


# ---------------------------------------------------------------------------------------- the answer
def series_pressure(xs, ys, rho=1000.0, omega=OMEGA, side=L, modes=199):
    """Initial pressure [Pa] at corner-based coordinates ``xs, ys`` in [0, side]: the solution of
    lap p = 2 rho omega^2 (the divergence of the rigid rotation's acceleration, -grad.((u.grad)u) =
    2 omega^2) with p = 0 on the sides.  2 rho omega^2 = sum_{m,n odd} 32 rho omega^2/(pi^2 m n)
    sin sin, and each mode's Laplacian is -k^2 (k^2 = (m pi/L)^2 + (n pi/L)^2), hence the coefficients
    -32 rho omega^2 / (pi^2 m n k^2).  Odd m, n up to ``modes``."""
    xs, ys = np.atleast_1d(np.asarray(xs, float)), np.atleast_1d(np.asarray(ys, float))
    k = np.arange(1, modes + 1, 2, dtype=float)
    kx = k * math.pi / side
    coef = -32.0 * rho * omega**2 / (math.pi**2 * k[:, None] * k[None, :] * (kx[:, None] ** 2 + kx[None, :] ** 2))
    out = np.empty(xs.shape)
    for s in range(0, xs.size, 2048):  # chunks: (modes/2)^2 terms per point
        sx = np.sin(np.outer(xs.ravel()[s:s + 2048], kx))
        sy = np.sin(np.outer(ys.ravel()[s:s + 2048], kx))
        out.ravel()[s:s + 2048] = np.einsum("pm,mn,pn->p", sx, coef, sy)
    return out


def centre_pressure_analytic(rho=1000.0, omega=OMEGA, side=L):
    """p at the centre at t = 0 [Pa] (= -0.1473 rho omega^2 L^2)."""
    return float(series_pressure([side / 2], [side / 2], rho, omega, side, modes=999)[0])


# ---------------------------------------------------------------------------------------- the scene
def overrides(n, t_end=None):
    """Scene overrides for L/dx = n (the slab keeps LAYERS layers)."""
    dx = L / n
    over = {"numerics.dx": dx, "domain.max": [14.0, 14.0, LAYERS * dx],
            "fluid.0.box.max": [0.5 * L, 0.5 * L, LAYERS * dx]}
    if t_end is not None:
        over["run.t_end"] = t_end
    return over


def build(n, over=None, t_end=None):
    """The solver scene at L/dx = n, with the initial state set."""
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cfg = load_scene(SCENE, overrides={**overrides(n, t_end), **(over or {})})
    scene = build_scene(cfg)
    initial_state(scene)
    return cfg, scene


def initial_state(scene, omega=OMEGA, side=L):
    """Rigid rotation about the square's centre and the series pressure (rho = rho0 + p/c0^2, m = rho dx^3,
    so each particle's volume is still its lattice cell)."""
    f, eos = scene.fluid, scene.eos
    c = np.array([0.0, 0.0])
    x, y = f.x[:, 0] - c[0], f.x[:, 1] - c[1]
    f.v[:] = 0.0
    f.v[:, 0] = -omega * y
    f.v[:, 1] = omega * x
    p = series_pressure(x + side / 2, y + side / 2, eos.rho0, omega, side)
    f.rho[:] = eos.rho0 + p / eos.c0**2
    f.m[:] = f.rho * scene.dx**3


# ---------------------------------------------------------------------------------------- measures
def _with_images(x, v, zlo, zhi):
    """The particles and their mirror images across the two z walls (the slab's ghosts)."""
    xa, xb = x.copy(), x.copy()
    xa[:, 2] = 2 * zlo - x[:, 2]
    xb[:, 2] = 2 * zhi - x[:, 2]
    va, vb = v.copy(), v.copy()
    va[:, 2] *= -1
    vb[:, 2] *= -1
    return np.concatenate([x, xa, xb]), np.concatenate([v, va, vb])


def _pairs(x, xs, radius):
    from scipy.spatial import cKDTree

    lists = cKDTree(xs).query_ball_point(x, radius)
    i = np.repeat(np.arange(len(x)), [len(a) for a in lists])
    j = np.concatenate([np.asarray(a, dtype=np.int64) for a in lists])
    return i, j


def vorticity(x, v, rho, m, h, zlo, zhi):
    """omega_z of every particle from the renormalised SPH velocity gradient (B^-1 sum (u_j - u_i) grad W V_j),
    with the z walls' mirror images in the sums (exact for a linear field, also at the free surface)."""
    n = len(x)
    xs, vs = _with_images(x, v, zlo, zhi)
    vol = np.tile(m / rho, 3)
    i, j = _pairs(x, xs, 3 * h)
    keep = i != j
    i, j = i[keep], j[keep]
    rij = x[i] - xs[j]
    gw = (-2 * SIGMA_G / h**5 * np.exp(-np.einsum("ij,ij->i", rij, rij) / h**2))[:, None] * rij * vol[j, None]
    B = np.zeros((n, 3, 3))
    G = np.zeros((n, 3, 3))
    dr = -rij
    du = vs[j] - v[i]
    for a in range(3):
        for b in range(3):
            B[:, a, b] = np.bincount(i, dr[:, a] * gw[:, b], n)
            G[:, a, b] = np.bincount(i, du[:, a] * gw[:, b], n)  # = sum_c (d u_a / d x_c) B_cb
    grad = np.einsum("nac,ncb->nab", G, np.linalg.inv(B))  # grad[n, a, b] = d u_a / d x_b
    return grad[:, 1, 0] - grad[:, 0, 1]


def one_layer(x, ids):
    """The particles of the slab's first layer (the lattice numbers z fastest; the flow keeps the layers
    identical to round-off, so one layer is the 2D flow)."""
    return x[ids % LAYERS == 0]


def voids(x, dx, cell=0.5):
    """Holes in the particle cloud (projected on x-y): grid points farther than dx from every particle that
    the fluid encloses.  Returns ``(hole_area / L^2, largest empty radius in the holes / dx,
    closest pair / dx)``.  On any lattice of spacing <= 1.4 dx no grid point is that far from a particle."""
    from scipy import ndimage
    from scipy.spatial import cKDTree

    xy = x[:, :2]
    tree = cKDTree(xy)
    d_pair = tree.query(xy, k=2)[0][:, 1].min()
    lo, hi = xy.min(axis=0) - 2 * dx, xy.max(axis=0) + 2 * dx
    gx = np.arange(lo[0], hi[0], cell * dx)
    gy = np.arange(lo[1], hi[1], cell * dx)
    pts = np.stack(np.meshgrid(gx, gy, indexing="ij"), axis=-1).reshape(-1, 2)
    dist = tree.query(pts)[0].reshape(len(gx), len(gy))
    full = dist <= dx
    holes = ndimage.binary_fill_holes(full) & ~full
    area = holes.sum() * (cell * dx) ** 2 / L**2
    r_hole = float(dist[holes].max() / dx) if holes.any() else 0.0
    return float(area), r_hole, float(d_pair / dx)


def centre_pressure(x, p, rho, m, h, centre):
    """Shepard interpolation of p at ``centre`` (x-y; every layer of the slab) [Pa]."""
    r2 = (x[:, 0] - centre[0]) ** 2 + (x[:, 1] - centre[1]) ** 2
    near = r2 < (3 * h) ** 2
    w = (np.exp(-r2[near] / h**2) - math.exp(-9.0)) * m[near] / rho[near]
    return float((w * p[near]).sum() / w.sum())


class Recorder:
    """The measures every ``interval`` simulated seconds (a Simulation callback)."""

    def __init__(self, scene, full=True, keep=None):
        self.scene, self.full, self.rows = scene, full, []
        self.keep, self.states = list(keep or []), {}  # times [s] whose first layer (x, y, p) is kept
        self.zlo, self.zhi = float(scene.domain_lo[2]), float(scene.domain_hi[2])

    def __call__(self, sim):
        s, f = self.scene, sim.fluid
        m, x, v, rho = f.m, f.x, f.v, f.rho
        cm = m @ x / m.sum()
        r = x - cm
        lz = float(m @ (r[:, 0] * v[:, 1] - r[:, 1] * v[:, 0]))
        iz = float(m @ (r[:, 0] ** 2 + r[:, 1] ** 2))
        p = s.eos.pressure(rho)
        rr = np.hypot(r[:, 0], r[:, 1])
        k = int(np.argmax(rr))
        row = {"t": sim.time, "step": sim.step, "Lz": lz, "Iz": iz, "omega_eff": lz / iz,
               "kinetic_energy": 0.5 * float(m @ np.einsum("ij,ij->i", v, v)),
               "p_centre": centre_pressure(x, p, rho, m, H_MEASURE * s.dx, cm), "p_min": float(p.min()), "p_max": float(p.max()),
               "r_tip": float(rr[k]), "tip_angle": float(math.atan2(r[k, 1], r[k, 0])),
               "max_density_deviation": float(np.abs(rho / s.eos.rho0 - 1).max())}
        if self.full:
            w = vorticity(x, v, rho, m, H_MEASURE * s.dx, self.zlo, self.zhi)
            vol = m / rho
            row["mean_vorticity"] = float(vol @ w / vol.sum())
            row["vorticity_rms_dev"] = float(np.sqrt(vol @ (w - row["mean_vorticity"]) ** 2 / vol.sum()))
            row["void_area"], row["void_radius_dx"], row["closest_pair_dx"] = voids(one_layer(x, f.id), s.dx)
            if self.keep and sim.time >= self.keep[0] - 1e-6:  # the first record at or after a kept time
                while self.keep and sim.time >= self.keep[0] - 1e-6:
                    self.keep.pop(0)
                lay = f.id % LAYERS == 0
                self.states[f"{sim.time * OMEGA:.4f}"] = np.column_stack([x[lay, :2], p[lay]])
        self.rows.append(row)


def run(n, over=None, t_end=6 * math.pi / OMEGA, interval=math.pi / 8, full=True, out=None):
    """One run; returns ``(record, rows, scene, simulation)`` (the simulation holds the last state)."""
    from solver import Simulation

    cfg, scene = build(n, over, t_end)
    sim = Simulation(scene, t_end=t_end, out_dir=out, snapshot_interval=math.pi / 2 if out else None,
                     diagnostics_interval=0.05, progress_interval_s=0)
    rec_cb = Recorder(scene, full, keep=[k * math.pi / 4 / OMEGA for k in range(1, 25)])
    sim.add_callback(rec_cb, interval)
    t0 = time.perf_counter()
    rec = sim.run()
    rec["wall_time_s_measured"] = time.perf_counter() - t0
    sim.kept_states = rec_cb.states
    return rec, rec_cb.rows, scene, sim


def summarise(rec, rows, scene, n):
    p0 = centre_pressure_analytic(scene.eos.rho0)
    r0 = rows[0]
    ts = np.array([r["t"] for r in rows])

    def at(t):
        return rows[int(np.argmin(np.abs(ts - t)))]

    last = rows[-1]
    out = {
        "status": rec["status"], "error": rec["error"], "steps": rec["steps"], "t_reached": rec["time_reached"],
        "t_omega_reached": rec["time_reached"] * OMEGA, "wall_time_s": rec["wall_time_s_measured"],
        "L_over_dx": n, "dx": scene.dx, "particles": int(scene.fluid.n), "c0": scene.eos.c0,
        "artificial_viscosity_m2_s": scene.summary()["artificial_viscosity_m2_s"],
        "p_centre_analytic_Pa": p0, "p_centre_analytic_over_rho_omega2_L2": p0 / (scene.eos.rho0 * OMEGA**2 * L**2),
        "p_centre_t0_Pa": r0["p_centre"],
        "Lz_end_over_Lz0": last["Lz"] / r0["Lz"],
        "kinetic_energy_end_over_0": last["kinetic_energy"] / r0["kinetic_energy"],
        "omega_eff_end": last["omega_eff"],
        "r_tip_end_over_L": last["r_tip"] / L,
        "max_density_deviation": max(r["max_density_deviation"] for r in rows),
        "wall_corrections": rec["wall_corrections"],
    }
    for k in (2, 4, 6):  # t omega = 2 pi, 4 pi, 6 pi
        r = at(k * math.pi / OMEGA)
        if abs(r["t"] - k * math.pi / OMEGA) < 0.2:
            tag = f"t_omega_{k}pi"
            out[f"p_centre_over_analytic_{tag}"] = r["p_centre"] / p0
            out[f"kinetic_energy_over_0_{tag}"] = r["kinetic_energy"] / r0["kinetic_energy"]
            out[f"r_tip_over_L_{tag}"] = r["r_tip"] / L
            if "mean_vorticity" in r:
                out[f"mean_vorticity_over_2omega_{tag}"] = r["mean_vorticity"] / (2 * OMEGA)
    if "mean_vorticity" in r0:
        out["mean_vorticity_t0_over_2omega"] = r0["mean_vorticity"] / (2 * OMEGA)
        out["mean_vorticity_end_over_2omega"] = last["mean_vorticity"] / (2 * OMEGA)
        out["void_area_max_over_L2"] = max(r["void_area"] for r in rows)
        out["void_radius_max_dx"] = max(r["void_radius_dx"] for r in rows)
        out["closest_pair_min_dx"] = min(r["closest_pair_dx"] for r in rows)
        first = next((r["t"] for r in rows if r["void_area"] > 0), None)
        out["first_void_t_omega"] = None if first is None else first * OMEGA
    out["series"] = {k: [r.get(k) for r in rows] for k in rows[0]}
    return out


def main(argv=None):
    args = parse_args(__doc__, "results/validation/stability/rotating_square", argv)
    metrics = Metrics(args, __file__, "config/cases/rotating_square.yaml", CASES, L=L, omega=OMEGA)
    for name, case in metrics.selected(CASES):
        rec, rows, scene, sim = run(case["n"], case["over"])
        # the first layer's (x, y, p) every pi/4 of t omega: the shape of the patch
        np.savez_compressed(metrics.out / f"layers_{list(CASES).index(name)}.npz", **sim.kept_states)
        m = summarise(rec, rows, scene, case["n"])
        metrics.add(name, m, f"{name}: {m['status']} t omega = {m['t_omega_reached']:.2f}, {m['steps']} steps, "
                    f"{m['wall_time_s']:.0f} s; p_c(0)/analytic {m['p_centre_t0_Pa'] / m['p_centre_analytic_Pa']:.4f}, "
                    f"Lz {m['Lz_end_over_Lz0']:.6f}, KE {m['kinetic_energy_end_over_0']:.4f}, "
                    f"voids {m.get('void_area_max_over_L2')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
