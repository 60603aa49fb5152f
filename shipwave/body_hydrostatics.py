r"""Still water around fixed bodies: measurements from a run folder (the acceptance of boundary-integral walls).

Reference state :math:`p=\rho_0g(z_w-z)` (:math:`z_w` the still-water level).
From ``diagnostics.csv``: the vertical pressure force on each body against
:math:`\rho_0gV` (V the submerged volume) over time, and the kinetic-energy
plateau.  The same figures in consecutive windows (a, b] of :data:`SETTLED_WINDOW` units of
:math:`t\sqrt{g/H}` that end at the end of the run (``windows``; the last one is ``settled``): the water
next to a surface-piercing hull settles slowly, so a long run is judged on its end.  From every snapshot: the wall pressure :math:`p_s` of each wet element
(recomputed from the stored particles with the run's own scene) against
:math:`\rho_0g(z_w-z_s)`, and the number of particles inside a body (winding
number > 0.5).  Per window also the time mean of each element's :math:`p_s` over the window's snapshots
against the same reference (``p_s_time_mean_rel_error``): the still-water pressure without the surface
waves still running in the tank, next to the instantaneous figures that include them.
"""
import glob
import json
import math
from pathlib import Path

import numpy as np

#: width of the windows [units of t sqrt(g/H)]; the run's last one is its settled state (the Wigley case's
#: force deficit decays by a factor of about 0.88 per window, docs/validation.md "Settling")
SETTLED_WINDOW = 10.0


def time_mean_error(fields, p_ref):
    """Signed relative error of the time-mean wall pressure of each element wet in every one of ``fields``
    (per snapshot ``(p_s, wet)``, arrays over the elements) against ``p_ref``: ``(wet, error)``."""
    wet = np.logical_and.reduce([f[1] for f in fields])
    p_mean = np.mean([f[0][wet] for f in fields], axis=0)
    return wet, (p_mean - p_ref[wet]) / p_ref[wet]


def _time_mean_stats(fields, p_ref):
    """Mean, p95 and max over the elements of :func:`time_mean_error`'s absolute error."""
    wet, err = time_mean_error(fields, p_ref)
    err = np.abs(err)
    return {"elements": int(wet.sum()), "mean": float(err.mean()), "p95": float(np.percentile(err, 95)),
            "max": float(err.max())}


def _windows(tnd, ratios, ek, snaps, fields, p_ref):
    """Statistics in the windows (b - SETTLED_WINDOW, b], b = tnd[-1], tnd[-1] - SETTLED_WINDOW, ... > 0.

    ``ratios``: {"<body>/<force|reaction>": F_z/(rho0 g V) per diagnostics row}; ``snaps``: the
    per-snapshot records of :func:`measure`, ``fields`` the element pressures of the same snapshots and
    ``p_ref`` the elements' hydrostatic pressure (see :func:`time_mean_error`).  One dict per window, earliest first."""
    out = []
    b = float(tnd[-1])
    while b > 0.0:
        a = b - SETTLED_WINDOW
        rows = (tnd > a) & (tnd <= b)
        inw = [k for k, s in enumerate(snaps) if a < s["t_nondim"] <= b]
        sn = [snaps[k] for k in inw]
        w = {"t_nondim": [a, b], "kinetic_energy_mean_J": float(ek[rows].mean()), "ratios": {},
             "n_snapshots": len(sn)}
        for key, f in ratios.items():
            f = f[rows]
            w["ratios"][key] = {"mean": float(f.mean()), "min": float(f.min()), "max": float(f.max()),
                                "std": float(f.std()), "max_dev": float(np.abs(f - 1).max())}
        if sn:
            w["p_s_rel_error"] = {"mean": float(np.mean([s["p_s_rel_error_mean"] for s in sn])),
                                  "worst_snapshot_mean": float(max(s["p_s_rel_error_mean"] for s in sn)),
                                  "p95_mean": float(np.mean([s["p_s_rel_error_p95"] for s in sn])),
                                  "worst_element": float(max(s["p_s_rel_error_max"] for s in sn))}
            w["p_s_time_mean_rel_error"] = _time_mean_stats([fields[k] for k in inw], p_ref)
        out.append(w)
        b = a
    return out[::-1]


def _scene(run_dir):
    import tempfile

    import yaml

    from shipwave.config import load_scene
    from shipwave.scenes import build_scene

    rec = json.loads((Path(run_dir) / "run.json").read_text())
    scene_dict = {k: v for k, v in rec["scene_config"].items() if k != "provenance"}
    with tempfile.TemporaryDirectory() as tmp:  # the effective scene (dx already scaled) as a file
        path = Path(tmp) / "scene.yaml"
        path.write_text(yaml.safe_dump(scene_dict))
        cfg = load_scene(path)
    return cfg, build_scene(cfg)


def snapshot_rhs(scene, snap):
    """The scene's right-hand side rebuilt on a snapshot state: ``(rhs, x, v, rho, m)``, the arrays in
    the snapshot's order (the masses looked up by particle id)."""
    x, v, rho = (np.ascontiguousarray(snap[k]) for k in ("position", "velocity", "density"))
    m = scene.fluid.m[np.searchsorted(scene.fluid.id, snap["id"])]  # initial ids are 0..n-1
    rhs = scene.build_rhs()
    rhs.rebuild(x, v, rho, m)
    return rhs, x, v, rho, m


def support_row(rhs, i, first_source=0):
    """Fluid row ``i``'s sources within the kernel support (numbers ``>= first_source``), after the
    right-hand side's last rebuild: ``(j, r_ij, F_ij)`` with grad_i W_ij = F_ij r_ij (slow, for the
    diagnostics of validation/hydrostatic_bodies/)."""
    js = rhs.table.row(i)
    js = js[js >= first_source]
    r = rhs.x[i] - rhs.x[js]
    r2 = (r * r).sum(axis=1)
    ok = (r2 < rhs.radius ** 2) & (r2 > 0.0)
    F = np.array([rhs.kernel.grad_factor(q, rhs.inv_h) for q in r2[ok]])
    return js[ok], r[ok], F


def element_pressures(scene, snap):
    """Wall pressures of the real elements for a snapshot state: (centroid z, p_s, shepard sum)."""
    rhs, x, v, rho, m = snapshot_rhs(scene, snap)
    rhs.refresh_wall_pressure(x, v, rho, m)
    bw = rhs.bodies
    real = bw.elements.body >= 0
    return bw.elements.centroid[real, 2], bw.p_s[real].copy(), bw.shepard[real].copy()


def measure(run_dir, still_level, volumes):
    """Metrics of a finished run. ``volumes``: {body: submerged volume [m^3]}."""
    from solver.io import read_snapshot
    from solver.io.diagnostics import read_diagnostics

    run_dir = Path(run_dir)
    cfg, scene = _scene(run_dir)
    g, rho0 = cfg.physics.g, cfg.physics.rho0
    depth = still_level - min(b.min[2] for b in cfg.fluid)
    d = read_diagnostics(run_dir / "diagnostics.csv")
    t = np.asarray(d["time"])
    tnd = t * math.sqrt(g / depth)
    out = {"case": cfg.name, "dx_m": cfg.numerics.dx, "n_particles": int(scene.fluid.n),
           "t_nondim_end": float(tnd[-1]), "bodies": {}}
    ek = np.asarray(d["kinetic_energy"])
    e_ref = float(scene.fluid.m.sum() * g * depth / 2)
    tail = tnd >= 0.8 * tnd[-1]
    out["kinetic_energy_plateau_J"] = float(ek[tail].mean())
    out["kinetic_energy_plateau_rel"] = float(ek[tail].mean() / e_ref)
    out["kinetic_energy_peak_J"] = float(ek.max())
    out["wall_corrections_final"] = int(d["wall_corrections"][-1])
    series = {"t_nondim": tnd.tolist(), "kinetic_energy": ek.tolist()}
    after = tnd >= 5.0  # after the start-up transient
    ratios = {}
    for name, vol in volumes.items():
        body = out["bodies"][name] = {"reference_force_N": rho0 * g * vol}
        # the pressure integral (force_) and, in runs since it exists, the reaction force (reaction_)
        for q in ("force", "reaction"):
            if f"{q}_{name}_z" not in d:
                continue
            fz = np.asarray(d[f"{q}_{name}_z"]) / (rho0 * g * vol)
            body.update({f"{q}_ratio_final": float(fz[-1]),
                         # None for a run shorter than the start-up transient
                         f"{q}_ratio_mean_after_5": float(fz[after].mean()) if after.any() else None,
                         f"{q}_ratio_max_dev_after_5": float(np.abs(fz[after] - 1).max()) if after.any() else None})
            series[f"{q}_ratio_{name}"] = fz.tolist()
            ratios[f"{name}/{q}"] = fz
    snaps, fields = [], []
    for path in sorted(glob.glob(str(run_dir / "snapshots" / "particles_*.h5"))):
        s = read_snapshot(path)
        z, ps, shep = element_pressures(scene, s)
        depth_s = still_level - z
        wet = (shep >= 0.1) & (depth_s > 2 * cfg.numerics.dx)  # below the free-surface layer
        p_ref = rho0 * g * depth_s
        err = np.abs(ps[wet] - p_ref[wet]) / p_ref[wet]
        inside = int((scene.bodies.winding_number(s["position"]) > 0.5).sum())
        fields.append((ps, wet))
        snaps.append({"t_nondim": float(s["time"] * math.sqrt(g / depth)), "wet_elements": int(wet.sum()),
                      "p_s_rel_error_max": float(err.max()), "p_s_rel_error_mean": float(err.mean()),
                      # where the worst element sits: its depth below the still-water level [dx]
                      "p_s_rel_error_max_depth_dx": float(depth_s[wet][np.argmax(err)] / cfg.numerics.dx),
                      "p_s_rel_error_p95": float(np.percentile(err, 95)), "particles_inside": inside})
    out["snapshots"] = snaps
    out["particles_inside_max"] = max(s["particles_inside"] for s in snaps)
    out["p_s_rel_error_p95_final"] = snaps[-1]["p_s_rel_error_p95"]
    out["p_s_rel_error_mean_final"] = snaps[-1]["p_s_rel_error_mean"]
    out["windows"] = _windows(tnd, ratios, ek, snaps, fields, p_ref)
    out["settled"] = out["windows"][-1]
    return out, series
