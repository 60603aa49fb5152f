"""The open_boundaries key: translation to an OpenChannelScene, defaults, and bad input."""
import math
import subprocess
import sys

import pytest

from open_testing import CI_CASE, ROOT, write_ci_case
from shipwave.config import SceneError, load_scene
from shipwave.scenes import build_scene
from solver import Scene
from solver.open_boundaries import OpenChannelScene



def test_defaults_and_translation():
    cfg = load_scene(CI_CASE)
    scene = build_scene(cfg)
    assert isinstance(scene, OpenChannelScene)
    ch = scene.channel
    U, L = 0.7924, 0.24
    assert ch.stream.ramp_time == pytest.approx(L / (2 * U))  # default: half a flow-through
    assert ch.damping.x_start == pytest.approx(L - 0.08) and ch.damping.sigma_max == pytest.approx(3 * 9.81 / U)
    R = scene.kernel.support * scene.h
    assert ch.outflow_length == pytest.approx(R + scene.skin + scene.dx)
    # the initial fill: the channel's blocks plus the outflow buffer's still-water lattice
    assert scene.fluid.n == 24 * 3 * 10 + 6 * 3 * 10
    assert "open_boundaries" in cfg.to_dict() and scene.summary()["open_channel"]["U"] == U


def test_default_damping_length_is_the_transverse_wavelength(tmp_path):
    def edit(d):
        d["open_boundaries"]["damping"] = {}
        d["open_boundaries"]["inflow"]["velocity"] = 0.3
        d["physics"]["u_max"] = 0.3

    scene = build_scene(load_scene(write_ci_case(tmp_path, edit)))
    assert scene.channel.x_out - scene.channel.damping.x_start == pytest.approx(2 * math.pi * 0.09 / 9.81)


def test_absent_key_is_a_closed_scene(tmp_path):
    def edit(d):
        del d["open_boundaries"]

    scene = build_scene(load_scene(write_ci_case(tmp_path, edit)))
    assert type(scene) is Scene and "open_boundaries" not in load_scene(write_ci_case(tmp_path, edit)).to_dict()


@pytest.mark.parametrize("edit, key, words", [
    (lambda d: d["walls"].append({"axis": "x", "side": "min"}), "walls", "x face"),
    (lambda d: d["fluid"][0]["box"]["max"].__setitem__(0, 0.3), "fluid[0].box", "outside the channel"),
    (lambda d: d["fluid"][0]["box"]["min"].__setitem__(1, 0.005), "fluid[0].box.min", "whole number of dx"),
    (lambda d: d["domain"]["min"].__setitem__(0, -0.02), "domain", "inflow buffer"),
    (lambda d: d["physics"].__setitem__("u_max", 0.1), "physics.u_max", "below the stream velocity"),
    (lambda d: d["open_boundaries"]["inflow"].__setitem__("depth", 0.095), "open_boundaries.inflow.depth",
     "not a whole number of dx"),
    (lambda d: d["open_boundaries"]["outflow"].__setitem__("position", 0.05), "open_boundaries.outflow.position",
     "downstream"),
    (lambda d: d["open_boundaries"]["damping"].__setitem__("length", 0.5), "open_boundaries.damping.length",
     "longer than the channel"),
    (lambda d: d["open_boundaries"]["outflow"].__setitem__("length", 0.01), "open_boundaries.outflow.length",
     "shorter than the kernel support"),
])
def test_bad_channels_name_file_key_and_fix(tmp_path, edit, key, words):
    p = write_ci_case(tmp_path, edit)
    with pytest.raises(SceneError) as err:
        build_scene(load_scene(p))
    msg = str(err.value)
    assert str(p) in msg and f"'{key}'" in msg and words in msg and "Fix:" in msg


@pytest.mark.parametrize("edit, key", [
    (lambda d: d["open_boundaries"]["inflow"].pop("velocity"), "open_boundaries.inflow"),
    (lambda d: d["open_boundaries"]["inflow"].__setitem__("velocity", -1.0), "open_boundaries.inflow.velocity"),
    (lambda d: d["open_boundaries"].__setitem__("sponge", 1), "open_boundaries"),
])
def test_schema_errors(tmp_path, edit, key):
    with pytest.raises(SceneError) as err:
        load_scene(write_ci_case(tmp_path, edit))
    assert key in str(err.value)


def test_cli_exit_code_2_for_a_bad_channel(tmp_path):
    p = write_ci_case(tmp_path, lambda d: d["walls"].append({"axis": "x", "side": "max"}))
    r = subprocess.run([sys.executable, "-m", "shipwave.cli", "run", str(p), "--out", str(tmp_path / "out")],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr and "x face" in r.stderr
