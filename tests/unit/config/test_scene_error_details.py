"""More bad-input cases: positions, ordering, files, scale, overrides, junk values."""
from __future__ import annotations

import copy
import datetime
import os
import warnings

import pytest
import yaml

from scene_testutil import CASES as CASE_DIR
from scene_testutil import base_scene, write_scene
from shipwave.config import SceneError, SceneWarning, load_scene

GOOD = ("name: t\ndomain: {min: [0, 0, 0], max: [1, 1, 1]}\nwalls: []\n"
        "fluid: [{box: {min: [0, 0, 0], max: [1, 1, 0.5]}}]\n")


def test_yaml_syntax_error_names_line_and_column(tmp_path):
    path = write_scene(tmp_path, GOOD + "numerics:\n  dx: [0.01\nrun: {t_end: 1}\n")
    with pytest.raises(SceneError) as exc:
        load_scene(path)
    assert str(path) in str(exc.value) and "line 7" in str(exc.value)
    assert "(started at line 6" in str(exc.value) and exc.value.line == 7


def test_message_format_matches_spec(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    os.makedirs("config/cases")
    d = base_scene()
    d["numerics"]["dx"] = -0.01
    write_scene(tmp_path / "config" / "cases", d, "x.yaml")
    with pytest.raises(SceneError) as exc:
        load_scene("config/cases/x.yaml")
    line = exc.value.line
    assert str(exc.value) == (
        f"Scene file config/cases/x.yaml, key 'numerics.dx' (line {line}): must be > 0 "
        "(got -0.01). Fix: give the particle spacing in metres, e.g. dx: 0.01.")
    text = (tmp_path / "config/cases/x.yaml").read_text().splitlines()
    assert "dx: -0.01" in text[line - 1]


def test_first_error_in_document_order_and_count_of_the_rest(tmp_path):
    d = base_scene()
    d["numerics"].update(dx=-1, cfl=9)
    d["run"]["t_end"] = 0
    d["name"] = "bad name"
    with pytest.raises(SceneError) as exc:
        load_scene(write_scene(tmp_path, d))
    err = exc.value
    assert err.key == "name" and err.more == 3
    assert "3 more problems" in str(err)
    assert [o.split("'")[1] for o in err.others] == ["numerics.dx", "numerics.cfl", "run.t_end"]


def test_missing_file_and_directory(tmp_path):
    for path, phrase in ((tmp_path / "nope.yaml", "does not exist"), (tmp_path, "directory")):
        with pytest.raises(SceneError, match=phrase) as exc:
            load_scene(path)
        assert str(path) in str(exc.value)


def test_unreadable_file_simulated(tmp_path, monkeypatch):
    path = write_scene(tmp_path, base_scene())

    def deny(*args, **kwargs):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr("shipwave.config.yaml_io.open", deny, raising=False)
    with pytest.raises(SceneError, match="cannot be read [(]Permission denied[)]") as exc:
        load_scene(path)
    assert str(path) in str(exc.value)


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root can read anything")
def test_unreadable_file(tmp_path):
    path = write_scene(tmp_path, base_scene())
    path.chmod(0)
    try:
        with pytest.raises(SceneError, match="cannot be read"):
            load_scene(path)
    finally:
        path.chmod(0o644)


@pytest.mark.parametrize("scale", [0, -2, float("nan"), float("inf"), True, "2", None])
def test_bad_scale(tmp_path, scale):
    path = write_scene(tmp_path, base_scene())
    with pytest.raises(SceneError) as exc:
        load_scene(path, scale=scale)
    assert "option 'scale'" in str(exc.value) and str(path) in str(exc.value)


def test_scale_too_coarse_for_fluid_block(tmp_path):
    path = write_scene(tmp_path, base_scene())
    with pytest.raises(SceneError) as exc:
        load_scene(path, scale=15)  # dx 0.15 > block height in y (0.1)
    assert exc.value.key == "fluid[0].box" and "after --scale 15" in str(exc.value)


@pytest.mark.parametrize("overrides, key, phrase", [
    ({"numerics.dx": -1}, "numerics.dx", "set by override 'numerics.dx'"),
    ({"run.t_end": "0.1"}, "run.t_end", "remove the quotes"),
    ({"numerics.dxx": 1}, "numerics.dxx", "unknown key"),
    ({"numerics.dx.value": 1}, "numerics.dx.value", "cannot be applied"),
    ({"fluid.3.box.max": [1, 1, 1]}, "fluid.3.box.max", "does not exist"),
    ({"walls.axis": "x"}, "walls.axis", "cannot be set"),
    ({"": 1}, "", "not a dotted key path"),
    ({"run..t_end": 1}, "run..t_end", "not a dotted key path"),
    ({3: 1}, "3", "not a dotted key path"),
    ([("run.t_end", 1)], "overrides", "must be a mapping"),
])
def test_bad_overrides(tmp_path, overrides, key, phrase):
    path = write_scene(tmp_path, base_scene())
    with pytest.raises(SceneError) as exc:
        load_scene(path, overrides=overrides)
    msg = str(exc.value)
    assert str(path) in msg and f"'{key}'" in msg and phrase in msg, msg
    assert "\n" not in msg


def _leaf_paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaf_paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaf_paths(v, prefix + (i,))


JUNK = [None, True, "x", "1.0", [], {}, [1, 2, 3], {"a": 1}, -1, 0, 1e300, float("nan"),
        -1e-300, datetime.date(2024, 1, 1), b"\x00"]  # YAML can make dates and bytes


def test_no_other_exception_escapes_for_any_junk_value(tmp_path, monkeypatch):
    """Replace every node of the full example by junk: load succeeds or raises SceneError.

    The YAML reader is bypassed (it is covered above) so that ~1000 variants run fast.
    """
    import shipwave.config.scene_file as scene_file
    full = yaml.safe_load((CASE_DIR / "dam_break_quasi2d.yaml").read_text())
    current = {}
    monkeypatch.setattr(scene_file, "read_scene_yaml", lambda p: (current["d"], {}))
    n_errors = 0
    for path in list(_leaf_paths(full))[1:]:
        for junk in JUNK:
            d = copy.deepcopy(full)
            node = d
            for part in path[:-1]:
                node = node[part]
            node[path[-1]] = junk
            current["d"] = d
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", SceneWarning)
                    load_scene("junk.yaml")
            except SceneError as err:
                n_errors += 1
                assert "junk.yaml" in str(err) and "\n" not in str(err)
    assert n_errors > 0
