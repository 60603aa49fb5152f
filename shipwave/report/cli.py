"""``shipwave tables`` and ``shipwave report``: the campaign's tables and its HTML page.

    shipwave tables --out DIR --run CASE:SCALE:RUN_DIR:BENCHMARK_TSV:RANKS ...
                    --compare CASE:SCALE:METRICS_JSON ... [--pending CASE:REASON ...]
    shipwave report --tables DIR/tables.json --out DIR/report.html

Exit codes: 0 done, 2 bad input.
"""
import json
import sys
from pathlib import Path


def add_parsers(sub):
    t = sub.add_parser("tables", help="Table I / III beside the seed, validation summary, error against run time")
    t.add_argument("--out", required=True, help="output folder (markdown, CSV, tables.json, error_vs_runtime.png)")
    t.add_argument("--run", action="append", default=[], metavar="CASE:SCALE:RUN_DIR:BENCHMARK:RANKS",
                   help="one run: its folder, its Snakemake benchmark TSV and its MPI ranks (repeatable; "
                        "threads are read from the run record)")
    t.add_argument("--compare", action="append", default=[], metavar="CASE:SCALE:METRICS_JSON",
                   help="one comparison's metrics.json (repeatable)")
    t.add_argument("--pending", action="append", default=[], metavar="CASE:REASON",
                   help="a configured case without results: a 'not run' row (repeatable)")
    t.set_defaults(func=main_tables)
    r = sub.add_parser("report", help="one HTML page with the tables and every figure")
    r.add_argument("--tables", required=True, help="tables.json written by 'shipwave tables'")
    r.add_argument("--out", required=True, help="the HTML file, e.g. results/report/report.html")
    r.add_argument("--title", default="shipwave campaign report")
    r.set_defaults(func=main_report)


def _bad(cmd, msg):
    print(f"shipwave {cmd}: {msg}", file=sys.stderr)
    return 2


def main_tables(args) -> int:
    from .tables import Campaign, RunEntry, build_all

    camp = Campaign()
    for item in args.run:
        parts = item.split(":")
        if len(parts) != 5:
            return _bad("tables", f"--run {item}: expected CASE:SCALE:RUN_DIR:BENCHMARK_TSV:RANKS.")
        case, scale, run_dir, bench, ranks = parts
        if not (Path(run_dir) / "run.json").is_file():
            return _bad("tables", f"--run {item}: {Path(run_dir) / 'run.json'} not found. Fix: run the case first.")
        try:
            ranks = int(ranks)
        except ValueError:
            return _bad("tables", f"--run {item}: RANKS must be an integer (MPI ranks of the run).")
        camp.runs.append(RunEntry(case, scale, Path(run_dir), Path(bench) if bench else None, ranks))
    for item in args.compare:
        parts = item.split(":", 2)
        if len(parts) != 3 or not Path(parts[2]).is_file():
            return _bad("tables", f"--compare {item}: expected CASE:SCALE:METRICS_JSON with an existing file.")
        camp.compares.append(tuple(parts[:2]) + (Path(parts[2]),))
    for item in args.pending:
        case, _, reason = item.partition(":")
        camp.pending.append((case, reason or "not configured to run"))
    doc = build_all(camp, args.out)
    print(f"shipwave tables: {len(camp.runs)} runs, {len(camp.compares)} comparisons, {len(camp.pending)} not run "
          f"-> {Path(args.out)}/{{table_I,table_III,validation_summary,error_vs_runtime,front_convergence}}.md")
    return 0 if doc else 2


def main_report(args) -> int:
    from .html import write_report

    p = Path(args.tables)
    try:
        doc = json.loads(p.read_text())
    except (OSError, ValueError) as exc:
        return _bad("report", f"--tables {p}: cannot read it ({exc}). Fix: run 'shipwave tables' first.")
    out = write_report(doc, args.out, args.title)
    print(f"shipwave report: {out.resolve()}")
    return 0
