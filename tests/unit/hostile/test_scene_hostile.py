"""Hostile scene files: every key with a wrong type, NaN, +-inf, a negative or an absurd value, and
malformed YAML, through ``shipwave.config.load_scene``.  Each is refused with ONE SceneError whose
message names the file, the key (or the line) and a fix -- never another exception, never a run."""
from __future__ import annotations

import math

import pytest

from hostile_util import BASE, base_scene, get_path, one_paragraph, set_path, write_yaml
from shipwave.config import SceneError, load_scene
from shipwave.config.errors import join_path


def _leaves(node, path=()):
    """Every scalar leaf of the base scene (vector components included), as key paths."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, path + (i,))
    else:
        yield path


LEAVES = list(_leaves(BASE))
NUMERIC = [p for p in LEAVES if isinstance(get_path(BASE, p), (int, float)) or get_path(BASE, p) is None]
TEXT = [p for p in LEAVES if isinstance(get_path(BASE, p), str)]
#: keys (prefixes) whose values may be negative: coordinates and the gravity vector
SIGNED = [("domain",), ("fluid",), ("physics", "gravity"), ("probes", 0, "position"), ("bodies", 0, "box")]
NULLABLE = [("physics", "c0"), ("run", "snapshot_interval"), ("relaxation", "damping_time"),
            ("bodies", 0, "element_size")]

BAD_NUMBERS = {"nan": float("nan"), "inf": float("inf"), "-inf": float("-inf"), "string": "abc",
               "quoted_number": "0.5", "bool": True, "list": [1.0, 2.0], "mapping": {"a": 1.0}, "null": None,
               "huge_int": 10 ** 400}
BAD_TEXT = {"number": 3, "list": ["a"], "null": None, "bool": False, "mapping": {"a": "b"}}


def _expect_refused(tmp_path, data, key, phrase=None, name="scene.yaml"):
    path = write_yaml(tmp_path / name, data)
    with pytest.raises(SceneError) as info:
        load_scene(path)
    err = info.value
    msg = str(err)
    assert type(err) is SceneError
    assert str(path) in msg, msg
    assert one_paragraph(msg), msg
    if key is not None:
        assert err.key == key, msg
        assert f"'{key}'" in msg, msg
    if phrase is not None:
        assert phrase in msg, msg
    return err


def test_the_base_scene_loads(tmp_path):
    cfg = load_scene(write_yaml(tmp_path / "scene.yaml", base_scene()))
    assert cfg.name == "tank" and len(cfg.bodies) == 1 and cfg.relaxation is not None


@pytest.mark.parametrize("path", NUMERIC, ids=join_path)
def test_every_number_key_refuses_bad_values(tmp_path, path):
    """NaN, +-inf, a number beyond float range, a string, a quoted number, a boolean, a list, a mapping and
    (unless the key's default is null) null: each refused, naming the key (one test per key, all kinds)."""
    for kind, value in BAD_NUMBERS.items():
        if kind == "null" and path in NULLABLE:
            continue  # null is this key's documented default (checked by test_the_base_scene_loads)
        d = base_scene()
        set_path(d, path, value)
        phrase = {"nan": "finite", "inf": "finite", "-inf": "finite", "huge_int": "finite",
                  "quoted_number": "remove the quotes"}.get(kind)
        _expect_refused(tmp_path, d, join_path(path), phrase, name=f"{kind}.yaml")


@pytest.mark.parametrize("path", [p for p in NUMERIC if not any(p[:len(s)] == s for s in SIGNED)], ids=join_path)
def test_every_non_negative_key_refuses_a_negative_value(tmp_path, path):
    for value in (-1.0, -1e-300, -1e300):
        d = base_scene()
        set_path(d, path, value)
        _expect_refused(tmp_path, d, join_path(path), ">")


@pytest.mark.parametrize("path", TEXT, ids=join_path)
def test_every_text_key_refuses_a_wrong_type(tmp_path, path):
    for kind, value in BAD_TEXT.items():
        d = base_scene()
        set_path(d, path, value)
        _expect_refused(tmp_path, d, join_path(path), "must be", name=f"{kind}.yaml")


#: (id, key path, absurd value, key named in the message, phrase)
ABSURD = [
    ("dx_1e-9", ("numerics", "dx"), 1e-9, "numerics.dx", "particles"),
    ("dx_1e-5", ("numerics", "dx"), 1e-5, "numerics.dx", "more than 1e+10"),
    ("dx_1e6", ("numerics", "dx"), 1e6, "fluid[0].box", "dx = 1e+06 m"),
    ("t_end_1e30", ("run", "t_end"), 1e30, "run.t_end", "time steps"),
    ("t_end_1e10", ("run", "t_end"), 1e10, "run.t_end", "would not finish"),
    ("c0_1e30", ("physics", "c0"), 1e30, "physics.c0", "1480 m/s"),
    ("c0_factor_1e30", ("physics", "c0_factor"), 1e30, "physics.c0_factor", "c0_factor"),
    ("u_max_1e30", ("physics", "u_max"), 1e30, "physics.u_max", "derived"),
    ("gravity_1e30", ("physics", "gravity"), [0.0, 0.0, -1e30], "physics.gravity", "derived"),
    ("snapshot_1e-30", ("run", "snapshot_interval"), 1e-30, "run.snapshot_interval", "snapshots"),
    ("relaxation_1e30", ("relaxation", "duration"), 1e30, "relaxation.duration", "relaxation steps"),
    ("element_size_1e-9", ("bodies", 0, "element_size"), 1e-9, "bodies[0].element_size", "elements"),
    ("element_size_1e6", ("bodies", 0, "element_size"), 1e6, "bodies[0].element_size", "larger than"),
    ("h_over_dx_1e30", ("numerics", "h_over_dx"), 1e30, "numerics.h_over_dx", "<= 3.0"),
    ("cfl_1e30", ("numerics", "cfl"), 1e30, "numerics.cfl", "<= 3.2"),
    ("skin_1e30", ("numerics", "neighbour_skin"), 1e30, "numerics.neighbour_skin", "<= 1"),
    ("density_bound_1e30", ("numerics", "density_bound"), 1e30, "numerics.density_bound", "<= 1"),
    ("fill_gap_1e30", ("numerics", "body_fill_gap"), 1e30, "numerics.body_fill_gap", "<= 1"),
    ("delta_1e30", ("numerics", "delta"), 1e30, "numerics.delta", "<= 1"),
    ("alpha_1e30", ("numerics", "alpha"), 1e30, "numerics.alpha", "<= 1"),
    ("rho0_1e30", ("physics", "rho0"), 1e30, "physics.rho0", "<= 100000"),
    ("domain_overflow", ("domain",), {"min": [-1e308, 0.0, 0.0], "max": [1e308, 0.1, 0.25]}, "domain.max",
     "overflows"),
    ("domain_max_1e30", ("domain", "max"), [1e30, 0.1, 0.25], "walls[1]", None),
    ("fluid_1e30", ("fluid", 0, "box", "max"), [1e30, 0.1, 0.2], "fluid[0].box.max", "outside"),
]


@pytest.mark.parametrize("path, value, key, phrase", [a[1:] for a in ABSURD], ids=[a[0] for a in ABSURD])
def test_absurd_values_are_refused_naming_the_key(tmp_path, path, value, key, phrase):
    d = base_scene()
    set_path(d, path, value)
    if key == "walls[1]":  # the x max wall moves with the domain: the fluid is then far from it, which is
        # valid -- but the body box, probes and fluid stay sane, so this scene must load (a big tank is legal)
        load_scene(write_yaml(tmp_path / "scene.yaml", d))
        return
    _expect_refused(tmp_path, d, key, phrase)


def test_absurd_values_by_override_name_the_override(tmp_path):
    path = write_yaml(tmp_path / "scene.yaml", base_scene())
    for key, value, phrase in (("run.t_end", 1e30, "time steps"), ("numerics.dx", 1e-9, "particles"),
                               ("numerics.dx", float("nan"), "finite"), ("run.t_end", 10 ** 400, "finite")):
        with pytest.raises(SceneError) as info:
            load_scene(path, overrides={key: value})
        msg = str(info.value)
        assert info.value.key == key and "override" in msg and phrase in msg and one_paragraph(msg), msg


@pytest.mark.parametrize("scale", [float("nan"), float("inf"), -1.0, 0.0, "2", True])
def test_bad_scale_is_refused(tmp_path, scale):
    path = write_yaml(tmp_path / "scene.yaml", base_scene())
    with pytest.raises(SceneError) as info:
        load_scene(path, scale=scale)
    assert info.value.key == "scale" and one_paragraph(str(info.value))


def test_a_scale_that_makes_too_many_particles_names_it(tmp_path):
    path = write_yaml(tmp_path / "scene.yaml", base_scene())
    with pytest.raises(SceneError) as info:
        load_scene(path, scale=1e-4)
    assert info.value.key == "numerics.dx" and "after --scale 0.0001" in str(info.value)


# ----------------------------------------------------------------- malformed YAML
GOOD = ("name: t\ndomain: {min: [0, 0, 0], max: [1, 1, 1]}\nwalls: []\n"
        "fluid: [{box: {min: [0, 0, 0], max: [1, 1, 0.5]}}]\nnumerics: {dx: 0.1}\nrun: {t_end: 1}\n")

#: (id, file content, line expected in the message (None: no line), phrase, key)
MALFORMED = [
    ("tab_indent", GOOD + "physics:\n\trho0: 1000\n", 8, "tabs", None),
    ("unclosed_bracket", GOOD.replace("max: [1, 1, 0.5]}}]", "max: [1, 1, 0.5}}]"), 4, "YAML syntax error", None),
    ("unclosed_quote", GOOD + "description: 'never closed\n", 8, "started at line 7", None),
    ("duplicate_key", GOOD + "numerics: {dx: 0.2}\n", 7, "appears twice (lines 5 and 7)", "numerics"),
    ("duplicate_nested_key", GOOD.replace("{dx: 0.1}", "{dx: 0.1, dx: 0.2}"), 5, "appears twice", "numerics.dx"),
    ("binary_bytes", bytes(range(256)) * 8, None, "not UTF-8", None),
    ("nul_in_text", GOOD + "description: a\x00b\n", 7, "control character U+0000", None),
    ("escape_char", "name: t\x1b[31m\n", 1, "control character U+001B", None),
    ("empty_file", "", None, "is empty", None),
    ("only_whitespace", "   \n\n  \n", None, "is empty", None),
    ("top_level_list", "- name: t\n- walls: []\n", 1, "must be a mapping", None),
    ("top_level_string", "just some words\n", 1, "must be a mapping", None),
    ("top_level_number", "3.5\n", 1, "must be a mapping", None),
    ("two_documents", GOOD + "---\nname: u\n", 7, "single document", None),
    ("python_tag", GOOD + "physics: !!python/object/apply:os.system ['true']\n", 7, "tag", None),
    ("recursive_alias", "name: &a [*a]\n", None, "recursive", None),
    ("non_string_key", GOOD + "7: seven\n", 7, "not a name", None),
    ("utf16", GOOD.encode("utf-16"), None, "not UTF-8", None),
    ("deep_nesting", "name: " + "[" * 1100 + "]" * 1100 + "\n", None, "nested too deeply", None),
]


@pytest.mark.parametrize("content, line, phrase, key", [m[1:] for m in MALFORMED], ids=[m[0] for m in MALFORMED])
def test_malformed_yaml_names_the_file_and_line(tmp_path, content, line, phrase, key):
    path = write_yaml(tmp_path / "bad.yaml", content)
    with pytest.raises(SceneError) as info:
        load_scene(path)
    err, msg = info.value, str(info.value)
    assert type(err) is SceneError and one_paragraph(msg), msg
    assert msg.startswith(f"Scene file {path}"), msg
    assert phrase in msg, msg
    if line is not None:
        assert err.line == line and f"line {line}" in msg, msg
    if key is not None:
        assert err.key == key, msg


def test_a_folder_an_unreadable_path_and_a_missing_file(tmp_path):
    (tmp_path / "d.yaml").mkdir()
    for path, phrase in ((tmp_path / "d.yaml", "directory"), (tmp_path / "none.yaml", "does not exist"),
                         (tmp_path / "f.txt" / "x.yaml", "")):
        if phrase == "":
            (tmp_path / "f.txt").write_text("a file, not a folder")
        with pytest.raises(SceneError) as info:
            load_scene(path)
        assert str(path) in str(info.value) and phrase in str(info.value) and one_paragraph(str(info.value))


def test_jsonschema_alone_lets_nan_through():
    """Why non_finite_problems exists: a NaN compares False with every bound, so exclusiveMinimum: 0
    accepts it; the loader refuses it in one place before the schema (test_every_number_key_...)."""
    import jsonschema

    jsonschema.validate(math.nan, {"type": "number", "exclusiveMinimum": 0, "maximum": 3})
    jsonschema.validate(math.inf, {"type": "number", "exclusiveMinimum": 0})
