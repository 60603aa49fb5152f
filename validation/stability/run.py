"""Stability envelope on stiff and extreme settings: the quasi-2D dam break at a/dx = 10.

    python validation/stability/run.py --out results/validation/stability --json validation/stability/metrics.json

Runs the Martin & Moyce dam break (to T = 4.2) with one setting pushed at a time
-- CFL up to the RK4 limit, no artificial viscosity, no density diffusion, a
sound speed of only 5 sqrt(gH) or 2 sqrt(gH), the Wendland C2 kernel -- and
records whether the run completes, the guard's cause if not, the largest density
deviation, the energy check and the front error.  About 5 minutes on 2 cores.
"""
import math
import sys
import time
import warnings
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from envelope import ROOT, Metrics, parse_args  # noqa: E402  (validation/ is not a package)

SCENE = ROOT / "config" / "cases" / "dam_break_quasi2d.yaml"
T_END = 0.3
A = 0.1
G_H = math.sqrt(9.81 * 0.2)
CASES = {
    "reference (CFL 1.5, alpha 0.01, delta 0.1, c0 = 10 max(u_max, sqrt(gH)))": {},
    "CFL 2.5": {"numerics.cfl": 2.5},
    "CFL 3.0": {"numerics.cfl": 3.0},
    "alpha = 0 (no artificial viscosity)": {"numerics.alpha": 0.0},
    "delta = 0 (no density diffusion)": {"numerics.density_diffusion": "none"},
    "Molteni-Colagrossi diffusion": {"numerics.density_diffusion": "molteni_colagrossi"},
    "c0 = 5 sqrt(gH) (Mach 0.28 on sqrt(2gH))": {"physics.c0": 5 * G_H},
    "c0 = 2 sqrt(gH) (Mach 0.71)": {"physics.c0": 2 * G_H},
    "Wendland C2, h/dx = 1.8": {"numerics.kernel": "wendland_c2", "numerics.h_over_dx": 1.8},
}


def run(over):
    from shipwave.config import load_scene
    from shipwave.analysis.dam_break import front_error
    from shipwave.scenes import build_scene
    from solver import Simulation

    dx = A / 10
    base = {"numerics.dx": dx, "run.t_end": T_END, "domain.max": [0.6, 4 * dx, 0.3], "fluid.0.box.max": [0.1, 4 * dx, 0.2]}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cfg = load_scene(SCENE, overrides={**base, **over})
    scene = build_scene(cfg)
    sim = Simulation(scene, t_end=T_END, progress_interval_s=0)
    fr = []
    sim.add_callback(lambda s: fr.append((s.time, s.fluid.x[:, 0].max() + 0.5 * dx)), 0.0025)
    t0 = time.perf_counter()
    rec = sim.run()
    wall = time.perf_counter() - t0
    e = np.array([r["total_energy"] for r in sim.history])
    fr = np.array(fr)
    err = front_error(fr[:, 0], fr[:, 1], A, z_max=5.0) if len(fr) > 2 else {"rms_Z": None}
    return {
        "status": rec["status"], "error": rec["error"], "steps": rec["steps"], "t_reached": rec["time_reached"],
        "wall_time_s": wall, "c0": scene.eos.c0,
        "max_density_deviation": max((r["max_density_deviation"] for r in sim.history), default=None),
        "energy_max_step_increase_rel": float(np.diff(e).max() / e[0]) if len(e) > 1 else None,
        "rms_Z": err["rms_Z"], "wall_corrections": rec["wall_corrections"],
    }


def main(argv=None):
    args = parse_args(__doc__, "results/validation/stability", argv)
    metrics = Metrics(args, __file__, scene=str(SCENE.relative_to(ROOT)), names=CASES, a_over_dx=10, t_end=T_END)
    for name, over in metrics.selected(CASES):
        row = run(over)
        metrics.add(name, row, table_line(name, row))
    lines = ["| setting | status | steps | max \\|rho-rho0\\|/rho0 | max energy step increase / E0 | RMS(Z) | wall [s] |",
             "|---|---|---|---|---|---|---|"] + [table_line(k, m) for k, m in metrics.doc["rows"].items()]
    (Path(args.out) / "stability.md").write_text("\n".join(lines) + "\n")
    return 0


def table_line(name, m):
    """The row of ``stability.md`` for one setting's metrics."""
    status = m["status"] if m["status"] == "completed" else f"stopped at t = {m['t_reached']:.3g} s: " + \
        m["error"].split(": ", 1)[1].split(";")[0]
    rms = "-" if m["rms_Z"] is None else f"{m['rms_Z']:.3f}"
    de = "-" if m["energy_max_step_increase_rel"] is None else f"{m['energy_max_step_increase_rel']:.1e}"
    dd = "-" if m["max_density_deviation"] is None else f"{m['max_density_deviation']:.3f}"
    return f"| {name} | {status} | {m['steps']} | {dd} | {de} | {rms} | {m['wall_time_s']:.0f} |"


if __name__ == "__main__":
    sys.exit(main())
