"""Shared helpers of the hostile-input tests (a uniquely named module, not a conftest)."""
from __future__ import annotations

import contextlib
import copy
import io
import json
import math
from pathlib import Path


REPO = Path(__file__).resolve().parents[3]
CASE = REPO / "config" / "cases" / "dam_break_quasi2d.yaml"

#: A valid scene using every optional section that a closed tank can have (bodies, probes, relaxation,
#: packing need not all be valid together: packing needs bodies, and is given here).
BASE = {
    "name": "tank",
    "description": "hostile-input base scene",
    "domain": {"min": [0.0, 0.0, 0.0], "max": [0.2, 0.1, 0.25]},
    "walls": [{"axis": "x", "side": "min"}, {"axis": "x", "side": "max"}, {"axis": "z", "side": "min"}],
    "fluid": [{"box": {"min": [0.0, 0.0, 0.0], "max": [0.2, 0.1, 0.2]}}],
    "bodies": [{"name": "cube", "box": {"min": [0.05, 0.03, 0.05], "max": [0.1, 0.07, 0.1]}, "element_size": 0.005}],
    "probes": [{"name": "g1", "quantity": "pressure", "position": [0.15, 0.05, 0.05]}],
    "physics": {"rho0": 1000.0, "gravity": [0.0, 0.0, -9.81], "c0": None, "c0_factor": 10.0, "u_max": 0.0},
    "numerics": {"dx": 0.01, "h_over_dx": 1.33, "kernel": "gaussian", "cfl": 1.5, "density_diffusion": "antuono",
                 "delta": 0.1, "alpha": 0.01, "neighbour_skin": 0.05, "density_bound": 0.2,
                 "body_pressure_form": "symmetric", "body_fill_gap": 0.5},
    "run": {"t_end": 1.0, "snapshot_interval": 0.05, "diagnostics_interval": 0.0, "progress_interval_s": 5.0},
    "relaxation": {"duration": 0.1, "damping_time": None},
}


def base_scene() -> dict:
    return copy.deepcopy(BASE)


def write_yaml(path: Path, data) -> Path:
    if isinstance(data, (bytes, bytearray)):
        path.write_bytes(data)
    elif isinstance(data, str):
        path.write_text(data, encoding="utf-8")
    else:
        path.write_text(to_yaml(data), encoding="utf-8")
    return path


def to_yaml(value, top=True) -> str:
    """Plain data as YAML (one top-level key per line, flow style below): 50x faster than yaml.safe_dump,
    which would dominate the hostile-scene tests.  Floats keep their repr (.nan, .inf, -.inf)."""
    if top and isinstance(value, dict):
        return "".join(f"{json.dumps(str(k))}: {to_yaml(v, False)}\n" for k, v in value.items())
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a JSON string is a YAML double-quoted scalar
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(to_yaml(v, False) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(str(k))}: {to_yaml(v, False)}" for k, v in value.items()) + "}"
    raise TypeError(type(value))


def get_path(d, path):
    for p in path:
        d = d[p]
    return d


def set_path(d, path, value):
    get_path(d, path[:-1])[path[-1]] = value


def one_paragraph(msg: str) -> bool:
    return bool(msg.strip()) and "\n" not in msg.strip() and "Traceback" not in msg and "Fix:" in msg


def run_main(argv):
    """``shipwave ARGV`` in-process: (exit code, stdout, stderr)."""
    from shipwave.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main([str(a) for a in argv])
        except SystemExit as exc:
            code = exc.code
    return code, out.getvalue(), err.getvalue()
