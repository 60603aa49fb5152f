"""Scaling model of the MPI slab decomposition, fed with the costs measured by bench_mpi_scaling.py.

    python benchmarks/mpi_scaling_model.py [benchmarks/results/mpi_scaling.json]

Per interior rank and RK4 step (4 stages, table rebuilt every step), with ``c = R + s`` the cell
(4.19 dx at h/dx = 1.33, skin 0.05 R), ``A`` the fluid particles per dx-thick layer across the flow,
slab width ``n_w = L_x / (P c)`` cells, halo factor ``k`` (1 narrow, 2 wide):

    halo particles received (= sent)   H = 2 k (c/dx) A          H / (N/P) = 2 k / n_w
    messages sent                      m = 4 stages x 2 sides x (1 wide | 2 narrow) + 10 at the rebuild
    bytes sent                         4 x (56 B wide | 80 B narrow) x H + 64 B x H at the rebuild
    time per step                      T = t_c (N/P)(1 + i) / (T_h e) + [wide] t_1 H_n / (T_h e)
                                           + 4 (gamma_s + [narrow] gamma_g) 2H + m alpha + bytes / beta

t_c: compute per particle-step on one thread (the 1x1 run); t_1: pass 1 + table build per particle
(the inner-halo rows the wide halo adds, H_n = H_w / 2); gamma: pack + exchange + unpack per halo
row and stage, measured on this machine (shared memory) after a barrier; i = 1/(2 n_w): the cuts are
whole cells, so a slab is off by up to half a cell at each end; T_h threads per rank with efficiency
e; alpha, beta: latency and bandwidth of a cluster network (assumed, see docs/performance.md).
Efficiency E = t_c (N/P) / (T_h e T_step).
"""
import json
import sys
from pathlib import Path

C_DX = 3 * 1.33 * 1.05  # (R + skin) / dx
ALPHA, BETA = 2e-6, 3e9  # s, B/s: QDR InfiniBand class (the seed's 2012 cluster era)


def costs(results):
    by = {r["config"]: r for r in results}
    s11, s12 = by["1x1"], by["1x2"]
    n, steps = s11["n_particles"], len(s11["step_s"])
    t_c = s11["step_median_s"] / n
    t_1 = (s11["pass1_s"] + s11["table_s"]) / steps / n
    e2 = s11["step_median_s"] / (2 * s12["step_median_s"])
    w, nw = by["2x1-wide"], by["2x1-narrow"]
    rows_w = w["halo_rows_received_rank0"] + w["halo_rows_sent_rank0"]
    rows_n = nw["halo_rows_received_rank0"] + nw["halo_rows_sent_rank0"]
    g_s = w["exchange_state_s"] / rows_w
    g_g = nw["exchange_gradient_s"] / rows_n
    return dict(t_c=t_c, t_1=t_1, e2=e2, gamma_state=g_s, gamma_grad=g_g, n=n)


def step_time(c, N, P, A, halo, threads=1, e=1.0, sides=2, alpha=0.0, beta=float("inf")):
    """Model step time [s] of one rank (``sides`` = neighbours: 2 interior, 1 at the ends)."""
    k = 2 if halo == "wide" else 1
    n_w = N / A / C_DX / P  # slab width in cells (N / A layers of dx)
    h_n = sides * C_DX * A
    H = k * h_n
    comp = c["t_c"] * N / P * (1 + 0.5 / n_w) / (threads * e)
    extra = c["t_1"] * h_n / (threads * e) if halo == "wide" else 0.0
    pack = 4 * (c["gamma_state"] + (c["gamma_grad"] if halo == "narrow" else 0.0)) * 2 * H
    m = 4 * sides * k_msgs(halo) + 5 * sides
    nbytes = 4 * (56 if halo == "wide" else 80) * H + 64 * H
    return comp + extra + pack + m * alpha + nbytes / beta, dict(n_w=n_w, H=H, halo_over_owned=H / (N / P),
                                                                  compute=comp, extra=extra, pack=pack,
                                                                  network=m * alpha + nbytes / beta, messages=m,
                                                                  bytes=nbytes)


def k_msgs(halo):
    return 1 if halo == "wide" else 2


def main(path):
    data = json.loads(Path(path).read_text())
    c = costs(data["results"])
    print("measured per-particle costs:", {k: f"{v:.3g}" for k, v in c.items()})
    by = {r["config"]: r for r in data["results"]}
    # the benchmark's column: 0.1 x 0.1 x 0.2 m at dx -> A = (0.1/dx)(0.2/dx) particles per layer
    dx = data["meta"]["dx"]
    A = round(0.1 / dx) * round(0.2 / dx)
    for halo in ("wide", "narrow"):
        t, d = step_time(c, c["n"], 2, A, halo, sides=1)
        meas = by[f"2x1-{halo}"]["step_median_s"]
        print(f"2 ranks x 1 thread, {halo}: model {t:.3f} s/step (E = {c['t_c'] * c['n'] / 2 / t:.2f}), measured "
              f"{meas:.3f} s (E = {by['1x1']['step_median_s'] / 2 / meas:.2f}); halo model {d['H']:.0f} rows, "
              f"measured {by[f'2x1-{halo}']['halo_rows_received_rank0']}")
    # Figure 3 of the seed: 8M particles; an assumed half-domain 3L long, 0.6L half-width, 0.25L deep
    N = 8e6
    L_dx = (N / (3 * 0.6 * 0.25)) ** (1 / 3)
    A = 0.6 * 0.25 * L_dx**2
    print(f"\nFigure 3 case: L = {L_dx:.0f} dx, A = {A:.0f} particles per layer, x extent {3 * L_dx / C_DX:.0f} cells")
    print("| ranks x threads | halo | slab [cells] | halo/owned | E_MPI (e = 0.6) | comm share | speed-up (e = 0.5 / 0.6 / 0.75) |")
    print("|---|---|---|---|---|---|---|")
    for P in (16, 32, 48, 62):
        for halo in ("wide", "narrow"):
            if halo == "wide" and N / A / C_DX / P < 3 or N / A / C_DX / P < 2:
                continue
            t, d = step_time(c, N, P, A, halo, threads=8, e=0.6, alpha=ALPHA, beta=BETA)
            e_mpi = c["t_c"] * N / P / (8 * 0.6) / t
            sp = []
            for e in (0.5, 0.6, 0.75):
                te, _ = step_time(c, N, P, A, halo, threads=8, e=e, alpha=ALPHA, beta=BETA)
                sp.append(c["t_c"] * N / te)
            print(f"| {P} x 8 | {halo} | {d['n_w']:.1f} | {d['halo_over_owned']:.2f} | {e_mpi:.2f} | "
                  f"{(d['pack'] + d['network']) / t:.1%} | {sp[0]:.0f} / {sp[1]:.0f} / {sp[2]:.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).parent / "results" / "mpi_scaling.json"))
