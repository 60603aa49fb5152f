"""The ``open_boundaries.outflow.mode`` key: its default, the class it selects, and bad input."""
import subprocess
import sys

import pytest

from open_testing import CI_CASE, ROOT, write_ci_case
from shipwave.config import SceneError, load_scene
from shipwave.scenes import build_scene
from solver.open_boundaries import FreeOutflow, HydrostaticOutflow, OpenChannel, RampedStream



@pytest.mark.parametrize("damping, mode, expected", [
    ({"length": 0.08}, None, "hydrostatic"),  # the default, behind a damping zone
    ({"length": 0.0}, None, "hydrostatic"),   # and without one
    ({"length": 0.08}, "free", "free"),
    ({"length": 0.0}, "free", "free"),
    ({"length": 0.0}, "hydrostatic", "hydrostatic"),
])
def test_mode_default_and_choice(tmp_path, damping, mode, expected):
    def edit(d):
        d["open_boundaries"]["damping"] = damping
        if mode is not None:
            d["open_boundaries"]["outflow"]["mode"] = mode

    cfg = load_scene(write_ci_case(tmp_path, edit))
    assert cfg.open_boundaries.outflow_mode == expected
    assert cfg.to_dict()["open_boundaries"]["outflow"]["mode"] == expected
    scene = build_scene(cfg)
    assert scene.channel.outflow_mode == expected
    out = scene.open_state().outflow
    assert type(out) is {"free": FreeOutflow, "hydrostatic": HydrostaticOutflow}[expected]
    assert scene.summary()["open_channel"]["outflow_mode"] == expected


def test_break_cases_keep_the_hydrostatic_outflow():
    # the free outflow stagnated Break1's choked outlet after t = 6 s (docs/validation.md)
    for case in ("break1", "break2"):
        assert load_scene(ROOT / "config" / "cases" / f"{case}.yaml").open_boundaries.outflow_mode == "hydrostatic"


def test_override_on_the_command_line_form():
    cfg = load_scene(CI_CASE, overrides={"open_boundaries.outflow.mode": "free"})
    assert cfg.open_boundaries.outflow_mode == "free"


def test_unknown_mode_names_file_key_and_choices(tmp_path):
    p = write_ci_case(tmp_path, lambda d: d["open_boundaries"]["outflow"].__setitem__("mode", "extrapolate"))
    with pytest.raises(SceneError) as err:
        load_scene(p)
    msg = str(err.value)
    assert str(p) in msg and "open_boundaries.outflow.mode" in msg
    assert "hydrostatic" in msg and "free" in msg and "Fix:" in msg


def test_free_mode_in_a_channel_too_short_for_its_mirrored_nodes(tmp_path):
    def edit(d):
        d["open_boundaries"]["outflow"]["mode"] = "free"
        d["open_boundaries"]["outflow"]["length"] = 0.21  # mirrors reach 0.21 m + 3h upstream; channel 0.24 m
        d["domain"]["max"][0] = 0.5

    p = write_ci_case(tmp_path, edit)
    with pytest.raises(SceneError) as err:
        build_scene(load_scene(p))
    msg = str(err.value)
    assert str(p) in msg and "'open_boundaries.outflow.mode'" in msg and "mirrored" in msg and "Fix:" in msg
    # the same channel in hydrostatic mode is accepted: the check belongs to the free mode
    p2 = write_ci_case(tmp_path, lambda d: (edit(d), d["open_boundaries"]["outflow"].__setitem__("mode", "hydrostatic")))
    assert build_scene(load_scene(p2)).channel.outflow_mode == "hydrostatic"


def test_cli_exit_code_2_for_an_unknown_mode(tmp_path):
    p = write_ci_case(tmp_path, lambda d: d["open_boundaries"]["outflow"].__setitem__("mode", "frozen"))
    r = subprocess.run([sys.executable, "-m", "shipwave.cli", "run", str(p), "--out", str(tmp_path / "out")],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr and "open_boundaries.outflow.mode" in r.stderr


def test_solver_refuses_an_unknown_mode():
    with pytest.raises(ValueError, match="unknown outflow mode 'sponge'"):
        OpenChannel(0.0, 1.0, 0.0, 0.1, 0.0, 0.1, RampedStream(1.0), outflow_mode="sponge")
