"""Every scene file shipped under config/cases/ passes the scene schema (a case file broken by a later
schema change must fail here, not at the start of a long validation run)."""
from pathlib import Path

import pytest

from shipwave.config import load_scene

CASES = sorted((Path(__file__).resolve().parents[3] / "config" / "cases").glob("*.yaml"))


def test_there_are_case_files():
    assert len(CASES) >= 5


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_case_file_loads(path):
    cfg = load_scene(path)
    assert cfg.name and cfg.numerics.dx > 0 and cfg.run.t_end > 0
