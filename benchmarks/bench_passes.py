"""Micro-benchmark of the hot loops on a jittered lattice: table build, pass 1, pass 2, per skin.

    python benchmarks/bench_passes.py [--n-side 40] [--skins 0.0 0.05 0.1] [--threads 1 2] [--repeats 9]

A cube of n_side^3 particles (spacing dx = 0.01 m, +-5 % jitter, sorted by cell),
Gaussian kernel at h/dx = 1.33, the four delta-SPH terms of the seed.  For each
Verlet skin (fraction of the support radius) and thread count it reports the
median time of the table build, of pass 1 and of pass 2, the pair evaluations per
second of each pass (pairs inside the support), and the candidates per pair that
the skin costs.  Also the cost of one scalar ``exp`` (why the Gaussian is tabulated), and, per
thread count, the plain reference gather of ``benchmarks/reference_gather.py`` on the same particles
(int64 CSR within the support, ``math.exp`` in the loop) with the solver's passes' speed as a ratio of
it: the yardstick every tuning is measured against, on whichever CPU runs it (its model is recorded).
The two passes and the reference's two run in alternation, ``--repeats`` rounds; each ratio is the
median of the rounds' ratios, so a drift of the machine's speed does not enter it.  Pass 2 also runs with
its parameters as an array (the form the passes took before ``RightHandSide.pass_params``): its speed
ratio and the vector gathers of both compiled forms are in the JSON.
"""
import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

import numba
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))  # reference_gather beside this script


@numba.njit(fastmath=True)
def _exp_loop(m):
    s = 0.0
    for k in range(m):
        s += math.exp(-k * 1e-9)
    return s


def pass2_gathers(fp):
    """Vector gather instructions in pass 2's machine code per form of the parameters (``inspect_asm`` of
    each compiled signature, the parfor kernel included): ``{"tuple": n, "array": n}``."""
    return {("tuple" if "Tuple" in str(sig) else "array"): asm.count("vgather") for sig, asm in fp.inspect_asm().items()}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n-side", type=int, default=40)
    ap.add_argument("--skins", type=float, nargs="+", default=[0.0, 0.05, 0.1])
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeats", type=int, default=9, help="rounds of the four passes in alternation")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "passes.json"))
    args = ap.parse_args(argv)

    from reference_gather import interleaved_times, jittered_cube, median_ratio, median_time, reference_calls, seed_pass2

    from solver.kernels import get_kernel
    from solver.neighbours import build_table
    from solver.rhs.gradient_pass import make_gradient_pass

    cs, rng = jittered_cube(args.n_side)
    x, n, V, v, rho, p, h, R = (cs[k] for k in ("x", "n", "V", "v", "rho", "p", "h", "R"))
    grad = rng.normal(size=(n, 3))
    k = get_kernel("gaussian")
    fp, par = seed_pass2(h, cs["c0"], cs["rho0"])
    par_array = np.array(par)
    gp = make_gradient_pass(k.grad_factor)
    drho, acc = np.zeros(n), np.zeros((n, 3))
    npairs, fb, g2 = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int8), np.zeros((n, 3))
    from solver.io.run_record import compiled_code_target, cpu_model, cpu_vector_flags

    ref_pairs, ref_calls = reference_calls(cs, grad)
    reference = {}
    _exp_loop(10)
    t0 = time.perf_counter()
    _exp_loop(10**8)
    exp_ns = (time.perf_counter() - t0) / 1e8 * 1e9
    rows = []
    for nt in args.threads:
        numba.set_num_threads(nt)
        ref_t = {"pass1": [], "pass2": []}
        for skin in args.skins:
            reach = R * (1 + skin)
            first = build_table(x, x, reach, width_hint=400)  # sizes the next builds, as the solver's rebuilds
            # timed as the solver rebuilds: into the previous table's memory (no fresh index, no page faults)
            spare = build_table(x, x, reach, previous=first)
            tb = median_time(lambda: build_table(x, x, reach, previous=spare, recycle=True), args.repeats)
            tab = build_table(x, x, reach, previous=first)
            # the solver's passes and the reference gather in alternation (interleaved_times)
            t = interleaved_times({
                "pass1": lambda: gp(n, x, rho, V, *tab.arrays(), 1 / h, R * R, g2, fb),
                "pass2": lambda: fp(n, x, v, rho, p, V, grad, *tab.arrays(), 1 / h, R * R, par, drho, acc, npairs),
                # the parameters as an array, as the passes took them before RightHandSide.pass_params
                "pass2_parameter_array": lambda: fp(n, x, v, rho, p, V, grad, *tab.arrays(), 1 / h, R * R, par_array,
                                                    drho, acc, npairs),
                "reference_pass1": ref_calls["pass1"], "reference_pass2": ref_calls["pass2"]}, args.repeats)
            t1, t2 = statistics.median(t["pass1"]), statistics.median(t["pass2"])
            for name in ref_t:
                ref_t[name] += t["reference_" + name]
            P = int(npairs.sum())
            rows.append({"threads": nt, "skin": skin, "n": n, "pairs_per_particle": P / n,
                         "candidates_per_pair": tab.n_entries / P, "build_s": tb, "pass1_s": t1, "pass2_s": t2,
                         "pass1_Mpairs_s": P / t1 / 1e6, "pass2_Mpairs_s": P / t2 / 1e6,
                         "both_passes_Mpairs_s": 2 * P / (t1 + t2) / 1e6,
                         "table_bytes_per_particle": tab.nbytes() / n,
                         "reference_pass1_Mpairs_s": ref_pairs / statistics.median(t["reference_pass1"]) / 1e6,
                         "reference_pass2_Mpairs_s": ref_pairs / statistics.median(t["reference_pass2"]) / 1e6,
                         # pair rates' ratio per round (the two codes a second apart), median over rounds
                         "pass1_over_reference": median_ratio(t["reference_pass1"], t["pass1"]) * P / ref_pairs,
                         "pass2_over_reference": median_ratio(t["reference_pass2"], t["pass2"]) * P / ref_pairs,
                         "pass2_tuple_over_parameter_array": median_ratio(t["pass2_parameter_array"], t["pass2"]),
                         "rounds": args.repeats})
        reference[nt] = {f"{name}_Mpairs_s": ref_pairs / statistics.median(ts) / 1e6 for name, ts in ref_t.items()}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps({"command": "python benchmarks/bench_passes.py " + " ".join(argv or sys.argv[1:]),
                                          "cpu": cpu_model(), "cpu_flags": cpu_vector_flags(),
                                          "compiled_for": compiled_code_target(), "scalar_exp_ns": exp_ns,
                                          "pass2_vector_gathers": pass2_gathers(fp),
                                          "reference_gather": reference, "rows": rows}, indent=2))
    print(f"scalar exp: {exp_ns:.1f} ns;  n = {n}, pairs/particle = {rows[0]['pairs_per_particle']:.0f}")
    print("| threads | skin | candidates/pair | build [s] | pass 1 [Mpairs/s] | pass 2 [Mpairs/s] | both [Mpairs/s] | "
          "table B/particle | pass 1 / 2 over the reference gather |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['threads']} | {r['skin']:.2f} | {r['candidates_per_pair']:.2f} | {r['build_s']:.3f} | "
              f"{r['pass1_Mpairs_s']:.0f} | {r['pass2_Mpairs_s']:.0f} | {r['both_passes_Mpairs_s']:.0f} | "
              f"{r['table_bytes_per_particle']:.0f} | {r['pass1_over_reference']:.2f} / {r['pass2_over_reference']:.2f} |")
    for nt, ref in reference.items():
        print(f"reference gather, {nt} thread(s): pass 1 {ref['pass1_Mpairs_s']:.0f}, pass 2 {ref['pass2_Mpairs_s']:.0f} Mpairs/s")
    return 0



if __name__ == "__main__":
    sys.exit(main())
