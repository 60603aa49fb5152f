"""Two-band hydrostatic tank: the still-water acceptance of the multi-resolution layer (seed §V.B).

Usage (from the repository root; four runs of ~1 000–2 000 particles to t sqrt(g/H) = 50; 26 min in all
on the shared 2 cores, the rows' wall_time_s in metrics.json):

    python validation/multi_resolution/tank.py --out results/validation/multi_resolution/tank \\
        --json validation/multi_resolution/metrics.json [--only NAME ...]

``config/cases/hydrostatic_tank.yaml`` (H = 0.2 m, dx = 0.01 m) on a 0.1 m square footprint (mirror walls
make the footprint irrelevant for still water), each row to t sqrt(g/H) = 50 (the acceptance asks >= 30;
the single-resolution cubic lattice rearranges between 20 and 30, its kinetic energy rising ~470-fold, and
settles after):

* ``single``: one resolution (the reference);
* ``two-band``: ``multi_resolution: {band_depth: 0.08, ratio: 1.5}`` (8 fine layers under the surface,
  coarse particles 1.5 dx apart below, one h);
* the same two with ``particle_shifting: {coefficient: 1}``.

Measured: the kinetic energy relative to M g H / 2 in windows of 5 time units and its plateau (mean over
the last fifth, as validation/hydrostatic_tank); on the final state the pressure across the interface
(p - rho0 g (H - z) of the fine particles within one coarse spacing above it against the coarse ones
within one below, relative to rho0 g H), the interface drift (the mean displacement of the lowest fine
layer and of the highest coarse layer, and the largest of one particle, in fine dx), the bottom pressure
and the coarse particles within 2h of the free surface.  The acceptance: jump <= 0.5 % of rho0 g H, drift <= 0.5 dx, plateau <= 2 x the
single-resolution run's.
"""
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "validation" / "stability"))
from envelope import Metrics, parse_args  # noqa: E402  (the shared --out/--json/--only and metrics document)

SCENE = ROOT / "config" / "cases" / "hydrostatic_tank.yaml"
FOOTPRINT = 0.1
T_NONDIM = 50.0  # as validation/hydrostatic_tank: the cubic lattice rearranges at t sqrt(g/H) ~ 20-30
BAND = {"band_depth": 0.08, "ratio": 1.5}
ROWS = {
    "single": {},
    "two-band": {"multi_resolution": BAND},
    "single, shifting C = 1": {"particle_shifting": {"coefficient": 1.0}},
    "two-band, shifting C = 1": {"multi_resolution": BAND, "particle_shifting": {"coefficient": 1.0}},
}


def run_row(over, t_nondim=T_NONDIM):
    """One run; returns (metrics, config)."""
    from shipwave.analysis.hydrostatic_tank import tank_metrics
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene
    from solver import Simulation

    base = {"domain.max": [FOOTPRINT, FOOTPRINT, 0.25], "fluid.0.box.max": [FOOTPRINT, FOOTPRINT, 0.2]}
    cfg = load_scene(SCENE, overrides={**base, **over})
    depth, g, rho0 = cfg.fluid[0].max[2] - cfg.fluid[0].min[2], cfg.physics.g, cfg.physics.rho0
    t_end = t_nondim / math.sqrt(g / depth)
    scene = build_scene(cfg)
    order0 = np.argsort(scene.fluid.id)
    x0, m = scene.fluid.x[order0].copy(), scene.fluid.m[order0].copy()  # the initial state, in id order
    sim = Simulation(scene, t_end=t_end, diagnostics_interval=t_end / 600, progress_interval_s=0)
    t0 = time.perf_counter()
    rec = sim.run()
    wall = time.perf_counter() - t0
    out = {"status": rec["status"], "error": rec.get("error"), "wall_time_s": wall, "steps": int(sim.step),
           "n_particles": int(sim.fluid.n), "dx_m": scene.dx, "h_m": scene.h, "c0_m_s": scene.eos.c0,
           "pair_interactions": rec.get("pair_interactions")}
    if rec["status"] != "completed":
        return out, cfg
    f = sim.fluid
    t = np.array([r["time"] for r in sim.history]) * math.sqrt(g / depth)
    ke = np.array([r["kinetic_energy"] for r in sim.history]) / (0.5 * m.sum() * g * depth)
    out["kinetic_energy_windows"] = {f"{a}-{a + 5}": float(ke[(t >= a) & (t < a + 5)].mean())
                                     for a in range(0, int(t_nondim), 5)}
    out["kinetic_energy_peak_rel"] = float(ke.max())
    tank = tank_metrics(sim, depth, g, rho0)  # the plateau and bottom pressure as validation/hydrostatic_tank
    out["kinetic_energy_plateau_rel"] = tank["kinetic_energy_plateau_rel"]
    out["bottom_pressure_rel_error"] = tank["bottom_pressure_rel_error"]
    bands = [b for b in sim.boundaries if b.name == "multi_resolution"]
    if bands:
        mr = bands[0].record(sim)
        order = np.argsort(f.id)
        x, pp = f.x[order], scene.eos.pressure(f.rho)[order]
        coarse = np.asarray(f.m[order]) > mr["coarse_mass_threshold_kg"]
        coarse0 = m > mr["coarse_mass_threshold_kg"]
        z_i, dxc = mr["interface_z"], max(sp[2] for sp in mr["coarse_spacing"])
        resid = pp - rho0 * g * (depth - x[:, 2])
        above = ~coarse & (x[:, 2] < z_i + dxc)
        below = coarse & (x[:, 2] > z_i - dxc)
        out["interface_z_m"] = z_i
        out["pressure_jump_rel"] = float((resid[above].mean() - resid[below].mean()) / (rho0 * g * depth))
        out["pressure_residual_fine_rel"] = float(resid[above].mean() / (rho0 * g * depth))
        out["pressure_residual_coarse_rel"] = float(resid[below].mean() / (rho0 * g * depth))
        # the interface's drift: the mean displacement of the particles of the two layers that meet there
        # (the lowest fine one, the highest coarse one, by their initial levels); and the largest excursion
        # of one particle across the interface level (the highest coarse, the lowest fine particle)
        fine_layer = ~coarse0 & (x0[:, 2] < x0[~coarse0, 2].min() + 0.5 * scene.dx)
        coarse_layer = coarse0 & (x0[:, 2] > x0[coarse0, 2].max() - 0.5 * dxc)
        dz = (x[:, 2] - x0[:, 2]) / scene.dx
        out["fine_bottom_layer_drift_dx"] = float(dz[fine_layer].mean())
        out["coarse_top_layer_drift_dx"] = float(dz[coarse_layer].mean())
        out["fine_lowest_particle_drift_dx"] = float((x[~coarse, 2].min() - x0[~coarse0, 2].min()) / scene.dx)
        out["coarse_highest_particle_drift_dx"] = float((x[coarse, 2].max() - x0[coarse0, 2].max()) / scene.dx)
        out["n_coarse_near_surface_max"] = int(max(r["n_coarse_near_surface"] for r in sim.history))
        out["particles_per_band"] = mr["particles_per_band"]
        out["pair_evaluations_mean_per_rhs_evaluation"] = mr["pair_evaluations_mean_per_rhs_evaluation"]
    return out, cfg


def main(argv=None):
    args = parse_args(__doc__, "results/validation/multi_resolution/tank", argv, extra=lambda ap: ap.add_argument(
        "--t-nondim", type=float, default=T_NONDIM, help="run length, t sqrt(g/H) (a quick look)"))
    metrics = Metrics(args, __file__, scene=str(SCENE.relative_to(ROOT)), names=ROWS, footprint_m=FOOTPRINT,
                      t_sqrt_g_over_H=args.t_nondim, band=BAND)
    for name, case in metrics.selected(ROWS):
        row, _ = run_row(case, args.t_nondim)
        metrics.add(name, row, f"{name} {json.dumps({k: v for k, v in row.items() if not isinstance(v, dict)})}")
    rows = metrics.doc["rows"]
    single = rows.get("single", {}).get("kinetic_energy_plateau_rel")
    if single:
        for r in rows.values():
            if r.get("kinetic_energy_plateau_rel") is not None:
                r["kinetic_energy_plateau_over_single"] = r["kinetic_energy_plateau_rel"] / single
        metrics.write()
    return 0


if __name__ == "__main__":
    sys.exit(main())
