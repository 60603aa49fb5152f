"""Bodies thinner than the kernel support, and particles started inside a wall (stability envelope).

    python validation/stability/thin_and_inside.py --out results/validation/stability/thin_and_inside \\
        --json validation/stability/thin_and_inside_metrics.json

Scene ``config/cases/thin_plate_tank.yaml``: still water H = 0.2 m, dx = 0.02 m (H/dx = 10), quasi-2D
(4 layers in y between mirror walls), to t = 1 s (t sqrt(g/H) = 7).  Rows:

* thin plates (the kernel support 3h = 4 dx reaches through them): a vertical plate dx thick through the
  free surface; a horizontal submerged plate dx and dx/2 thick (the pressure differs across it);
* particles next to or inside a wall: the fill gap 0 (``numerics.body_fill_gap: 0``) next to the dx
  plate (its faces on lattice planes: the fill keeps the particles on them) and a 2.8 dx plate (faces
  0.1 dx from a lattice plane), which the scene check refuses for a body thinner than the support without
  ``packing:`` (the refusal is a row; the runs set the gap on the loaded configuration); gap 0.2 with
  plates whose faces lie 0.2 dx from the lattice (refused: run through the API) and 0.25 dx (the closest
  the check accepts); the dx, 2.8 dx and 4 dx plates with gap 0 and ``packing:``, which it accepts; the particles inside a submerged box body
  kept (the fill removes them; set through the Python API: what a hull mesh with a hole would give);
  a fluid block beyond a mirror wall (the schema refuses it; through the API the guard's initial check).

Each row ends completed or with the blow-up guard's cause; recorded: the largest density deviation, the
kinetic energy (peak, end) against M g H / 2, the largest speed over sqrt(gH), the particles ever inside
the body's box (checked after every step; at the start also with the faces included) and those that
crossed the plate's mid-plane (through it or round its edges), the safeguard activations, steps and
wall time.
"""
import math
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from envelope import ROOT, Metrics, parse_args  # noqa: E402  (validation/ is not a package)

SCENE = ROOT / "config" / "cases" / "thin_plate_tank.yaml"
H = 0.2
DX = 0.02
T_END = 1.0

CASES = {
    "still tank, no body (reference)": {"over": {"bodies": []}, "plane": None},
    "vertical plate 4 dx thick (= the support 3h) through the surface": {
        "over": {"bodies.0.box.min": [0.16, 0.0, 0.05], "bodies.0.box.max": [0.24, 0.08, 0.3]}, "plane": (0, 0.2)},
    "vertical plate dx thick through the surface": {"over": {}, "plane": (0, 0.2)},
    "horizontal submerged plate dx thick (z = 0.09-0.11 m)": {
        "over": {"bodies.0.box.min": [0.05, 0.0, 0.09], "bodies.0.box.max": [0.35, 0.08, 0.11]}, "plane": (2, 0.1)},
    "horizontal submerged plate dx/2 thick (z = 0.09-0.10 m)": {
        "over": {"bodies.0.box.min": [0.05, 0.0, 0.09], "bodies.0.box.max": [0.35, 0.08, 0.10]}, "plane": (2, 0.095)},
    # numerics.body_fill_gap: 0 next to a body thinner than the support: the scene check refuses it
    # (SCHEMA_CASES), so these runs set the gap on the loaded configuration
    "fill gap 0: vertical plate 2.8 dx thick, faces 0.1 dx from the lattice (Python API)": {
        "over": {"bodies.0.box.min": [0.172, 0.0, 0.05], "bodies.0.box.max": [0.228, 0.08, 0.3]},
        "plane": (0, 0.2), "fill_gap": 0.0},
    "fill gap 0: vertical plate dx thick, faces on lattice planes (Python API)": {
        "over": {}, "plane": (0, 0.2), "fill_gap": 0.0},
    # particles 0.2 dx from a thin plate's faces (the scene check refuses it: set on the loaded configuration)
    # and 0.25 dx (the closest it accepts), filled with gap 0.2
    "fill gap 0.2: vertical plate 2.6 dx thick, faces 0.2 dx from the lattice (Python API)": {
        "over": {"bodies.0.box.min": [0.174, 0.0, 0.05], "bodies.0.box.max": [0.226, 0.08, 0.3]},
        "plane": (0, 0.2), "fill_gap": 0.2},
    "fill gap 0.2: vertical plate 1.6 dx thick, faces 0.2 dx from the lattice (Python API)": {
        "over": {"bodies.0.box.min": [0.174, 0.0, 0.05], "bodies.0.box.max": [0.206, 0.08, 0.3]},
        "plane": (0, 0.19), "fill_gap": 0.2},
    "fill gap 0.2: vertical plate 2.5 dx thick, faces 0.25 dx from the lattice": {
        "over": {"numerics.body_fill_gap": 0.2, "bodies.0.box.min": [0.175, 0.0, 0.05],
                 "bodies.0.box.max": [0.225, 0.08, 0.3]}, "plane": (0, 0.2)},
    "fill gap 0.2: vertical plate 1.5 dx thick, faces 0.25 dx from the lattice": {
        "over": {"numerics.body_fill_gap": 0.2, "bodies.0.box.min": [0.175, 0.0, 0.05],
                 "bodies.0.box.max": [0.205, 0.08, 0.3]}, "plane": (0, 0.19)},
    "fill gap 0.2: horizontal submerged plate 1.5 dx thick (z = 0.095-0.125 m), faces 0.25 dx from the lattice": {
        "over": {"numerics.body_fill_gap": 0.2, "bodies.0.box.min": [0.05, 0.0, 0.095],
                 "bodies.0.box.max": [0.35, 0.08, 0.125]}, "plane": (2, 0.11)},
    # ... and with packing: (which the scene check accepts: it moves the particles before t = 0)
    "fill gap 0 and packing (60 iterations): vertical plate 2.8 dx thick": {
        "over": {"numerics.body_fill_gap": 0.0, "packing": {"iterations": 60},
                 "bodies.0.box.min": [0.172, 0.0, 0.05], "bodies.0.box.max": [0.228, 0.08, 0.3]}, "plane": (0, 0.2)},
    "fill gap 0 and packing (60 iterations): vertical plate dx thick": {
        "over": {"numerics.body_fill_gap": 0.0, "packing": {"iterations": 60}}, "plane": (0, 0.2)},
    "fill gap 0 and packing (60 iterations): vertical plate 4 dx thick (not thin; bottom face on a lattice plane)": {
        "over": {"numerics.body_fill_gap": 0.0, "packing": {"iterations": 60},
                 "bodies.0.box.min": [0.16, 0.0, 0.05], "bodies.0.box.max": [0.24, 0.08, 0.3]}, "plane": (0, 0.2)},
    "particles inside a submerged box body kept (Python API)": {
        "over": {"bodies.0.box.min": [0.12, 0.0, 0.06], "bodies.0.box.max": [0.28, 0.08, 0.14]}, "plane": None,
        "keep_inside": True},
    "fluid block shifted 0.75 dx in -x: its first plane 0.25 dx beyond the x min mirror wall (Python API)": {
        "over": {"bodies": []}, "plane": None, "shift": -0.75 * DX},
}
SCHEMA_CASES = {
    "fluid block beyond the x min mirror wall (scene file)": {"fluid.0.box.min": [-0.01, 0.0, 0.0]},
    "fill gap 0: vertical plate dx thick (scene file)": {"numerics.body_fill_gap": 0.0},
    "fill gap 0: vertical plate 2.8 dx thick (scene file)": {
        "numerics.body_fill_gap": 0.0, "bodies.0.box.min": [0.172, 0.0, 0.05], "bodies.0.box.max": [0.228, 0.08, 0.3]},
    "fill gap 0: vertical plate 4 dx thick (= the support 3h; scene file)": {
        "numerics.body_fill_gap": 0.0, "bodies.0.box.min": [0.16, 0.0, 0.05], "bodies.0.box.max": [0.24, 0.08, 0.3]},
    "fill gap 0 and packing: vertical plate dx thick (scene file)": {
        "numerics.body_fill_gap": 0.0, "packing": {"iterations": 60}},
    "fill gap 0.2: vertical plate 2.6 dx thick, faces 0.2 dx from the lattice (scene file)": {
        "numerics.body_fill_gap": 0.2, "bodies.0.box.min": [0.174, 0.0, 0.05], "bodies.0.box.max": [0.226, 0.08, 0.3]},
    "fill gap 0.2: vertical plate 2.5 dx thick, faces 0.25 dx from the lattice (scene file)": {
        "numerics.body_fill_gap": 0.2, "bodies.0.box.min": [0.175, 0.0, 0.05], "bodies.0.box.max": [0.225, 0.08, 0.3]},
}


def build(case):
    import dataclasses

    from shipwave.config import load_scene
    from shipwave.scenes import build_scene
    from solver import concatenate, hydrostatic_block

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cfg = load_scene(SCENE, overrides={"run.t_end": T_END, **case["over"]})
    if "fill_gap" in case:  # a gap the scene check refuses for this body (SCHEMA_CASES)
        cfg = dataclasses.replace(cfg, numerics=dataclasses.replace(cfg.numerics, body_fill_gap=case["fill_gap"]))
    scene = build_scene(cfg)
    packing = None
    if cfg.packing is not None:  # as shipwave run does before t = 0
        from shipwave.packing import pack_scene

        scene, packing = pack_scene(scene, cfg, True)
    if case.get("keep_inside"):  # the full lattice, also inside the body (the fill would remove those)
        b = cfg.fluid[0]
        scene.fluid = hydrostatic_block(np.array(b.min), np.array(b.max), cfg.numerics.dx, cfg.physics.rho0,
                                        scene.eos.c0, 9.81)
    if case.get("shift"):
        scene.fluid.x[:, 0] += case["shift"]
    return cfg, scene, packing


def run_case(case):
    from solver import Simulation

    cfg, scene, packing = build(case)
    inside0 = on_faces0 = None
    if scene.bodies is not None:
        inside0 = int((scene.bodies.winding_number(scene.fluid.x) > 0.5).sum())
        lo, hi, tol = np.array(cfg.bodies[0].param("min")), np.array(cfg.bodies[0].param("max")), 1e-9
        on_faces0 = int(np.all((scene.fluid.x >= lo - tol) & (scene.fluid.x <= hi + tol), axis=1).sum())
    sim = Simulation(scene, t_end=T_END, progress_interval_s=0, diagnostics_interval=0.01)
    side0 = None
    if case["plane"] is not None:
        a, c = case["plane"]
        side0 = dict(zip(scene.fluid.id.tolist(), (scene.fluid.x[:, a] > c).tolist()))
    entered = set()
    if cfg.bodies:  # every step: the particles inside the body's box (entered through or started in it)
        lo, hi = np.array(cfg.bodies[0].param("min")), np.array(cfg.bodies[0].param("max"))

        def inside_box(s):
            ins = np.all((s.fluid.x > lo) & (s.fluid.x < hi), axis=1)
            entered.update(s.fluid.id[ins].tolist())

        sim.add_callback(inside_box, 0.0)
    t0 = time.perf_counter()
    rec = sim.run()
    wall = time.perf_counter() - t0
    f = sim.fluid
    mass = float(f.m.sum())
    rows = sim.history
    ke = [r["kinetic_energy"] for r in rows]
    out = {
        "status": rec["status"], "error": rec["error"], "steps": rec["steps"], "t_reached": rec["time_reached"],
        "wall_time_s": wall, "particles": int(scene.fluid.n), "c0": scene.eos.c0,
        "max_density_deviation": max((r["max_density_deviation"] for r in rows), default=None),
        "kinetic_energy_peak_over_MgH2": max(ke) / (0.5 * mass * 9.81 * H) if ke else None,
        "kinetic_energy_end_over_MgH2": ke[-1] / (0.5 * mass * 9.81 * H) if ke else None,
        "max_speed_over_sqrt_gH": max((r["max_speed"] for r in rows), default=0.0) / math.sqrt(9.81 * H),
        "wall_corrections": rec["wall_corrections"],
        "particles_inside_body_at_start": inside0,
        "particles_in_closed_body_box_at_start": on_faces0,  # faces included: the fill's gap 0 keeps those
    }
    if packing is not None:
        out["packing_wall_corrections"] = packing["wall_corrections"]
        out["packing_max_shift_over_dx"] = packing["max_shift_over_dx"]
        out["packing_moves_into_body_undone"] = packing["moves_into_bodies_undone"]
    if side0 is not None:
        a, c = case["plane"]
        out["crossed_plate"] = int(sum(side0[i] != s for i, s in zip(f.id.tolist(), (f.x[:, a] > c).tolist())))
    if cfg.bodies:
        out["particles_ever_inside_body_box"] = len(entered)
    if scene.bodies is not None:
        out["particles_inside_body_at_end"] = int((scene.bodies.winding_number(f.x) > 0.5).sum())
    return out


def main(argv=None):
    from shipwave.config import SceneError, load_scene

    args = parse_args(__doc__, "results/validation/stability/thin_and_inside", argv)
    metrics = Metrics(args, __file__, "config/cases/thin_plate_tank.yaml", [*SCHEMA_CASES, *CASES], t_end=T_END)
    for name, over in metrics.selected(SCHEMA_CASES):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                load_scene(SCENE, overrides=over)
            row = {"status": "accepted by the schema"}
        except SceneError as exc:
            row = {"status": "refused by the scene check", "error": str(exc)}
        metrics.add(name, row)
    for name, case in metrics.selected(CASES):
        metrics.add(name, run_case(case))
    return 0


if __name__ == "__main__":
    sys.exit(main())
