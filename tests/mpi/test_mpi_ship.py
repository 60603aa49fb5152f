"""A ship scene on 2 ranks gives the serial state: the standard Wigley in the uniform stream (half domain,
symmetry plane, packed at rest, ramped inflow, outflow buffer, damping zone and lateral strip) at --scale 4."""
import json

import numpy as np

from mpi_testing import REPO
from test_mpi_cli import _assert_same_last_state, _diagnostics, _serial_and_two_ranks

CASE = REPO / "config" / "cases" / "wigley_fn0.316.yaml"


def test_ship_scene_on_two_ranks_is_the_serial_run(tmp_path):
    run = ["run", CASE, "--scale", "4", "--t-end", "0.3", "--threads", "1", "--quiet",
           "--set", "packing={iterations: 8}", "--set", "run.snapshot_interval=0.15"]
    serial, par, _ = _serial_and_two_ranks(tmp_path, run, timeout=400)
    r1, r2 = (json.loads((d / "run.json").read_text()) for d in (serial, par))
    assert r2["parallel"]["ranks"] == 2 and r2["steps"] == r1["steps"] > 10
    assert r2["packing"]["mismatch_after"] == r1["packing"]["mismatch_after"]
    assert (par / "bodies.h5").read_bytes() == (serial / "bodies.h5").read_bytes()
    _assert_same_last_state(serial, par)
    d1, d2 = _diagnostics(serial), _diagnostics(par)
    for col in ("n_fluid", "created", "deleted", "mass_in", "mass_out"):
        np.testing.assert_array_equal(d2[col], d1[col], err_msg=col)
    for col in ("force_hull_x", "force_hull_z", "reaction_hull_x", "kinetic_energy"):
        np.testing.assert_allclose(d2[col], d1[col], rtol=1e-9, atol=1e-14, err_msg=col)
