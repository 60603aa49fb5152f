"""Break1/Break2 (seed §III) post-processing: plunging-jet height, transversal cut, elevation map, Table I.

Usage (from the repository root), after runs of config/cases/break1.yaml / break2.yaml, e.g.

    shipwave run config/cases/break1.yaml --scale 8 --out results/break/break1_s8
    python validation/open_channel/break_report.py --run break1=results/break/break1_s8 [--run ...] \\
        --out results/break/report

writes ``table1.csv`` and ``table1.md`` (the seed's Table I beside ours, with the scale run),
``balance.md`` (per run: outflow mode, fluid count at t = 0 and at the end, mass fluxes in and out
as least-squares slopes of the cumulative masses of diagnostics.csv for t > 4 s, the outlet depth,
and the mass flux through sections along the channel from the snapshots),
``metrics.json``, and per run ``<label>_cut.png`` (transversal cut at the section and time of the
largest overturning, like seed Fig. 6) and ``<label>_elevation.png`` (free-surface elevation
map at the last snapshot, t = 18 sqrt(H/g) for the full run time, like seed Fig. 7).

Plunging-jet height, as measured here (the seed does not define it; method_notes §11 item 6):
in transversal sections 2 dx thick every 2 dx along the wall, columns 1 dx wide in y; in each
column the particles sorted by z; an *air gap* is a vertical gap > 2 dx between consecutive
particles below which there is fluid (the cavity under an overturning jet); the jet is the
fluid above the gap, and H_pj is the largest vertical extent (top - bottom + dx) of such a jet
over all sections of a snapshot.  H_pj = 0 when no column has an air gap (jet not resolved).
The crest height max(z) - H along the wall is reported as well.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

SEED_TABLE_I = {"Break1": {"H_pj": 0.5, "N_part": 4e6, "H_pj_over_dx": 12.5, "dx": 0.04},
                "Break2": {"H_pj": 0.5, "N_part": 32e6, "H_pj_over_dx": 25.0, "dx": 0.02}}
H = 1.0
WALL_START = 5.0  #: m, x of the ruled wall's leading edge alpha(t) (seed §III)


def geometry(rec):
    """The channel of a run from its run.json: the wall from x = 5 m to the outlet (the case files put
    the outlet at the wall's end, x = 5 + L) and the channel width (the fluid block's y extent)."""
    cfg = rec.get("scene_config", {})
    x_out = float(cfg["open_boundaries"]["outflow"]["position"])
    width = float(cfg["fluid"][0]["box"]["max"][1])
    return {"wall": (WALL_START, x_out), "length": x_out - WALL_START, "x_out": x_out, "width": width}


def flux_sections(geo):
    """x of the flux sections [m]: upstream of the wall, four along it, and 0.5 m before the outlet."""
    w0, w1 = geo["wall"]
    return (2.5, *(w0 + (w1 - w0) * f for f in (0.125, 0.375, 0.625, 0.875)), w1 - 0.5)
T_BALANCE = 4.0  #: s; the mass balance is measured after the start-up (ramp 1 s, ~0.6 flow-through more)


def read_snapshots(run):
    import h5py

    out = []
    for f in sorted((Path(run) / "snapshots").glob("particles_*.h5")):
        with h5py.File(f, "r") as h:
            kind = h["kind"][:]
            out.append((float(h.attrs["time"]), h["position"][:][kind == 0]))
    return out


def jet_height(x, dx, geo):
    """(H_pj [m], x of its section [m]) of one snapshot, by the air-gap rule of the module docstring."""
    best, where = 0.0, None
    for xc in np.arange(*geo["wall"], 2 * dx):
        sec = x[np.abs(x[:, 0] - xc) < dx]
        if sec.shape[0] == 0:
            continue
        col = np.floor(sec[:, 1] / dx).astype(int)
        for c in np.unique(col):
            z = np.sort(sec[col == c, 2])
            if z.size < 3:
                continue
            gaps = np.nonzero(np.diff(z) > 2 * dx)[0]
            for g in gaps:
                jet = z[g + 1:]
                # the fluid above the lowest gap above the bed layer, up to the next gap
                upper = np.nonzero(np.diff(jet) > 2 * dx)[0]
                top = jet[upper[0]] if upper.size else jet[-1]
                ext = top - jet[0] + dx
                if ext > best:
                    best, where = ext, xc
    return best, where


def crest_height(x, geo):
    on = (x[:, 0] >= geo["wall"][0]) & (x[:, 0] <= geo["wall"][1])
    return float(x[on, 2].max() - H) if on.any() else 0.0


def mass_balance(run, t_from=T_BALANCE, t_to=np.inf):
    """Fluid count at the first row and at the last row up to t_to, and the mass fluxes in and out
    [kg/s]: least-squares slopes of the cumulative masses over the rows with t_from < t <= t_to."""
    import csv

    with open(Path(run) / "diagnostics.csv") as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    t = np.array([float(r["time"]) for r in rows])
    sel = (t > t_from) & (t <= t_to + 1e-9)
    last = int(np.nonzero(t <= t_to + 1e-9)[0][-1])
    m_in = np.array([float(r["mass_in"]) for r in rows])
    m_out = np.array([float(r["mass_out"]) for r in rows])
    f_in, f_out = np.polyfit(t[sel], m_in[sel], 1)[0], np.polyfit(t[sel], m_out[sel], 1)[0]
    return {"n_fluid_start": int(float(rows[0]["n_fluid"])), "n_fluid_end": int(float(rows[last]["n_fluid"])),
            "time_end": float(t[last]),
            "mass_flux_in_kg_s": float(f_in), "mass_flux_out_kg_s": float(f_out),
            "mass_flux_out_over_in": float(f_out / f_in), "balance_from_s": t_from,
            "balance_to_s": float(min(t_to, t[-1]))}


def outlet_depth(snaps, dx, x_out, t_from=T_BALANCE, t_to=np.inf):
    """Time-mean over the snapshots with t_from < t <= t_to of the mean, over the wet 1 dx columns in y
    of the strip [x_out - 3 dx, x_out), of the column's highest particle z + dx/2 [m]."""
    out = []
    for t, x in snaps:
        if t <= t_from or t > t_to + 1e-9:
            continue
        s = x[(x[:, 0] >= x_out - 3 * dx) & (x[:, 0] < x_out)]
        if s.shape[0] == 0:
            continue
        col = np.floor(s[:, 1] / dx).astype(int)
        out.append(np.mean([s[col == c, 2].max() + 0.5 * dx for c in np.unique(col)]))
    return float(np.mean(out)) if out else float("nan")


def section_fluxes(run, dx, sections, rho0=1000.0, t_from=T_BALANCE, t_to=np.inf, slab=1.0):
    """Time-mean over the snapshots with t_from < t <= t_to of the mass flux through x = const [kg/s]:
    sum over the fluid in a slab of rho0 dx^3 u_x / slab (the particle mass taken as rho0 dx^3,
    within 0.3 % of the lattice masses; snapshots do not store masses)."""
    import h5py

    acc, n = np.zeros(len(sections)), 0
    for f in sorted((Path(run) / "snapshots").glob("particles_*.h5")):
        with h5py.File(f, "r") as h:
            t = float(h.attrs["time"])
            if t <= t_from or t > t_to + 1e-9:
                continue
            k = h["kind"][:] == 0
            x, u = h["position"][:][k], h["velocity"][:][k, 0]
        for i, xc in enumerate(sections):
            sel = np.abs(x[:, 0] - xc) < 0.5 * slab
            acc[i] += rho0 * dx**3 * u[sel].sum() / slab
        n += 1
    return {f"{xc:g}": float(a / max(n, 1)) for xc, a in zip(sections, acc)}


def analyse(label, run, window=(T_BALANCE, np.inf)):
    rec = json.loads((Path(run) / "run.json").read_text())
    scene = rec["scene"]
    dx = scene["dx"]
    geo = geometry(rec)
    snaps = read_snapshots(run)
    rows = []
    for t, x in snaps:
        hpj, xs = jet_height(x, dx, geo)
        rows.append({"time": t, "H_pj": hpj, "x_section": xs, "crest": crest_height(x, geo),
                     "n_fluid": int(x.shape[0])})
    k = int(np.argmax([r["H_pj"] for r in rows])) if any(r["H_pj"] > 0 for r in rows) else \
        int(np.argmax([r["crest"] for r in rows]))
    n_max = max(r["n_fluid"] for r in rows)
    ob = rec.get("scene_config", {}).get("open_boundaries") or {}
    # runs made before outflow.mode existed had the hydrostatic buffer
    mode = (ob.get("outflow") or {}).get("mode") or "hydrostatic"
    return {
        "outflow_mode": mode, **mass_balance(run, *window),
        "outlet_depth_m": outlet_depth(snaps, dx, geo["x_out"], *window),
        "section_flux_kg_s": section_fluxes(run, dx, flux_sections(geo), 1000.0, *window), "geometry": geo,
        "label": label, "run": str(run), "status": rec.get("status"), "dx": dx, "scale": rec.get("scene_config", {})
        .get("provenance", {}).get("scale"), "wall_time_s": rec.get("wall_time_s"), "steps": rec.get("steps"),
        "t_end": rows[-1]["time"], "N_part_max": n_max, "H_pj": max(r["H_pj"] for r in rows),
        "H_pj_over_H": max(r["H_pj"] for r in rows) / H, "H_pj_over_dx": max(r["H_pj"] for r in rows) / dx,
        "crest_max_over_H": max(r["crest"] for r in rows) / H, "cut_snapshot": k, "series": rows,
    }, snaps


def plot_cut(label, res, snaps, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k = res["cut_snapshot"]
    t, x = snaps[k]
    dx = res["dx"]
    xs = res["series"][k]["x_section"]
    if xs is None:  # no overturning: the section of the highest crest
        geo = res["geometry"]
        on = (x[:, 0] >= geo["wall"][0]) & (x[:, 0] <= geo["wall"][1])
        xs = float(x[on][np.argmax(x[on, 2]), 0])
    sec = x[np.abs(x[:, 0] - xs) < dx]
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.scatter(sec[:, 1], sec[:, 2], s=6)
    L = res["geometry"]["length"]
    u = 1.0 - (xs - WALL_START) / L  # S(t, u) = u alpha(t) + (1 - u) beta(t) at this x
    tt = np.linspace(0.0, 5.0, 50)
    if 0.0 <= u <= 1.0:
        ax.plot((1 - u) * (tt / np.sqrt(2) + L / 4), u * tt + (1 - u) * tt / np.sqrt(2), "k-", lw=1, label="ruled wall")
    ax.set_aspect("equal"); ax.set_xlabel("y [m]"); ax.set_ylabel("z [m]"); ax.set_ylim(0, 3.5); ax.legend()
    ax.set_title(f"{label}: section x = {xs:.2f} m at t = {t:.2f} s (dx = {dx:g} m)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_elevation(label, res, snaps, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t, x = snaps[-1]
    dx = res["dx"]
    b = 2 * dx
    ix = np.floor((x[:, 0] - 0.0) / b).astype(int)
    iy = np.floor(x[:, 1] / b).astype(int)
    geo = res["geometry"]
    nx, ny = int(geo["x_out"] / b) + 1, int(geo["width"] / b) + 1
    eta = np.full((nx, ny), np.nan)
    ok = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
    np.fmax.at(eta, (ix[ok], iy[ok]), x[ok, 2] + 0.5 * dx - H)
    fig, ax = plt.subplots(figsize=(9, 4))
    im = ax.imshow(eta.T, origin="lower", extent=(0, nx * b, 0, ny * b), cmap="viridis", aspect="equal")
    fig.colorbar(im, ax=ax, label=r"$\eta - H$ [m] (top particle + dx/2)")
    ax.set_xlabel("x [m]"); ax.set_ylabel("y [m]")
    ax.set_title(f"{label}: free-surface elevation at t = {t:.2f} s = {t / np.sqrt(H / 9.81):.1f} sqrt(H/g)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def table_rows(results):
    rows = []
    for name, seed in SEED_TABLE_I.items():
        rows.append({"case": name, "source": "seed", "scale": 1.0, "dx": seed["dx"], "N_part": seed["N_part"],
                     "H_pj_over_H": seed["H_pj"], "H_pj_over_dx": seed["H_pj_over_dx"], "wall_time_s": None})
    for r in results:
        rows.append({"case": r["label"], "source": "shipwave", "scale": r["scale"], "dx": r["dx"],
                     "N_part": r["N_part_max"], "H_pj_over_H": r["H_pj_over_H"], "H_pj_over_dx": r["H_pj_over_dx"],
                     "wall_time_s": r["wall_time_s"]})
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--run", action="append", required=True, help="LABEL=RUN_FOLDER (repeatable)")
    ap.add_argument("--out", default="results/break/report")
    ap.add_argument("--window", nargs=2, type=float, default=(T_BALANCE, np.inf), metavar=("T0", "T1"),
                    help="time window of the mass balance, s (default: t > 4 s to the end)")
    args = ap.parse_args(argv)
    from solver.io import write_json_atomic, write_text_atomic

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    for spec in args.run:
        label, _, run = spec.partition("=")
        if not (Path(run) / "run.json").is_file():
            print(f"break_report: --run {spec}: {run}/run.json not found. Fix: give LABEL=FOLDER of a "
                  "`shipwave run` output folder.", file=sys.stderr)
            return 2
        res, snaps = analyse(label, run, tuple(args.window))
        plot_cut(label, res, snaps, out / f"{label}_cut.png")
        plot_elevation(label, res, snaps, out / f"{label}_elevation.png")
        results.append(res)
    rows = table_rows(results)
    cols = ["case", "source", "scale", "dx", "N_part", "H_pj_over_H", "H_pj_over_dx", "wall_time_s"]
    csv = ",".join(cols) + "\n" + "\n".join(",".join("" if r[c] is None else f"{r[c]:g}" if isinstance(r[c], float)
                                                   else str(r[c]) for c in cols) for r in rows) + "\n"
    md = "| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n" + "\n".join(
        "| " + " | ".join("" if r[c] is None else f"{r[c]:.4g}" if isinstance(r[c], float) else str(r[c])
                          for c in cols) + " |" for r in rows) + "\n"
    write_text_atomic(out / "table1.csv", csv)
    write_text_atomic(out / "table1.md", md)
    t0, t1 = args.window
    w = f"{t0:g} < t <= {t1:g} s" if np.isfinite(t1) else f"t > {t0:g} s"
    bal = [f"| run | outflow mode | fluid particles t = 0 -> t_end | mass flux in / out, {w} [t/s] | out / in "
           f"| outlet depth, {w} [m] |", "|---|---|---|---|---|---|"]
    for r in results:
        bal.append(f"| {r['label']} | {r['outflow_mode']} | {r['n_fluid_start']} -> {r['n_fluid_end']} "
                   f"(t_end = {r['time_end']:.2f} s) | "
                   f"{r['mass_flux_in_kg_s'] / 1e3:.1f} / {r['mass_flux_out_kg_s'] / 1e3:.1f} | "
                   f"{r['mass_flux_out_over_in']:.3f} | {r['outlet_depth_m']:.2f} |")
    bal += ["", f"Mass flux through sections x = const (1 m slabs), time mean over the snapshots with {w}: "
            "x [m] = flux [t/s]", ""]
    for r in results:
        g = r["geometry"]
        bal.append(f"* {r['label']} (wall L = {g['length']:g} m, width {g['width']:g} m): " + ", ".join(
            f"{xc} = {v / 1e3:.1f}" for xc, v in r["section_flux_kg_s"].items()))
    write_text_atomic(out / "balance.md", "\n".join(bal) + "\n")
    write_json_atomic(out / "metrics.json", results)
    print(md)
    print("\n".join(bal))
    return 0


if __name__ == "__main__":
    sys.exit(main())
