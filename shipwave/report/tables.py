"""Tables of a campaign: seed Table I / Table III beside ours, validation summary, error against run time.

Inputs are the products of the earlier stages: per run its ``run.json``
(particles, dx, status) and Snakemake ``benchmark:`` TSV (wall time ``s``),
and per comparison its ``metrics.json``.  Core-hours = wall time x threads (the
``--threads`` of the recorded command line) x MPI ranks / 3600.  A case that is configured but not run, or a seed case
that has no counterpart yet, gets a row that says "not run" -- never a value.
"""
import csv
import io
import json
from dataclasses import dataclass, field
from pathlib import Path

from .seed import seed_tables

NOT_RUN = "not run"


@dataclass
class RunEntry:
    case: str
    scale: str
    run_dir: Path
    benchmark: Path
    ranks: int

    @property
    def cores(self):
        """Cores used = numba threads (``--threads`` of the recorded command line) x MPI ranks; None if unknown."""
        rec = self.record()
        argv = (rec.get("provenance") or {}).get("argv") or []
        threads = rec.get("threads")
        if "--threads" in argv[:-1]:
            threads = argv[argv.index("--threads") + 1]
        ranks = rec.get("mpi_ranks") or self.ranks
        try:
            return int(threads) * int(ranks)
        except (TypeError, ValueError):
            return None

    def record(self):
        p = self.run_dir / "run.json" if self.run_dir.is_dir() else self.run_dir
        return json.loads(p.read_text())

    def wall_s(self):
        """Wall time [s] from the benchmark TSV (column ``s``), else from run.json.  A run continued from
        a checkpoint (``restarts`` in run.json: a job past its wall-time limit, retried) takes run.json's
        ``wall_time_s``, which adds up every attempt; the TSV holds only the last one."""
        rec = self.record()
        if rec.get("restarts"):
            return float(rec["wall_time_s"]), "run.json (all attempts)"
        if self.benchmark and Path(self.benchmark).is_file():
            rows = list(csv.DictReader(io.StringIO(Path(self.benchmark).read_text()), delimiter="\t"))
            if rows:
                return float(rows[-1]["s"]), "benchmark"
        return float(rec.get("wall_time_s")), "run.json"


@dataclass
class Campaign:
    runs: list = field(default_factory=list)  # RunEntry
    compares: list = field(default_factory=list)  # (case, scale, path)
    pending: list = field(default_factory=list)  # (case, reason)


def _fmt(v, digits=4):
    if v is None:
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def markdown(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(_fmt(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def write_csv(header, rows):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows([["" if c is None else c for c in r] for r in rows])
    return buf.getvalue()


def _runs_by_case(camp):
    out = {}
    for r in camp.runs:
        out.setdefault(r.case, []).append(r)
    return out


def table_seed(camp, key, ours):
    """Seed table ``key`` with our columns ``ours`` (name -> function(run record, RunEntry))."""
    seed = seed_tables()[key]
    runs = {k.lower(): v for k, v in _runs_by_case(camp).items()}  # campaign case "break1" is seed "Break1"
    pending = {c.lower(): r for c, r in camp.pending}
    header = ["case"] + [f"{c} [{seed['units'][c]}] (seed)" for c in seed["columns"]] + list(ours) + ["status"]
    rows = []
    for case, vals in seed["rows"].items():
        base = [case] + [vals[c] for c in seed["columns"]]
        if case.lower() in runs:
            for r in runs[case.lower()]:
                rec = r.record()
                rows.append(base + [fn(rec, r) for fn in ours.values()] + [f"scale {r.scale}: {rec.get('status')}"])
        else:
            reason = pending.get(case.lower())
            rows.append(base + [None] * len(ours) + [NOT_RUN if reason is None else f"{NOT_RUN}: {reason}"])
    return seed["title"], header, rows


def _jet_metrics(camp):
    """(case, scale) -> the ``jet`` comparison's metrics document (shipwave compare jet)."""
    return {(c.lower(), str(s)): d for c, s, _, d in _load_compares(camp) if d.get("kind") == "jet"}


def table_I(camp):
    """Seed Table I beside ours; H_pj from the run's ``jet`` comparison (None without one), N_part the
    largest fluid count over the snapshots there (else the run's final count)."""
    jets = _jet_metrics(camp)

    def jet(key):
        return lambda rec, run: (jets.get((run.case.lower(), str(run.scale))) or {}).get(key)

    def n_part(rec, run):
        n = jet("N_part_max")(rec, run)
        return (rec.get("n_particles", 0) if n is None else n) / 1e6

    return table_seed(camp, "table_I", {
        "H_pj (ours) [m]": jet("H_pj"),
        "N_part (ours) [10^6]": n_part,
        "H_pj/dx (ours)": jet("H_pj_over_dx"),
        "dx (ours) [m]": lambda rec, run: rec.get("scene", {}).get("dx"),
        "mass flux out/in (ours)": jet("mass_flux_out_over_in"),
    })


def _hull_dims(rec):
    """(L, T) of the run's first Wigley body, else (None, None)."""
    for b in (rec.get("scene_config") or {}).get("bodies", []):
        if "wigley" in b:
            return float(b["wigley"].get("length", 1.0)), float(b["wigley"].get("draft", 0.063))
    return None, None


def _primary_of(camp, kind):
    """(case, scale) -> (metric, value, unit) of the run's comparison of ``kind`` (its primary metric)."""
    out = {}
    for c, s, _, d in _load_compares(camp):
        if d.get("kind") == kind:
            row = next((r for r in d["summary"] if r["metric"] == d.get("primary")), None)
            if row is not None:
                out[(c.lower(), str(s))] = (row["metric"], row["value"], row["unit"])
    return out


def table_III(camp):
    """Seed Table III beside ours at the scale run: N_part, D/dx, dx/L, t_f sqrt(g/L), our error (the
    wave-pattern comparison's primary metric, the Kelvin-angle difference to the Michell field) and wall time."""
    import math

    pattern = _primary_of(camp, "wave-pattern")

    def d_over_dx(rec, run):
        L, T = _hull_dims(rec)
        return None if T is None else T / rec["scene"]["dx"]

    def dx_over_l(rec, run):
        L, _ = _hull_dims(rec)
        return None if L is None else rec["scene"]["dx"] / L

    def t_f(rec, run):
        L, _ = _hull_dims(rec)
        cfg = rec.get("scene_config") or {}
        g = math.sqrt(sum(x * x for x in cfg.get("physics", {}).get("gravity", [0, 0, -9.81])))
        return None if L is None else cfg.get("run", {}).get("t_end") * math.sqrt(g / L)

    def error(rec, run):
        m = pattern.get((run.case.lower(), str(run.scale)))
        return None if m is None else f"{m[0]} = {_fmt(m[1])} {m[2]}"

    return table_seed(camp, "table_III", {
        "N_part (ours) [10^6]": lambda rec, run: rec.get("n_particles", 0) / 1e6,
        "D/dx (ours)": d_over_dx,
        "dx/L (ours)": dx_over_l,
        "t_f sqrt(g/L) (ours)": t_f,
        "error (ours)": error,
        "wall time (ours) [s]": lambda rec, run: run.wall_s()[0],
    })


def _load_compares(camp):
    out = []
    for case, scale, path in camp.compares:
        doc = json.loads(Path(path).read_text())
        out.append((case, scale, Path(path), doc))
    return out


def validation_summary(camp):
    header = ["case", "scale", "comparison", "reference", "metric", "value", "unit", "target", "passed"]
    rows = []
    for case, scale, path, doc in _load_compares(camp):
        for r in doc["summary"]:
            rows.append([case, scale, f"{doc['kind']} ({path.parent.name})", doc.get("reference"), r["metric"],
                         r["value"], r["unit"], r["target"], r["passed"]])
    for case, reason in camp.pending:
        rows.append([case, None, NOT_RUN, reason, None, None, None, None, None])
    return header, rows


#: comparison names of the rows the surge-front convergence adds to the error-against-run-time table
FRONT_LIMIT, FRONT_GAP = "front (own limit)", "front limit vs Martin & Moyce"


def _front_convergences(camp):
    """Per case with a ``front`` comparison: ``(case, {scale: (doc, run)}, convergence)`` with the
    convergence of :func:`shipwave.analysis.dam_break.front_convergence` over the case's scales."""
    import numpy as np

    from shipwave.analysis.dam_break import Z_MAX, front_convergence

    runs = {(r.case, r.scale): r for r in camp.runs}
    by_case = {}
    for case, scale, _path, doc in _load_compares(camp):
        if doc.get("kind") == "front" and "front_t_s" in doc:
            by_case.setdefault(case, {})[scale] = (doc, runs.get((case, scale)))
    out = []
    for case, per in sorted(by_case.items()):
        docs = [d for d, _ in per.values()]
        a, z_max = docs[0]["column_width_m"], docs[0].get("z_max", Z_MAX)
        conv = front_convergence([(d["dx_m"], np.asarray(d["front_t_s"]), np.asarray(d["front_x_m"])) for d in docs],
                                 a, z_max=z_max)
        out.append((case, per, conv))
    return out


def front_convergence_table(camp):
    """The surge front against its own Richardson limit, per case and scale, and the limit's gap to the
    experiment (:func:`shipwave.analysis.dam_break.front_convergence`)."""
    header = ["case", "scale", "dx [m]", "particles", "core-hours", "front error vs own limit [column widths]",
              "observed order", "limit vs Martin & Moyce, RMS [column widths]", "note"]
    rows = []
    for case, per, conv in _front_convergences(camp):
        for scale, (doc, run) in sorted(per.items(), key=lambda kv: kv[1][0]["dx_m"]):
            ch = None
            if run is not None and run.cores is not None:
                ch = run.wall_s()[0] * run.cores / 3600.0
            rows.append([case, scale, doc["dx_m"], None if run is None else run.record().get("n_particles"), ch,
                         conv["errors"].get(float(doc["dx_m"])), conv["order"], conv["gap_rms_Z"], conv["note"]])
    return header, rows


def error_vs_runtime(camp):
    """Rows (case, scale, comparison, metric, error, dx, particles, wall s, cores, core-hours); a case with
    a surge-front comparison at three resolutions adds each run's error against the front's own
    Richardson limit and one row with that limit's gap to the experiment (no run time)."""
    runs = {(r.case, r.scale): r for r in camp.runs}
    header = ["case", "scale", "comparison", "metric", "error", "unit", "dx [m]", "particles", "wall time [s]",
              "wall time from", "cores", "core-hours"]
    rows = []
    for case, scale, path, doc in _load_compares(camp):
        prim = doc.get("primary")
        row = next((r for r in doc["summary"] if r["metric"] == prim), None)
        run = runs.get((case, scale))
        if row is None or run is None:
            continue
        rec = run.record()
        wall, src = run.wall_s()
        cores = run.cores
        rows.append([case, scale, path.parent.name, prim, row["value"], row["unit"], rec["scene"]["dx"],
                     rec.get("n_particles"), wall, src, cores, None if cores is None else wall * cores / 3600.0])
    for case, per, conv in _front_convergences(camp):
        if conv["order"] is None:
            continue
        for scale, (doc, run) in per.items():
            if run is None:
                continue
            wall, src = run.wall_s()
            cores = run.cores
            rows.append([case, scale, FRONT_LIMIT, "rms_Z_vs_limit", conv["errors"][float(doc["dx_m"])],
                         "column widths", doc["dx_m"], run.record().get("n_particles"), wall, src, cores,
                         None if cores is None else wall * cores / 3600.0])
        rows.append([case, None, FRONT_GAP, "rms_Z", conv["gap_rms_Z"], "column widths", None, None, None,
                     f"Richardson limit, order {conv['order']:.2f}", None, None])
    for case, reason in camp.pending:
        rows.append([case, None, None, None, None, None, None, None, None, NOT_RUN, None, None])
    return header, rows


def plot_error_vs_runtime(header, rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4.2))
    groups = {}
    limited = {r[0] for r in rows if r[2] == FRONT_LIMIT}  # these cases show the front against its limit
    for r in rows:
        if r[2] == FRONT_GAP and r[4] is not None:  # the limit's gap to the experiment: its own line
            ax.axhline(abs(r[4]), ls="--", lw=1, color="0.4")
            ax.annotate(f"{r[0]}: front limit vs Martin & Moyce", (0.01, abs(r[4])), xycoords=("axes fraction", "data"),
                        fontsize=7, va="bottom", color="0.3")
            continue
        if r[4] is None or r[11] is None:
            continue
        if r[0] in limited and r[3] == "rms_Z" and r[2] != FRONT_LIMIT:
            continue  # the raw front-vs-experiment rows of a case with a limit stay in the table only
        groups.setdefault((r[0], r[2], r[3], r[5]), []).append(r)
    for (case, comp, metric, unit), rs in sorted(groups.items()):
        rs.sort(key=lambda r: r[11])
        ax.loglog([r[11] for r in rs], [max(abs(r[4]), 1e-12) for r in rs], "o-", label=f"{case}: |{metric}| [{unit}]")
        for r in rs:
            ax.annotate(f"dx={r[6]:g}", (r[11], max(abs(r[4]), 1e-12)), fontsize=7)
    pending = sorted({r[0] for r in rows if r[9] == NOT_RUN})
    if pending:
        ax.text(0.01, 0.01, "not run: " + ", ".join(pending), transform=ax.transAxes, fontsize=7, va="bottom")
    ax.set_xlabel("run time [core-hours]")
    ax.set_ylabel("error (primary metric of each comparison)")
    ax.set_title("Error against run time across resolutions", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    if groups:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120, format="png")
    plt.close(fig)


def build_all(camp, out_dir):
    """Write every table (md + csv), the plot and ``tables.json``; returns the JSON document."""
    from solver.io import atomic_path, write_json_atomic, write_text_atomic

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    doc = {"tables": {}, "figures": {}}
    for name, fn in (("table_I", table_I), ("table_III", table_III)):
        title, header, rows = fn(camp)
        write_text_atomic(out_dir / f"{name}.md", f"**{title}**\n\n" + markdown(header, rows))
        doc["tables"][name] = {"title": title, "header": header, "rows": rows}
    for name, title, fn in (("validation_summary", "Validation summary", validation_summary),
                            ("error_vs_runtime", "Error against run time", error_vs_runtime),
                            ("front_convergence", "Dam-break surge front: convergence to its own limit",
                             front_convergence_table)):
        header, rows = fn(camp)
        write_text_atomic(out_dir / f"{name}.md", f"**{title}**\n\n" + markdown(header, rows))
        write_text_atomic(out_dir / f"{name}.csv", write_csv(header, rows))
        doc["tables"][name] = {"title": title, "header": header, "rows": rows}
    h, rows = doc["tables"]["error_vs_runtime"]["header"], doc["tables"]["error_vs_runtime"]["rows"]
    with atomic_path(out_dir / "error_vs_runtime.png") as tmp:
        plot_error_vs_runtime(h, rows, tmp)
    doc["figures"]["error_vs_runtime"] = str(out_dir / "error_vs_runtime.png")
    doc["comparisons"] = [{"case": c, "scale": s, "metrics": str(p),
                           "figures": [str(p.parent / f) for f in d.get("figures", [])]}
                          for c, s, p, d in _load_compares(camp)]
    doc["pending"] = [{"case": c, "reason": r} for c, r in camp.pending]
    write_json_atomic(out_dir / "tables.json", doc)
    return doc
