"""Cost of the boundary-integral wall terms: the Wigley hydrostatic case with and without its hull's terms.

    python benchmarks/bench_walls.py [--scene config/cases/hydrostatic_wigley.yaml] [--steps 20] [--threads 2]

Builds the scene twice from the same particles: with the hull's elements (wall-aware pass 2, element
pressure pass, particle-element tables, safeguard) and with ``bodies=None`` (plain pass 2 over the same
particles; the hull's space is simply empty).  Reports the median RK4 step time of each, the share of
the step spent on the wall terms, the element-pressure pass time, and the particles and elements
involved.  Writes benchmarks/results/walls.json.
"""
import argparse
import json
import os
import statistics
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def step_times(scene, steps):
    from solver import Simulation

    sim = Simulation(scene, t_end=1e9, progress_interval_s=0)
    sim.advance()  # compile and first table
    for k in sim.rhs.timers:
        sim.rhs.timers[k] = 0.0
    ts = []
    for _ in range(steps):
        t0 = time.perf_counter()
        sim.advance()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), dict(sim.rhs.timers), sim


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default=str(ROOT / "config" / "cases" / "hydrostatic_wigley.yaml"))
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "walls.json"))
    args = ap.parse_args(argv)
    import numba

    if args.threads:
        numba.set_num_threads(args.threads)
    from dataclasses import replace

    from shipwave.config import load_scene
    from shipwave.scenes import build_scene

    scene = build_scene(load_scene(args.scene))
    t_walls, timers, sim = step_times(scene, args.steps)
    t_plain, timers_plain, _ = step_times(replace(scene, bodies=None), args.steps)
    near = int((sim.rhs.bodies.to_elements.count() > 0).sum())
    res = {
        "scene": Path(args.scene).name, "n_particles": int(scene.fluid.n), "n_elements": int(scene.bodies.n),
        "n_elements_with_images": int(sim.rhs.bodies.elements.n), "particles_near_body": near,
        "threads": numba.get_num_threads(), "steps": args.steps,
        "step_s_with_walls": t_walls, "step_s_without_walls": t_plain,
        "wall_share_of_step": (t_walls - t_plain) / t_walls,
        "element_pressure_pass_share_of_step": timers["wall_pressure"] / (args.steps * t_walls),
        "timers_with_walls_s": timers, "timers_without_walls_s": timers_plain,
        "load_average": os.getloadavg(),
    }
    print(json.dumps(res, indent=1))
    Path(args.out).write_text(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
