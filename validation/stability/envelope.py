"""The shared preamble of the validation scripts that write a metrics document row by row
(validation/stability/*.py, validation/multi_resolution/tank.py and standing_wave.py).

Every script takes ``--out DIR`` (its results folder; ``DIR/metrics.json`` is always written), ``--json
FILE`` (also write the metrics there: the committed copy next to the script) and ``--only NAME ...`` (rerun
only these rows; the other rows of an earlier ``--json`` file are kept, so a committed file can be brought
up to date row by row; ``--only`` with no name reruns none, for a script that derives values from its rows
to recompute them; a name the script does not define is refused). The metrics document records the scene,
the exact command, the CPU model and numba's thread count, then one entry per row under ``rows``, and is
rewritten atomically after every row, so a run stopped part-way leaves the rows it finished.

A script uses it as::

    HERE = Path(__file__).resolve().parent
    sys.path.insert(0, str(HERE))
    from envelope import Metrics, parse_args

    args = parse_args(__doc__, "results/validation/stability/NAME", argv)
    metrics = Metrics(args, __file__, scene="config/cases/...", names=CASES, t_end=...)
    for name, case in metrics.selected(CASES):
        metrics.add(name, run_case(case))

A row that must not hang the script runs in a child process with a wall-clock limit
(:func:`run_isolated`; the child is the script itself with ``--child NAME``, which computes that row and
writes it with :func:`write_row`).

(the scripts are run as files, ``python validation/stability/NAME.py``, and the CI tests load them with
``importlib``: neither makes validation/ a package, hence the path entry).
"""
from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

__all__ = ["ROOT", "parse_args", "Metrics", "run_isolated", "write_row"]


def parse_args(doc: str, default_out: str, argv=None, extra=None) -> argparse.Namespace:
    """``--out``, ``--json``, ``--only`` (and what ``extra(parser)`` adds) parsed from ``argv``.

    ``doc``: the script's docstring, whose first paragraph is the description."""
    ap = argparse.ArgumentParser(description=(doc or "").split("\n\n")[0])
    ap.add_argument("--out", default=default_out, help=f"results folder (default {default_out})")
    ap.add_argument("--json", default=None, help="also write the metrics here (the committed copy)")
    ap.add_argument("--only", nargs="*", default=None,
                    help="run only these rows (names as in the script's CASES; no name: no row)")
    ap.add_argument("--child", default=None, help=argparse.SUPPRESS)  # run_isolated: compute this row only
    if extra is not None:
        extra(ap)
    args = ap.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    return args


class Metrics:
    """The metrics document of one script (module docstring); ``add`` writes it after each row.

    ``names``: the row names the script defines today (an iterable); rows of an earlier ``--json`` file
    under other names (renamed or removed rows) are dropped, the others kept until rerun.  ``header``:
    further top-level entries (t_end, scale, ...)."""

    def __init__(self, args: argparse.Namespace, script: str, scene: str, names, **header) -> None:
        import numba

        from solver.io.run_record import cpu_model

        self.out = Path(args.out)
        self.out.mkdir(parents=True, exist_ok=True)
        self.paths = [self.out / "metrics.json"] + ([Path(args.json)] if args.json else [])
        self.only = args.only
        rel = Path(script).resolve()
        rel = rel.relative_to(ROOT) if rel.is_relative_to(ROOT) else rel
        self.doc = {"scene": scene, "command": " ".join(["python", str(rel), *map(shlex.quote, args.argv)]),
                    "cpu": cpu_model(), "threads": numba.get_num_threads(), **header, "rows": {}}
        names = list(names)
        unknown = [k for k in self.only or () if k not in names]
        if unknown:
            raise SystemExit(f"{rel}: --only {unknown}: no such rows; the rows: {names}")
        if args.json and Path(args.json).exists():  # keep rows of an earlier run not rerun now (--only)
            old = json.loads(Path(args.json).read_text()).get("rows", {})
            self.doc["rows"] = {k: old[k] for k in names if k in old}

    def selected(self, cases: dict):
        """The (name, case) pairs of ``cases`` that ``--only`` selects (all without it)."""
        return [(k, v) for k, v in cases.items() if self.only is None or k in self.only]

    def add(self, name: str, row: dict, line: str = None) -> dict:
        """Record one row, print ``line`` (default: the row without its error text beyond 200 characters)
        and write the document."""
        self.doc["rows"][name] = row
        err = row.get("error") or ""
        print(line or f"{name} {({k: v for k, v in row.items() if k != 'error'})} {err[:200]}", flush=True)
        self.write()
        return row

    def write(self) -> None:
        from solver.io import write_json_atomic

        for p in self.paths:
            write_json_atomic(p, self.doc)


ROW_FILE = "row.json"


def write_row(out, row: dict) -> None:
    """The child's side of :func:`run_isolated`: write ``row`` as ``out/row.json``."""
    from solver.io import write_json_atomic

    Path(out).mkdir(parents=True, exist_ok=True)
    write_json_atomic(Path(out) / ROW_FILE, row)


def run_isolated(script, name: str, out, timeout_s: float) -> dict:
    """Row ``name`` of ``script`` computed by a child process (``python SCRIPT --out OUT --child NAME``)
    that is killed after ``timeout_s`` wall-clock seconds: the row it wrote, or a row with status
    ``timed out`` (or ``crashed``, with the end of its stderr) -- a hang becomes a recorded outcome."""
    import subprocess
    import time

    out = Path(out)
    (out / ROW_FILE).unlink(missing_ok=True)
    cmd = [sys.executable, str(script), "--out", str(out), "--child", name]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        return {"status": "timed out", "error": f"no result within the wall-clock limit of {timeout_s:g} s "
                "(the child process was killed)", "wall_time_s": time.perf_counter() - t0}
    if proc.returncode != 0 or not (out / ROW_FILE).exists():
        return {"status": "crashed", "exit_code": proc.returncode, "error": proc.stderr.strip()[-2000:],
                "wall_time_s": time.perf_counter() - t0}
    return json.loads((out / ROW_FILE).read_text())
