"""Benchmark: a ~100k-particle 3D dam break at h/dx = 1.33 (about 250 neighbours), 1 and 2 threads.

    python benchmarks/bench_dam_break_3d.py [--dx 0.0027] [--steps 20] [--repeats 3] [--threads 1 2]
                                            [--out benchmarks/results/dam_break_3d.json]

For each thread count: one warm-up run (JIT compilation excluded), then
``--repeats`` timed runs of ``--steps`` RK4 steps from the initial state.  Reported
(medians over the repeats):

* pair evaluations per second of the fused right-hand side: (i, j) visits inside the
  support, pass 1 and pass 2 each counted, divided by the time spent in the two passes;
* particle-RHS/s (particles x RHS evaluations / RHS time), particle-steps/s;
* share of the step spent in neighbour search (cell sort + table build + ghost selection);
* memory per particle (particle arrays, neighbour table, integrator buffers; also peak RSS);
* simulated-time throughput: particles x (simulated time / (h/c0)) per wall second;
* CPU steal time seen during the runs (/proc/stat), since this machine is shared.
Prints a markdown table and writes the JSON.
"""
import argparse
import json
import os
import platform
import resource
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "config" / "cases" / "dam_break_3d.yaml"


def cpu_times():
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:]]
    return sum(v), v[7] if len(v) > 7 else 0  # total jiffies, steal jiffies


def one_run(dx, steps, skin=None):
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene
    from solver import Simulation

    over = {"numerics.dx": dx, "run.t_end": 10.0}
    if skin is not None:
        over["numerics.neighbour_skin"] = skin
    cfg = load_scene(SCENE, overrides=over)
    scene = build_scene(cfg)
    sim = Simulation(scene, t_end=10.0, progress_interval_s=0)
    tot0, st0 = cpu_times()
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.advance()
    wall = time.perf_counter() - t0
    tot1, st1 = cpu_times()
    rt = sim.rhs.timers
    n = sim.fluid.n
    rhs_time = rt["pass1"] + rt["pass2"]
    neigh = sim.timers["sort"] + rt["neighbours"]
    integ = sim.integrator
    integ_bytes = sum(getattr(integ, k).nbytes for k in ("acc", "drho", "sx", "sv", "sr", "x", "v", "r"))
    state_bytes = sum(a.nbytes for a in (sim.fluid.x, sim.fluid.v, sim.fluid.rho, sim.fluid.m, sim.fluid.id))
    h, c0 = scene.h, scene.eos.c0
    return {
        "n_particles": n,
        "n_ghost": sim.rhs.n_ghost,
        "neighbours_mean": sim.rhs.npairs.mean(),
        "steps": steps,
        "rebuilds": sim.rebuilds,
        "wall_s": wall,
        "step_s": wall / steps,
        "pair_evaluations": sim.rhs.pairs_evaluated,
        "pairs_per_s": sim.rhs.pairs_evaluated / rhs_time,
        "particle_rhs_per_s": n * steps * 4 / (rhs_time + rt["ghosts_and_eos"]),
        "particle_steps_per_s": n * steps / wall,
        "neighbour_search_share": neigh / wall,
        "pass_share": rhs_time / wall,
        "timers_s": {**rt, **sim.timers},
        "bytes_per_particle": (sim.rhs.memory_bytes() + integ_bytes + state_bytes) / n,
        "simulated_time_throughput": n * (sim.time / (h / c0)) / wall,
        "steal_fraction": (st1 - st0) / max(1, tot1 - tot0),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dx", type=float, default=0.0027, help="particle spacing [m] (0.0027 -> ~101k particles)")
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--skin", type=float, default=None, help="neighbour skin as a fraction of the support")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "dam_break_3d.json"))
    args = ap.parse_args(argv)
    import numba

    results = {}
    for nt in args.threads:
        numba.set_num_threads(nt)
        one_run(args.dx, 2, args.skin)  # warm-up: compilation and first-touch allocation
        runs = [one_run(args.dx, args.steps, args.skin) for _ in range(args.repeats)]
        med = {k: statistics.median(r[k] for r in runs) for k in runs[0] if isinstance(runs[0][k], (int, float))}
        med["timers_s"] = runs[0]["timers_s"]
        med["repeats"] = [{k: r[k] for k in ("step_s", "pairs_per_s", "steal_fraction")} for r in runs]
        results[str(nt)] = med
    out = {
        "benchmark": "3D dam break (config/cases/dam_break_3d.yaml), gaussian kernel, h/dx = 1.33, RK4",
        "command": "python " + " ".join([os.path.relpath(__file__, ROOT)] + (argv or sys.argv[1:])),
        "dx": args.dx,
        "skin_fraction": args.skin,
        "machine": {"cpus": os.cpu_count(), "processor": platform.processor(), "python": platform.python_version(),
                    "numba": numba.__version__},
        "peak_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "threads": results,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=2))
    print("| threads | particles | neighbours | Mpairs/s | particle-RHS/s | particle-steps/s | neighbour share | "
          "B/particle | sim-time throughput | steal |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for nt, r in results.items():
        print(f"| {nt} | {r['n_particles']:.0f} | {r['neighbours_mean']:.0f} | {r['pairs_per_s'] / 1e6:.0f} | "
              f"{r['particle_rhs_per_s']:.3g} | {r['particle_steps_per_s']:.3g} | "
              f"{100 * r['neighbour_search_share']:.0f} % | {r['bytes_per_particle']:.0f} | "
              f"{r['simulated_time_throughput']:.3g} | {100 * r['steal_fraction']:.1f} % |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
