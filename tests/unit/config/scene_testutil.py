"""Shared helpers for the scene-file tests (imported by the test modules)."""
from __future__ import annotations

import copy
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[3]
CASES = REPO / "config" / "cases"

BASE = {
    "name": "tank",
    "domain": {"min": [0.0, 0.0, 0.0], "max": [0.2, 0.1, 0.25]},
    "walls": [{"axis": "x", "side": "min"}, {"axis": "x", "side": "max"},
              {"axis": "z", "side": "min"}],
    "fluid": [{"box": {"min": [0.0, 0.0, 0.0], "max": [0.2, 0.1, 0.2]}}],
    "numerics": {"dx": 0.01},
    "run": {"t_end": 1.0},
}


def base_scene() -> dict:
    return copy.deepcopy(BASE)


def write_scene(tmp_path: Path, data, name: str = "scene.yaml") -> Path:
    path = tmp_path / name
    if isinstance(data, (bytes, bytearray)):
        path.write_bytes(data)
    elif isinstance(data, str):
        path.write_text(data, encoding="utf-8")
    else:
        path.write_text(yaml.safe_dump(data, sort_keys=False, default_flow_style=None),
                        encoding="utf-8")
    return path
