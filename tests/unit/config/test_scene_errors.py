"""Every bad scene input stops with ONE SceneError naming file, key and fix."""
from __future__ import annotations

import pytest

from scene_testutil import base_scene, write_scene
from shipwave.config import SceneError, load_scene


def D(fn):
    """Mutation of the parsed base scene (fn edits the dict in place)."""
    return ("data", fn)


def T(text):
    """A complete scene file text (or bytes)."""
    return ("text", text)


def setp(path, value):
    def fn(d):
        node = d
        for part in path[:-1]:
            node = node.setdefault(part, {}) if isinstance(node, dict) else node[part]
        node[path[-1]] = value
    return fn


def delp(*path):
    def fn(d):
        node = d
        for part in path[:-1]:
            node = node[part]
        del node[path[-1]]
    return fn


def add_block(lo, hi):
    return lambda d: d["fluid"].append({"box": {"min": lo, "max": hi}})


GOOD = ("name: t\ndomain: {min: [0, 0, 0], max: [1, 1, 1]}\nwalls: []\n"
        "fluid: [{box: {min: [0, 0, 0], max: [1, 1, 0.5]}}]\n")

CASES = [
    # (id, mutation, expected key path (None: file-level), expected phrase)
    ("dx_negative", D(setp(("numerics", "dx"), -0.01)), "numerics.dx", "must be > 0 (got -0.01)"),
    ("dx_zero", D(setp(("numerics", "dx"), 0)), "numerics.dx", "must be > 0"),
    ("dx_string", D(setp(("numerics", "dx"), "0.01")), "numerics.dx", "remove the quotes"),
    ("dx_bool", D(setp(("numerics", "dx"), True)), "numerics.dx", "not a boolean"),
    ("dx_nan", D(setp(("numerics", "dx"), float("nan"))), "numerics.dx", "finite"),
    ("dx_inf", D(setp(("numerics", "dx"), float("inf"))), "numerics.dx", "finite"),
    ("dx_missing", D(delp("numerics", "dx")), "numerics.dx", "required"),
    ("numerics_missing", D(delp("numerics")), "numerics", "required"),
    ("numerics_null", D(setp(("numerics",), None)), "numerics", "must be a mapping"),
    ("h_over_dx_low", D(setp(("numerics", "h_over_dx"), 0.4)), "numerics.h_over_dx", ">= 0.5"),
    ("h_over_dx_high", D(setp(("numerics", "h_over_dx"), 3.5)), "numerics.h_over_dx", "<= 3.0"),
    ("cfl_beyond_rk4", D(setp(("numerics", "cfl"), 3.3)), "numerics.cfl", "RK4"),
    ("cfl_zero", D(setp(("numerics", "cfl"), 0)), "numerics.cfl", "must be > 0"),
    ("kernel_unknown", D(setp(("numerics", "kernel"), "wendland")), "numerics.kernel",
     "did you mean 'wendland_c2'"),
    ("diffusion_unknown", D(setp(("numerics", "density_diffusion"), "fourtakas")),
     "numerics.density_diffusion", "must be one of"),
    ("delta_negative", D(setp(("numerics", "delta"), -0.1)), "numerics.delta", ">= 0"),
    ("alpha_string", D(setp(("numerics", "alpha"), "low")), "numerics.alpha", "must be a number"),
    ("skin_above_1", D(setp(("numerics", "neighbour_skin"), 1.5)), "numerics.neighbour_skin",
     "<= 1"),
    ("density_bound_zero", D(setp(("numerics", "density_bound"), 0)), "numerics.density_bound",
     "> 0"),
    ("unknown_numerics_key", D(setp(("numerics", "dxx"), 0.01)), "numerics.dxx",
     "did you mean 'dx'"),
    ("unknown_top_key", D(setp(("gravity",), [0, 0, -9.81])), "gravity", "unknown key"),
    ("unknown_wall_key", D(lambda d: d["walls"][0].update(type="slip")), "walls[0].type",
     "unknown key"),
    ("unknown_fluid_key", D(lambda d: d["fluid"][0].update(rho=1000)), "fluid[0].rho",
     "unknown key"),
    ("unknown_physics_key", D(setp(("physics", "g"), 9.81)), "physics.g", "unknown key"),
    ("name_missing", D(delp("name")), "name", "required"),
    ("name_bad_chars", D(setp(("name",), "dam break")), "name", "not allowed"),
    ("name_number", D(setp(("name",), 12)), "name", "must be a string"),
    ("description_list", D(setp(("description",), ["a"])), "description", "must be a string"),
    ("domain_missing", D(delp("domain")), "domain", "required"),
    ("domain_max_le_min", D(setp(("domain", "max"), [0.2, 0.0, 0.25])), "domain.max",
     "along y"),
    ("domain_two_numbers", D(setp(("domain", "min"), [0, 0])), "domain.min", "exactly 3"),
    ("domain_component_string", D(setp(("domain", "max"), [0.2, "0.1", 0.25])), "domain.max[1]",
     "must be a number"),
    ("domain_not_mapping", D(setp(("domain",), [0, 1])), "domain", "must be a mapping"),
    ("walls_missing", D(delp("walls")), "walls", "required"),
    ("walls_not_list", D(setp(("walls",), "all")), "walls", "must be a list"),
    ("wall_axis_bad", D(lambda d: d["walls"][0].update(axis="w")), "walls[0].axis",
     "must be one of x, y, z"),
    ("wall_side_bad", D(lambda d: d["walls"][1].update(side="top")), "walls[1].side",
     "must be one of min, max"),
    ("wall_side_missing", D(lambda d: d["walls"][1].pop("side")), "walls[1].side", "required"),
    ("wall_duplicate", D(lambda d: d["walls"].append({"axis": "x", "side": "min"})), "walls[3]",
     "duplicate wall"),
    ("fluid_missing", D(delp("fluid")), "fluid", "required"),
    ("fluid_empty", D(setp(("fluid",), [])), "fluid", "at least 1 item"),
    ("fluid_box_missing", D(setp(("fluid",), [{}])), "fluid[0].box", "required"),
    ("fluid_beyond_x_wall", D(setp(("fluid", 0, "box", "max"), [0.3, 0.1, 0.2])),
     "fluid[0].box.max", "fluid outside the walls"),
    ("fluid_below_z_wall", D(setp(("fluid", 0, "box", "min"), [0.0, 0.0, -0.05])),
     "fluid[0].box.min", "fluid outside the walls"),
    ("fluid_above_open_top", D(setp(("fluid", 0, "box", "max"), [0.2, 0.1, 0.3])),
     "fluid[0].box.max", "fluid outside the domain"),
    ("fluid_beyond_y_no_wall", D(setp(("fluid", 0, "box", "max"), [0.2, 0.2, 0.2])),
     "fluid[0].box.max", "fluid outside the domain"),
    ("fluid_zero_extent", D(setp(("fluid", 0, "box", "max"), [0.2, 0.0, 0.2])),
     "fluid[0].box.max", "no volume"),
    ("fluid_thinner_than_dx", D(setp(("fluid", 0, "box", "max"), [0.2, 0.005, 0.2])),
     "fluid[0].box", "less than one particle spacing"),
    ("fluid_overlap", D(add_block([0.0, 0.0, 0.1], [0.1, 0.1, 0.25])), "fluid[1].box",
     "overlaps fluid[0]"),
    ("rho0_bool", D(setp(("physics", "rho0"), False)), "physics.rho0", "not a boolean"),
    ("gravity_two", D(setp(("physics", "gravity"), [0, -9.81])), "physics.gravity", "exactly 3"),
    ("c0_negative", D(setp(("physics", "c0"), -1)), "physics.c0", "> 0"),
    ("c0_factor_low", D(setp(("physics", "c0_factor"), 0.5)), "physics.c0_factor", ">= 1"),
    ("u_max_negative", D(setp(("physics", "u_max"), -1)), "physics.u_max", ">= 0"),
    ("c0_not_derivable", D(setp(("physics", "gravity"), [0, 0, 0])), "physics.c0",
     "cannot be derived"),
    ("physics_string", D(setp(("physics",), "water")), "physics", "must be a mapping"),
    ("t_end_zero", D(setp(("run", "t_end"), 0)), "run.t_end", "must be > 0"),
    ("t_end_missing", D(delp("run", "t_end")), "run.t_end", "required"),
    ("run_missing", D(delp("run")), "run", "required"),
    ("snapshot_negative", D(setp(("run", "snapshot_interval"), -0.1)), "run.snapshot_interval",
     "> 0"),
    ("diagnostics_negative", D(setp(("run", "diagnostics_interval"), -1)),
     "run.diagnostics_interval", ">= 0"),
    ("progress_zero", D(setp(("run", "progress_interval_s"), 0)), "run.progress_interval_s", "> 0"),
    # file-level and YAML-level problems
    ("yaml_unclosed_bracket", T(GOOD + "numerics: {dx: [0.01\nrun: {t_end: 1}\n"), None,
     "column"),
    ("yaml_bad_indent", T(GOOD + "numerics:\n  dx: 0.01\n   h_over_dx: 1\nrun: {t_end: 1}\n"),
     None, "YAML syntax error"),
    ("yaml_tab", T(GOOD + "numerics:\n\tdx: 0.01\nrun: {t_end: 1}\n"), None, "tabs"),
    ("yaml_duplicate_key", T(GOOD + "numerics: {dx: 0.01}\nrun: {t_end: 1}\nnumerics: {dx: 1}\n"),
     "numerics", "appears twice"),
    ("yaml_python_tag", T(GOOD + "numerics: {dx: !!python/name:os.system }\nrun: {t_end: 1}\n"),
     None, "tag"),
    ("yaml_two_documents", T(GOOD + "numerics: {dx: 0.01}\nrun: {t_end: 1}\n---\nname: b\n"),
     None, "single document"),
    ("yaml_non_string_key", T(GOOD + "numerics: {dx: 0.01, 3: 4}\nrun: {t_end: 1}\n"),
     "numerics", "not a name"),
    ("top_level_list", T("- name: t\n- numerics: {dx: 0.01}\n"), None, "must be a mapping"),
    ("top_level_scalar", T("dam_break\n"), None, "must be a mapping"),
    ("empty_file", T(""), None, "is empty"),
    ("comments_only", T("# nothing here\n"), None, "is empty"),
    ("not_utf8", T(b"name: t\xff\xfe\n"), None, "UTF-8"),
]


def _make(tmp_path, mutation):
    kind, payload = mutation
    if kind == "text":
        return write_scene(tmp_path, payload, "bad_scene.yaml")
    d = base_scene()
    payload(d)
    return write_scene(tmp_path, d, "bad_scene.yaml")


def _check(err: SceneError, path, key, phrase):
    msg = str(err)
    assert type(err) is SceneError
    assert str(path) in msg, msg
    if key is not None:
        assert f"'{key}'" in msg, msg
        assert err.key == key
    assert phrase in msg, msg
    assert "Fix:" in msg and "\n" not in msg and "Traceback" not in msg, msg


@pytest.mark.parametrize("case_id, mutation, key, phrase", CASES, ids=[c[0] for c in CASES])
def test_bad_scene_gives_one_clear_scene_error(tmp_path, case_id, mutation, key, phrase):
    path = _make(tmp_path, mutation)
    try:
        load_scene(path)
    except SceneError as err:
        _check(err, path, key, phrase)
    else:  # pragma: no cover - the failure branch
        pytest.fail(f"{case_id}: no SceneError for\n{path.read_text(errors='replace')}")
