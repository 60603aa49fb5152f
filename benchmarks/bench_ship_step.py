"""Cost of one step of a ship case, split into fluid passes, wall terms, buffers and search.

    python benchmarks/bench_ship_step.py [--scene config/cases/wigley_fn0.316.yaml] [--scale 2] [--steps 10] [--rounds 4] [--threads 2]

The ship scene (hull in the uniform stream: surface-element walls, symmetry plane and mirror walls, inflow and
outflow buffers, damping zone) is started impulsively at U (ramp_time 0) so that the buffers work from the
first step, stepped once (compilation, first tables), and timed in alternating rounds against the same
particles with ``bodies=None`` (the plain pass 2, the hull's space empty) for the cost of the wall terms
inside pass 2.  Categories of the median step, from the solver's own timers:

* search: the Verlet-table rebuilds and the sort by cell (``neighbours``, ``sort``);
* buffers: creation, conversion and deletion of buffer particles and the damping (``open_boundaries``);
* wall terms: the element-pressure pass (``wall_pressure``) plus pass 2 with walls minus pass 2 without;
* fluid passes: pass 1 and the plain part of pass 2, ghosts and the equation of state;
* rest: the integrator's vector work and the safeguards (the step minus the above).

Also particle-steps/s and the CPU model.  Writes benchmarks/results/ship_step.json.
"""
import argparse
import json
import os
import statistics
import time
from dataclasses import replace
from pathlib import Path

from solver.io.run_record import cpu_model, cpu_vector_flags

ROOT = Path(__file__).resolve().parents[1]



def _warm(scene):
    from solver import Simulation

    sim = Simulation(scene, t_end=1e9, progress_interval_s=0)
    sim.advance()  # compile, first tables
    for tm in (sim.rhs.timers, sim.timers):
        for k in tm:
            tm[k] = 0.0
    return sim


def timed_pair(scene_a, scene_b, steps, rounds):
    """Step two simulations in alternating rounds of ``steps`` (the machine's drift hits both alike):
    per simulation the median step time [s], the mean, the mean timers per step and the simulation."""
    sims = [_warm(scene_a), _warm(scene_b)]
    times = [[], []]
    for _ in range(rounds):
        for k, sim in enumerate(sims):
            for _ in range(steps):
                t0 = time.perf_counter()
                sim.advance()
                times[k].append(time.perf_counter() - t0)
    out = []
    for sim, ts in zip(sims, times):
        per = {k: v / len(ts) for k, v in {**sim.rhs.timers, **sim.timers}.items()}
        out.append((statistics.median(ts), sum(ts) / len(ts), per, sim))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", default=str(ROOT / "config" / "cases" / "wigley_fn0.316.yaml"))
    ap.add_argument("--scale", type=float, default=2.0)
    ap.add_argument("--steps", type=int, default=10, help="steps per round (default 10)")
    ap.add_argument("--rounds", type=int, default=4, help="alternating rounds with and without walls (default 4)")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "ship_step.json"))
    args = ap.parse_args(argv)
    import numba

    if args.threads:
        numba.set_num_threads(args.threads)
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene

    cfg = load_scene(args.scene, scale=args.scale, overrides={"open_boundaries.inflow.ramp_time": 0.0})
    scene = build_scene(cfg)
    (median, mean, per, sim), (median_plain, mean_plain, per_plain, _) = timed_pair(
        scene, replace(scene, bodies=None), args.steps, args.rounds)
    search = per.get("neighbours", 0.0) + per.get("sort", 0.0)
    buffers = per.get("open_boundaries", 0.0)
    walls = per.get("wall_pressure", 0.0) + max(per["pass2"] - per_plain["pass2"], 0.0)
    fluid = per.get("pass1", 0.0) + per["pass2"] - max(per["pass2"] - per_plain["pass2"], 0.0) + per.get(
        "ghosts_and_eos", 0.0)
    rest = mean - search - buffers - walls - fluid
    n = int(sim.fluid.n)
    res = {
        "scene": Path(args.scene).name, "scale": args.scale, "dx": scene.dx, "n_fluid": n,
        "n_elements": int(scene.bodies.n), "threads": numba.get_num_threads(), "steps": args.steps * args.rounds,
        "skin_over_support": cfg.numerics.neighbour_skin, "table_rebuilds_per_step": sim.rebuilds / max(sim.step, 1),
        "cpu_model": cpu_model(), "cpu_flags": cpu_vector_flags(), "load_average": os.getloadavg(),
        "step_s_median": median, "step_s_mean": mean, "step_s_mean_without_walls": mean_plain,
        "particle_steps_per_s": n / median,
        "split_s": {"fluid_passes": fluid, "wall_terms": walls, "buffers": buffers, "search": search, "rest": rest},
        "share_of_step": {k: v / mean for k, v in
                          {"fluid_passes": fluid, "wall_terms": walls, "buffers": buffers, "search": search,
                           "rest": rest}.items()},
        "timers_per_step_s": per, "timers_per_step_s_without_walls": per_plain,
    }
    print(json.dumps(res, indent=1))
    Path(args.out).write_text(json.dumps(res, indent=1) + "\n")


if __name__ == "__main__":
    main()
