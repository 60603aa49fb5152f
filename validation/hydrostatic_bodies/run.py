"""Hydrostatic tanks with bodies (boundary-integral walls): a submerged box and a Wigley hull at its draft.

Usage (from the repository root):

    python validation/hydrostatic_bodies/run.py --out results/validation/hydrostatic_bodies [--scale S]
           [--only box|wigley|wigley_deep] [--set numerics.body_pressure_form=symmetric]

Runs ``config/cases/hydrostatic_box.yaml`` (to t sqrt(g/H) = 30),
``config/cases/hydrostatic_wigley.yaml`` (to t sqrt(g/H) = 90: it settles slowly) and
``hydrostatic_wigley_deep.yaml`` (to 30) with ``shipwave run`` unless their run
folders under --out are already complete, then measures (``shipwave.body_hydrostatics``): the vertical
force on the body against rho0 g V, the wall pressure of every wet element against rho0 g depth at every
snapshot, particles inside a body at every snapshot, the kinetic-energy plateau, each also over the run's
last 10 units of t sqrt(g/H) (the settled state).  Writes
``metrics.json`` and ``hydrostatic_bodies.png``.
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CASES = {
    # case: (scene file, still-water level [m], {body: submerged volume [m^3]})
    "box": ("hydrostatic_box.yaml", 0.3, {"box": 0.1**3}),
    # half domain (centre-plane mirror): the half hull displaces V/2
    "wigley": ("hydrostatic_wigley.yaml", 0.126, {"hull": 0.5 * 4.0 / 9.0 * 1.0 * 0.186 * 0.063}),
    # the same hull in a tank 4 T deep (no floor within reach of the keel), filled with gap 0
    "wigley_deep": ("hydrostatic_wigley_deep.yaml", 0.252, {"hull": 0.5 * 4.0 / 9.0 * 1.0 * 0.186 * 0.063}),
}
TARGET = 0.02  # acceptance of boundary-integral walls: pressure at the elements and vertical force within 2 %


def _complete(run_dir):
    p = run_dir / "run.json"
    return p.is_file() and json.loads(p.read_text()).get("status") == "completed"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default="results/validation/hydrostatic_bodies")
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--only", choices=sorted(CASES), action="append")
    ap.add_argument("--set", action="append", default=[], help="scene override passed to shipwave run")
    args = ap.parse_args(argv)
    from shipwave.body_hydrostatics import measure

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    metrics, series = {}, {}
    for case in args.only or sorted(CASES):
        scene, level, volumes = CASES[case]
        run_dir = out / case
        if not _complete(run_dir):
            cmd = [sys.executable, "-m", "shipwave.cli", "run", str(ROOT / "config" / "cases" / scene),
                   "--out", str(run_dir), "--scale", str(args.scale)]
            for s in args.set:
                cmd += ["--set", s]
            rc = subprocess.run(cmd).returncode
            if rc != 0:  # shipwave has printed the cause; the run's record keeps it
                print(f"run.py: the {case} run failed (exit {rc}); its cause is in {run_dir / 'run.json'}; "
                      "no metrics written for it", file=sys.stderr)
                return rc
        m, s = measure(run_dir, level, volumes)
        m["wall_time_s"] = json.loads((run_dir / "run.json").read_text())["wall_time_s"]
        m["targets"] = {"force_ratio_within": TARGET, "p_s_within": TARGET, "particles_inside": 0}
        metrics[case], series[case] = m, s
        body = next(iter(m["bodies"].values()))
        print(f"{case}: dx = {m['dx_m']} m, N = {m['n_particles']}, t sqrt(g/H) = {m['t_nondim_end']:.1f}: "
              f"F_z/(rho g V) final {_f(body['force_ratio_final'])}, mean after 5 {_f(body['force_ratio_mean_after_5'])} "
              f"(reaction force: final {_f(body.get('reaction_ratio_final'))}, mean {_f(body.get('reaction_ratio_mean_after_5'))}); "
              f"p_s error mean/p95 at the end {m['p_s_rel_error_mean_final']:.4f}/{m['p_s_rel_error_p95_final']:.4f}; "
              f"inside max {m['particles_inside_max']}; {_settled(m)}; "
              f"E_k plateau {m['kinetic_energy_plateau_rel']:.2e} of M g H/2; "
              f"wall {m['wall_time_s']:.0f} s")
    (out / "metrics.json").write_text(json.dumps(metrics, indent=2))
    _figure(series, out / "hydrostatic_bodies.png")
    print(f"metrics and figure in {out}")
    return 0


def _f(value):
    """A ratio for the console: four decimals, or '-' where there is none (a run shorter than the start-up
    transient, or one without the reaction column)."""
    return "-" if value is None else f"{value:.4f}"


def _settled(m):
    """The run's last window (shipwave.body_hydrostatics: the settled state) for the console."""
    w = m["settled"]
    text = [f"window {w['t_nondim'][0]:.0f}-{w['t_nondim'][1]:.0f}:"]
    for key, r in w["ratios"].items():
        text.append(f"{key.split('/')[1]} mean {r['mean']:.4f} [{r['min']:.4f}, {r['max']:.4f}], max dev {r['max_dev']:.4f},")
    if "p_s_rel_error" in w:
        e = w["p_s_rel_error"]
        text.append(f"p_s error mean {e['mean']:.4f} (worst snapshot {e['worst_snapshot_mean']:.4f}, p95 {e['p95_mean']:.4f})")
    return " ".join(text)


def _figure(series, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    for case, s in series.items():
        for k, v in s.items():
            if k.startswith("force_ratio_"):
                ax[0].plot(s["t_nondim"], v, label=f"{case}: {k[12:]}, pressure integral")
            elif k.startswith("reaction_ratio_"):
                ax[0].plot(s["t_nondim"], v, "--", label=f"{case}: {k[15:]}, reaction")
        ax[1].semilogy(s["t_nondim"], [max(e, 1e-12) for e in s["kinetic_energy"]], label=case)
    ax[0].axhspan(1 - TARGET, 1 + TARGET, color="0.9", label="target +-2 %")
    ax[0].set(xlabel=r"$t\sqrt{g/H}$", ylabel=r"$F_z/(\rho_0 g V)$", ylim=(0.8, 1.2))
    ax[1].set(xlabel=r"$t\sqrt{g/H}$", ylabel="kinetic energy [J]")
    for a in ax:
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    sys.exit(main())
