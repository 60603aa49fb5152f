"""Benchmark: a ~100k-particle 3D dam break at h/dx = 1.33 (about 250 neighbours), 1 and 2 threads.

    python benchmarks/bench_dam_break_3d.py [--dx 0.0027] [--steps 20] [--repeats 3] [--threads 1 2]
                                            [--out benchmarks/results/dam_break_3d.json]

For each thread count: one warm-up run (JIT compilation excluded), then
``--repeats`` timed runs of ``--steps`` RK4 steps from the initial state.  Reported
(medians over the repeats):

* pair evaluations per second of the fused right-hand side: (i, j) visits inside the
  support, pass 1 and pass 2 each counted, divided by the time spent in the two passes;
* particle-RHS/s (particles x RHS evaluations / RHS time), particle-steps/s;
* share of the step spent in neighbour search (cell sort + table build + ghost selection), with the
  table rebuilt every step as in a developed dam break (``--reuse-table`` measures reuse instead);
* memory per particle (particle arrays, neighbour table, integrator buffers; also peak RSS);
* simulated-time throughput: particles x (simulated time / (h/c0)) per wall second;
* CPU steal time seen during the runs (/proc/stat), since this machine is shared;
* in the same process, the reference gather of ``benchmarks/reference_gather.py`` (the two passes in the
  plainest numba form) on the pass benchmark's jittered cube of 48^3 particles (223 neighbours), timed in
  every round right after shipwave's runs at the same thread count, and the full right-hand side's pair
  rate over the reference's rate for both passes (the median of the rounds' ratios);
* the CPU model, its vector flags and the instruction set the code was compiled for (``NUMBA_CPU_NAME``).
Prints a markdown table and writes the JSON.
"""
import argparse
import json
import os
import platform
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))  # reference_gather beside this script
SCENE = ROOT / "config" / "cases" / "dam_break_3d.yaml"


def cpu_times():
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:]]
    return sum(v), v[7] if len(v) > 7 else 0  # total jiffies, steal jiffies


def one_run(dx, steps, skin=None, rebuild_every_step=True):
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene
    from solver import Simulation

    over = {"numerics.dx": dx, "run.t_end": 10.0}
    if skin is not None:
        over["numerics.neighbour_skin"] = skin
    cfg = load_scene(SCENE, overrides=over)
    scene = build_scene(cfg)
    sim = Simulation(scene, t_end=10.0, progress_interval_s=0)
    # A dam break starts at rest, so the first steps would hardly rebuild the table; in the developed
    # flow the fastest particles move ~0.14 h per step (CFL 1.5, Mach 0.1), more than half the skin,
    # so the table is rebuilt (and the particles re-sorted) every step: measure that.
    sim.rebuild_every_step = rebuild_every_step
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
    ap.add_argument("--reuse-table", action="store_true", help="rebuild only when a particle moved > skin/2")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "dam_break_3d.json"))
    ap.add_argument("--rounds", type=int, default=1,
                    help="alternate shipwave's, the reference gather's and PySPH's runs this many times "
                         "(each ratio is the median of the rounds')")
    ap.add_argument("--with-pysph", action="store_true",
                    help="also run PySPH's dam_break_3d in this run (needs benchmarks/.venv-pysph: "
                         "bash benchmarks/pysph/setup_venv.sh) and report both side by side")
    args = ap.parse_args(argv)
    import numba

    from reference_gather import jittered_cube, median_time, reference_calls

    from solver.io.run_record import compiled_code_target, cpu_model, cpu_vector_flags

    ref_pairs, ref_calls = reference_calls(jittered_cube(48)[0])
    runs = {nt: [] for nt in args.threads}
    ref_rounds = {nt: [] for nt in args.threads}
    pysph_rounds = []
    for rnd in range(args.rounds):
        # each round: shipwave's repeats and the reference gather's per thread count, then PySPH's, so
        # that a per-round ratio compares runs seconds or minutes apart rather than the two ends of a
        # long benchmark (the machine's speed drifts)
        for nt in args.threads:
            numba.set_num_threads(nt)
            if rnd == 0:
                one_run(args.dx, 2, args.skin)  # warm-up: compilation and first-touch allocation
            runs[nt].append([one_run(args.dx, args.steps, args.skin, not args.reuse_table)
                             for _ in range(args.repeats)])
            ref_rounds[nt].append({f"{name}_Mpairs_s": ref_pairs / median_time(fn, args.repeats) / 1e6
                                   for name, fn in ref_calls.items()})
        if args.with_pysph:
            pysph_rounds.append(run_pysph(args.threads))
    results, reference = {}, {}
    for nt in args.threads:
        flat = [r for rr in runs[nt] for r in rr]
        med = {k: statistics.median(r[k] for r in flat) for k in flat[0] if isinstance(flat[0][k], (int, float))}
        med["timers_s"] = flat[0]["timers_s"]
        med["repeats"] = [{k: r[k] for k in ("step_s", "pairs_per_s", "steal_fraction")} for r in flat]
        # both passes of the reference in the same proportion as the right-hand side's: one of each
        both = [2.0 / (1.0 / ref["pass1_Mpairs_s"] + 1.0 / ref["pass2_Mpairs_s"]) for ref in ref_rounds[nt]]
        per_round = [statistics.median(r["pairs_per_s"] for r in rr) / 1e6 / b for rr, b in zip(runs[nt], both)]
        med["reference_gather_both_passes_Mpairs_s"] = statistics.median(both)
        med["over_reference_per_round"] = per_round
        med["over_reference"] = statistics.median(per_round)
        reference[str(nt)] = {k: statistics.median(ref[k] for ref in ref_rounds[nt]) for k in ref_rounds[nt][0]}
        if pysph_rounds:
            per_round = [statistics.median(r["pairs_per_s"] for r in rr) / ps[str(nt)]
                         for rr, ps in zip(runs[nt], pysph_rounds)]
            med["over_pysph_per_round"] = per_round
            med["over_pysph"] = statistics.median(per_round)
        results[str(nt)] = med
    out = {
        "benchmark": "3D dam break (config/cases/dam_break_3d.yaml), gaussian kernel, h/dx = 1.33, RK4",
        "command": "python " + " ".join([os.path.relpath(__file__, ROOT)] + (argv or sys.argv[1:])),
        "dx": args.dx,
        "skin_fraction": args.skin,
        "table_rebuilt_every_step": not args.reuse_table,
        "machine": {"cpus": os.cpu_count(), "processor": platform.processor(), "python": platform.python_version(),
                    "numba": numba.__version__},
        "cpu": cpu_model(),
        "cpu_flags": cpu_vector_flags(),
        "compiled_for": compiled_code_target(),
        "reference_gather": reference,
        "peak_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "threads": results,
    }
    if args.with_pysph:
        out["pysph"] = {nt: statistics.median(ps[nt] for ps in pysph_rounds) for nt in pysph_rounds[0]}
        out["pysph_rounds"] = pysph_rounds
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=2))
    print("| threads | particles | neighbours | Mpairs/s | particle-RHS/s | particle-steps/s | neighbour share | "
          "B/particle | sim-time throughput | steal | over the reference gather |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for nt, r in results.items():
        print(f"| {nt} | {r['n_particles']:.0f} | {r['neighbours_mean']:.0f} | {r['pairs_per_s'] / 1e6:.0f} | "
              f"{r['particle_rhs_per_s']:.3g} | {r['particle_steps_per_s']:.3g} | "
              f"{100 * r['neighbour_search_share']:.0f} % | {r['bytes_per_particle']:.0f} | "
              f"{r['simulated_time_throughput']:.3g} | {100 * r['steal_fraction']:.1f} % | {r['over_reference']:.2f} |")
    if "pysph" in out:
        print("\n| threads | shipwave Mpairs/s | PySPH Mpairs/s | ratio, median of rounds (per round) |\n|---|---|---|---|")
        for nt, r in results.items():
            ps = out["pysph"].get(nt)
            if ps:
                print(f"| {nt} | {r['pairs_per_s'] / 1e6:.1f} | {ps / 1e6:.1f} | {r['over_pysph']:.1f} "
                      f"({', '.join(f'{q:.1f}' for q in r['over_pysph_per_round'])}) |")
    return 0


def run_pysph(threads):
    """Run benchmarks/pysph/run_pysph_dam_break_3d.py in its own venv; pair evaluations/s per thread count."""
    import subprocess

    py = ROOT / "benchmarks" / ".venv-pysph" / "bin" / "python"
    if not py.exists():
        raise SystemExit("--with-pysph: benchmarks/.venv-pysph is missing; create it with "
                         "'bash benchmarks/pysph/setup_venv.sh' (about 7 minutes).")
    with tempfile.TemporaryDirectory() as tmp:  # not the standalone run's committed JSON
        res = Path(tmp) / "pysph_dam_break_3d.json"
        subprocess.run([str(py), str(ROOT / "benchmarks" / "pysph" / "run_pysph_dam_break_3d.py"), "--reps", "3",
                        "--threads", *map(str, threads), "--out", str(res)], check=True)
        data = json.loads(res.read_text())
    return {k: v for k, v in _pysph_rates(data).items()}


def _pysph_rates(data):
    out = {}
    for nt, r in data["results_by_threads"].items():
        out[str(nt)] = r["pair_evaluations_per_second"]  # median over repetitions
    return out


if __name__ == "__main__":
    sys.exit(main())
