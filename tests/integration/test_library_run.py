"""``shipwave.run`` does what ``shipwave run`` does: the same files, the same final state bit for bit."""
import json
from pathlib import Path

import h5py
import numpy as np

import shipwave

CASE = Path(__file__).resolve().parents[2] / "config" / "cases" / "dam_break_quasi2d.yaml"


def test_library_run_equals_the_command_line(tmp_path, helpers):
    cli, lib = tmp_path / "cli", tmp_path / "lib"
    res = helpers.run_cli(["run", CASE, "--out", cli, "--scale", "2", "--t-end", "0.05", "--quiet",
                           "--set", "numerics.cfl=1.0", "--set", "physics.gravity=[0, 0, -9.81]"], cli)
    assert res.code == 0, res.stderr
    rec = shipwave.run(CASE, out=lib, scale=2, t_end=0.05, overrides={"numerics.cfl": 1.0,
                                                                     "physics.gravity": [0, 0, -9.81]})
    assert rec["status"] == "completed" and rec["steps"] == json.loads((cli / "run.json").read_text())["steps"]
    files = lambda d: sorted(p.relative_to(d).as_posix() for p in d.rglob("*") if p.is_file())  # noqa: E731
    assert files(lib) == files(cli)
    assert (lib / "diagnostics.csv").read_bytes() == (cli / "diagnostics.csv").read_bytes()
    last = sorted((cli / "snapshots").glob("*.h5"))[-1].name
    with h5py.File(cli / "snapshots" / last) as a, h5py.File(lib / "snapshots" / last) as b:
        for k in ("position", "velocity", "density", "id"):
            assert np.array_equal(a[k][()], b[k][()]), k
    assert json.loads((lib / "run.json").read_text())["scene_config"]["numerics"]["cfl"] == 1.0
