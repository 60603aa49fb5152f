"""A free jet breaking into spray: the renormalisation's ill-conditioned fallback in use (stability envelope).

    python validation/stability/free_jet.py --out results/validation/stability/free_jet \\
        --json validation/stability/free_jet_metrics.json

Scene ``config/cases/free_jet.yaml``: a water jet 0.24 m long and 0.06 m thick (6 layers, dx = 0.01 m)
in the air of a closed 1 m x 0.6 m box (mirror walls on every face), quasi-2D (4 layers in y), gravity
-z.  The schema has no initial velocity, so :func:`initial_state` sets it on the built scene (and
rho = rho0: a body in free fall carries no pressure).  Rows:

* the jet at u = u_max = 4 m/s along +x: it flies 0.75 m, falling 0.17 m, strikes the far wall at
  t = 0.19 s and splashes into sheets along the wall and spray, to t = 0.4 s; with c0 = 10 u_max (the
  default factor) and 20 u_max;
* a stretching free sheet in the middle of the box, u = a (x - x_c), w = -a (z - z_c) (incompressible
  extension, a = 8 1/s): it thins below the kernel support and tears into fragments in the air, to
  t = 0.18 s (before its ends reach the walls).

Each row runs in a child process with a wall-clock limit (envelope.run_isolated): it ends completed or
with the blow-up guard's cause and step, or is recorded as timed out -- nothing hangs.  Recorded from the
diagnostics every 5 ms: the renormalisation's fallbacks (``gradient_fallbacks``: the particles whose
matrix B is ill-conditioned, lambda_min < 0.2 or fewer than 20 neighbours, where the density gradient of
the delta-term is set to zero) -- the largest count and fraction, their time-mean fraction, the time of
the first; the energy balance of the closed box (total E = kinetic + potential + elastic against E(0):
at the end, its lowest, and the largest rise over one diagnostics interval; nothing feeds energy in, so
a rise would be the scheme's); the largest density deviation and speed; the safeguard activations; and
the break-up at the end: the fragments (particles connected within 1.5 dx), the largest fragment's share
of the particles and the particles in fragments of at most one particle column (4 particles: spray).
"""
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from envelope import ROOT, Metrics, parse_args, run_isolated, write_row  # noqa: E402  (validation/ is not a package)

SCENE = ROOT / "config" / "cases" / "free_jet.yaml"
TIMEOUT_S = 900  # wall-clock limit of one row
SPRAY_MAX = 4  # particles in a fragment of one particle column across the slab
CASES = {
    "jet 4 m/s onto the far wall, c0 = 10 u_max (40 m/s)": {"over": {}, "field": "uniform", "t_end": 0.4},
    "jet 4 m/s onto the far wall, c0 = 20 u_max (80 m/s)": {"over": {"physics.c0_factor": 20.0},
                                                             "field": "uniform", "t_end": 0.4},
    "stretching free sheet, a = 8 1/s, in the air (c0 = 20 m/s)": {
        "over": {"physics.u_max": 2.0, "fluid.0.box.min": [0.38, 0.0, 0.38], "fluid.0.box.max": [0.62, 0.04, 0.44]},
        "field": "stretch", "rate": 8.0, "t_end": 0.18},
}


def build(case, t_end=None):
    """The scene of a row with its initial state (:func:`initial_state`) and the loaded configuration."""
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cfg = load_scene(SCENE, overrides={"run.t_end": t_end or case["t_end"], **case["over"]})
    scene = build_scene(cfg)
    initial_state(scene, cfg, case)
    return cfg, scene


def initial_state(scene, cfg, case):
    """The jet's velocity (u_max along +x, or the stretching field about the block's centre) and a
    pressure-free start: rho = rho0, m = rho0 dx^3."""
    f = scene.fluid
    f.v[:] = 0.0
    if case["field"] == "uniform":
        f.v[:, 0] = cfg.physics.u_max
    else:
        lo, hi = np.array(cfg.fluid[0].min), np.array(cfg.fluid[0].max)
        c = 0.5 * (lo + hi)
        f.v[:, 0] = case["rate"] * (f.x[:, 0] - c[0])
        f.v[:, 2] = -case["rate"] * (f.x[:, 2] - c[2])
    f.rho[:] = scene.eos.rho0
    f.m[:] = scene.eos.rho0 * scene.dx**3


def fragments(x, dx):
    """Sizes of the groups of particles connected within 1.5 dx, largest first."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    pairs = cKDTree(x).query_pairs(1.5 * dx, output_type="ndarray")
    n = len(x)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    return np.sort(np.bincount(label))[::-1]


def run_case(case, t_end=None):
    """Run one row in this process; its metrics (module docstring)."""
    from solver import Simulation

    cfg, scene = build(case, t_end)
    sim = Simulation(scene, t_end=cfg.run.t_end, progress_interval_s=0,
                     diagnostics_interval=cfg.run.diagnostics_interval)
    t0 = time.perf_counter()
    rec = sim.run()
    wall = time.perf_counter() - t0
    h = sim.history
    n = scene.fluid.n
    t = np.array([r["time"] for r in h])
    fb = np.array([r["gradient_fallbacks"] for r in h])
    e = np.array([r["total_energy"] for r in h])
    sizes = fragments(sim.fluid.x, scene.dx)
    first = np.flatnonzero(fb > 0)
    return {
        "status": rec["status"], "error": rec["error"], "steps": rec["steps"], "t_reached": rec["time_reached"],
        "t_end": cfg.run.t_end, "wall_time_s": wall, "particles": int(n), "c0": scene.eos.c0,
        "u_max": cfg.physics.u_max,
        "gradient_fallbacks_max": int(fb.max()), "gradient_fallbacks_max_fraction": float(fb.max() / n),
        "gradient_fallbacks_end": int(fb[-1]), "gradient_fallbacks_mean_fraction": float(fb.mean() / n),
        "first_fallback_time": float(t[first[0]]) if first.size else None,
        "energy_end_over_initial": float(e[-1] / e[0]), "energy_min_over_initial": float(e.min() / e[0]),
        "energy_max_rise_over_initial": float(np.diff(e).max() / e[0]) if len(e) > 1 else None,
        "max_density_deviation": max(r["max_density_deviation"] for r in h),
        "max_speed_over_u_max": max(r["max_speed"] for r in h) / cfg.physics.u_max,
        "wall_corrections": rec["wall_corrections"],
        "fragments_end": int(sizes.size), "largest_fragment_share_end": float(sizes[0] / n),
        "spray_particles_end": int(sizes[sizes <= SPRAY_MAX].sum()),
    }


def main(argv=None):
    args = parse_args(__doc__, "results/validation/stability/free_jet", argv)
    if args.child:  # run_isolated's child: one row
        write_row(args.out, run_case(CASES[args.child]))
        return 0
    metrics = Metrics(args, __file__, "config/cases/free_jet.yaml", CASES, timeout_s=TIMEOUT_S)
    for name, case in metrics.selected(CASES):
        metrics.add(name, run_isolated(__file__, name, metrics.out / f"row{list(CASES).index(name)}", TIMEOUT_S))
    return 0


if __name__ == "__main__":
    sys.exit(main())
