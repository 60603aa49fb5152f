"""The Break channel at inflow Froude numbers Fn_H = 1, 2 and 4 (stability envelope, the violent end).

    python validation/stability/break_channel.py --out results/validation/stability/break_channel \\
        --json validation/stability/break_channel_metrics.json

Scene ``config/cases/break1.yaml`` (seed section III, Table I; Break2 differs only in dx): the open channel
of inflow depth H = 1 m along the flared ruled side wall (L = 10 m, W = 18 m reconstruction), at
``--scale 8.3333333333`` (dx = 1/3 m, three layers in H, about 8e3 particles), one core.  The wall is
meshed for that scale by ``shipwave hull --ruled --ruled-length 10 --scene ... --scene-scale`` into the
results folder (once).  Each row sets the inflow speed U = Fn_H sqrt(g H) and the reference speed of c0
with it (c0 = 10 U; the case file's Fn_H = 2 is U = 6.264 m/s) and keeps the times in flow-throughs
T_f = 15 m / U (inlet to outlet): the ramp 0.42 T_f (the case file's 1 s at Fn_H = 2), the end 1.6 T_f
and the measuring window 1.2-1.6 T_f, so every row takes about the same number of steps (c0 dt / h is
fixed by the CFL number, and c0 / U by c0_factor).  The domain's top is raised to the inflow's energy
head H + U^2 / 2g plus 25 % where that is above the case file's 6 m (Fn_H = 4: 9 m head), so that the
run-up along the flare does not leave the domain.

Each row is ``shipwave run`` in a subprocess with a wall-clock limit: it ends completed, or with the
blow-up guard's cause and step (run.json), or is recorded as timed out -- nothing hangs.  Recorded from
diagnostics.csv: the mass flux out / in over the window (least-squares slopes of the cumulative masses
through the outlet and the inlet, as docs/validation.md's Break1 table), the largest density deviation,
the renormalisation's ill-conditioned fallbacks (``gradient_fallbacks``: largest per step, total over the
diagnostics rows, rows with any), the safeguard activations, the largest speed over U, the largest fluid
count; from the five snapshots the highest particle (the run-up along the flare, against the wall's top
edge at z = 3.54 m) and the particles above that edge at the end; the steps and the wall time.
"""
import json
import math
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from envelope import ROOT, Metrics, parse_args  # noqa: E402  (validation/ is not a package)

SCENE = ROOT / "config" / "cases" / "break1.yaml"
SCALE = 8.3333333333  # dx = 1/3 m: H / dx = 3 (the scale must keep H / dx an integer)
H = 1.0
G = 9.81
CHANNEL = 15.0  # m, inlet (x = 0) to outlet
RAMP_FT, END_FT, WINDOW_FT = 1.0 * 6.264 / CHANNEL, 1.6, (1.2, 1.6)  # in flow-throughs T_f = CHANNEL / U
Z_TOP = 6.0  # m, the case file's domain top
WALL_TOP = math.sqrt(2) / 2 * 5  # m, the ruled wall's top edge (t = 5 of S(t, u))
TIMEOUT_S = 900  # wall-clock limit of one row
CASES = {f"Fn_H = {fn:g}": {"fn": fn} for fn in (1.0, 2.0, 4.0)}


def hull_file(out: Path) -> Path:
    """The ruled wall meshed at 0.5 h of this scale (``shipwave hull --scene``), made once."""
    path = (out / "ruled_L10_s8.33.h5").resolve()
    if not path.exists():
        subprocess.run([sys.executable, "-m", "shipwave.cli", "hull", "--ruled", "--ruled-length", "10",
                        "--scene", str(SCENE), "--scene-scale", str(SCALE), "--out", str(path), "--quiet"],
                       check=True, cwd=ROOT)
    return path


def settings(fn: float, hull: Path) -> dict:
    """The scene overrides and times of the row at Froude number ``fn`` (module docstring)."""
    u = fn * math.sqrt(G * H)
    t_f = CHANNEL / u
    head = H + u * u / (2 * G)
    over = {"open_boundaries.inflow.velocity": u, "physics.u_max": u,
            "open_boundaries.inflow.ramp_time": RAMP_FT * t_f, "bodies.0.file": str(hull),
            "run.diagnostics_interval": round(t_f / 100, 6), "run.snapshot_interval": END_FT * t_f / 4}
    if 1.25 * head > Z_TOP:
        over["domain.max"] = [17.4, 18.0, round(1.25 * head, 3)]
    return {"U": u, "T_f": t_f, "t_end": END_FT * t_f, "window": [WINDOW_FT[0] * t_f, WINDOW_FT[1] * t_f],
            "energy_head_over_H": head / H, "over": over}


def run_case(fn: float, out: Path, hull: Path) -> dict:
    from solver.io import read_diagnostics
    from solver.io.snapshot import read_snapshot

    s = settings(fn, hull)
    shutil.rmtree(out, ignore_errors=True)  # no snapshot of an earlier run may count
    out.mkdir(parents=True)
    cmd = [sys.executable, "-m", "shipwave.cli", "run", str(SCENE), "--out", str(out), "--scale", str(SCALE),
           "--threads", "1", "--quiet", "--t-end", repr(s["t_end"])]
    for k, v in s["over"].items():
        cmd += ["--set", f"{k}={json.dumps(v)}"]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=TIMEOUT_S)
        code, stderr = proc.returncode, proc.stderr
    except subprocess.TimeoutExpired:
        code, stderr = None, f"timed out after {TIMEOUT_S} s"
    wall = time.perf_counter() - t0
    row = {"Fn_H": fn, "U": s["U"], "T_f": s["T_f"], "t_end": s["t_end"], "window": s["window"],
           "energy_head_over_H": s["energy_head_over_H"], "overrides": {k: v for k, v in s["over"].items()
                                                                       if k != "bodies.0.file"},
           "exit_code": code, "wall_time_s": wall}
    run_json = out / "run.json"
    if code is None or not run_json.exists():
        row.update(status="timed out" if code is None else "no run record", error=stderr.strip()[-2000:])
        return row
    rec = json.loads(run_json.read_text())
    d = read_diagnostics(out / "diagnostics.csv")
    fb = np.asarray(d["gradient_fallbacks"])
    row.update({"status": rec["status"], "error": rec["error"], "steps": rec["steps"],
                "time_reached": rec["time_reached"], "c0": rec["scene"]["c0"], "dx": rec["scene"]["dx"],
                "run_wall_time_s": rec["wall_time_s"],
                "max_density_deviation": float(np.max(d["max_density_deviation"])),
                "gradient_fallbacks_max": int(fb.max()), "gradient_fallbacks_total": int(fb.sum()),
                "diagnostics_rows_with_fallbacks": int((fb > 0).sum()), "diagnostics_rows": int(fb.size),
                "wall_corrections_end": int(d["wall_corrections"][-1]),
                "max_speed_over_U": float(np.max(d["max_speed"]) / s["U"]),
                "n_fluid_max": int(np.max(d["n_fluid"]))})
    tops = [(float(snap["time"]), float(snap["position"][:, 2].max()), int((snap["position"][:, 2] > WALL_TOP).sum()))
            for snap in map(read_snapshot, sorted((out / "snapshots").glob("*.h5")))]
    row.update(max_z_over_H=max(z for _, z, _ in tops) / H, max_z_by_snapshot=[[t, z] for t, z, _ in tops],
               particles_above_wall_top_end=tops[-1][2] if tops else None)
    w = (d["time"] >= s["window"][0]) & (d["time"] <= s["window"][1])
    if rec["status"] == "completed" and w.sum() >= 3:
        t = d["time"][w]
        q_in = float(np.polyfit(t, d["mass_in"][w], 1)[0])
        q_out = float(np.polyfit(t, d["mass_out"][w], 1)[0])
        row.update(mass_flux_in_t_s=q_in / 1e3, mass_flux_out_t_s=q_out / 1e3, mass_flux_out_over_in=q_out / q_in,
                   n_fluid_window=[int(d["n_fluid"][w][0]), int(d["n_fluid"][w][-1])])
    return row


def main(argv=None):
    args = parse_args(__doc__, "results/validation/stability/break_channel", argv)
    metrics = Metrics(args, __file__, "config/cases/break1.yaml", CASES, scale=SCALE, H=H,
                      ramp_flow_throughs=RAMP_FT, end_flow_throughs=END_FT, window_flow_throughs=WINDOW_FT)
    hull = hull_file(metrics.out)
    for name, case in metrics.selected(CASES):
        metrics.add(name, run_case(case["fn"], metrics.out / f"fn{case['fn']:g}", hull))
    return 0


if __name__ == "__main__":
    sys.exit(main())
