"""Defaults have one home: the schema's ``default:`` fields (shipwave/config/scene.schema.yaml).

* every optional key whose description documents a default has a ``default:``, and the value written in
  the description ("Default 1.5", "Default null: ...", "Default [min, max]") is that ``default:``;
* the model's scene-value fields carry no defaults of their own (the tree arrives filled in);
* a minimal scene loads with every key filled; a default that depends on another value stays null in the
  tree and its rule is one function of shipwave.config.derived;
* the config side's kernel support table is the solver's.
"""
from __future__ import annotations

import dataclasses
import math
import re

import pytest
import yaml

from shipwave.config import load_scene
from shipwave.config import derived, model
from shipwave.config.schema import _resolve, load_schema

from scene_testutil import CASES, base_scene, write_scene

#: optional keys with no default by design: the shapes of a body (exactly one of them is given)
NO_DEFAULT = {("bodies", 0, "box"), ("bodies", 0, "wigley"), ("bodies", 0, "file")}
_DOCUMENTED = re.compile(r"\b[Dd]efault,?:? (null|\[[^\]]*\]|\{\}|-?\d[0-9.e+-]*|true|false|empty|[a-z_]+)")


def _optional_keys():
    """(path, sub-schema) of every optional key of the schema (not in its parent's ``required``)."""
    root = load_schema()
    out = []

    def walk(node, path):
        node = _resolve(root, node)
        required = set(node.get("required", []))
        for key, sub in node.get("properties", {}).items():
            sub = _resolve(root, sub)
            if key not in required:
                out.append((path + (key,), sub))
            walk(sub, path + (key,))
        if "items" in node:
            walk(node["items"], path + (0,))

    walk(root, ())
    return out


OPTIONAL = _optional_keys()


def _name(path):
    return ".".join(str(p) for p in path)


@pytest.mark.parametrize("path,sub", OPTIONAL, ids=[_name(p) for p, _ in OPTIONAL])
def test_every_optional_key_has_its_default_in_the_schema(path, sub):
    desc = " ".join(sub.get("description", "").split())
    if path in NO_DEFAULT:
        assert "default" not in sub
        return
    assert re.search(r"\bdefault\b", desc, re.I), f"{_name(path)}: the description does not document the default"
    assert "default" in sub, f"{_name(path)}: documented default but no default: in the schema"
    m = _DOCUMENTED.search(desc)
    if m is None:  # e.g. physics: "every key has a default" (the mapping's default is {})
        return
    word = m.group(1).rstrip(".")
    written = "" if word == "empty" else yaml.safe_load(word)
    assert written == sub["default"], f"{_name(path)}: the description says {word}, default: is {sub['default']!r}"


def test_the_walk_sees_the_nested_keys():
    paths = {p for p, _ in OPTIONAL}
    assert {("numerics", "h_over_dx"), ("open_boundaries", "damping", "lateral_sides"),
            ("bodies", 0, "wigley", "freeboard"), ("extract", "cuts"), ("run", "snapshot_interval")} <= paths
    assert ("numerics", "dx") not in paths and ("run", "t_end") not in paths  # required


def test_the_model_carries_no_scene_defaults():
    provenance = {"scale", "overrides"}  # load_scene's arguments, not scene keys
    for cls in (model.Domain, model.Wall, model.FluidBlock, model.Body, model.Probe, model.Physics,
                model.Numerics, model.RunSettings, model.OpenBoundariesConfig, model.Relaxation, model.Packing,
                model.MultiResolution, model.ParticleShifting, model.ExtractSettings, model.SceneConfig):
        for f in dataclasses.fields(cls):
            if f.name in provenance:
                continue
            assert f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING, \
                f"{cls.__name__}.{f.name} has a default of its own (give it a default: in the schema)"


def test_a_minimal_scene_arrives_filled_in(tmp_path):
    d = load_scene(write_scene(tmp_path, base_scene())).to_dict(provenance=False)
    assert d["physics"] == {"rho0": 1000.0, "gravity": [0.0, 0.0, -9.81], "c0": pytest.approx(10 * math.sqrt(9.81 * 0.2)),
                            "c0_factor": 10.0, "u_max": 0.0}
    assert d["numerics"] == {"dx": 0.01, "h_over_dx": 1.33, "kernel": "gaussian", "cfl": 1.5,
                             "density_diffusion": "antuono", "delta": 0.1, "alpha": 0.01, "neighbour_skin": 0.05,
                             "density_bound": 0.2, "body_pressure_form": "symmetric", "body_fill_gap": 0.5}
    assert d["run"] == {"t_end": 1.0, "snapshot_interval": 0.05, "diagnostics_interval": 0.0,
                        "progress_interval_s": 5.0}
    assert d["extract"] == {"mean_window": None, "cuts": [], "spacing": None}
    assert d["bodies"] == [] and d["probes"] == [] and d["description"] == ""
    assert not {"open_boundaries", "relaxation", "packing", "multi_resolution"} & set(d)  # null: absent


def test_nested_defaults_are_filled(tmp_path):
    scene = base_scene()
    scene["domain"] = {"min": [0.0, 0.0, 0.0], "max": [2.0, 1.0, 0.3]}
    scene["walls"] = [{"axis": "z", "side": "min"}]
    scene["fluid"] = [{"box": {"min": [0.0, 0.0, 0.0], "max": [1.0, 1.0, 0.2]}}]
    scene["numerics"] = {"dx": 0.05}
    scene["bodies"] = [{"name": "hull", "wigley": {"position": [0.6, 0.5, 0.2]}}]
    scene["packing"] = {}
    cfg = load_scene(write_scene(tmp_path, scene))
    d = cfg.to_dict(provenance=False)
    assert d["bodies"][0] == {"name": "hull", "element_size": None,
                              "wigley": {"length": 1.0, "beam": 0.186, "draft": 0.063, "freeboard": None,
                                         "position": [0.6, 0.5, 0.2]}}
    assert d["packing"] == {"iterations": 60}


def test_open_channel_defaults_are_filled():
    ob = load_scene(CASES / "open_channel_ci.yaml").to_dict()["open_boundaries"]
    assert ob["outflow"]["mode"] in ("hydrostatic", "free")
    assert set(ob["damping"]) == {"length", "sigma_max", "relax_density", "lateral_width", "lateral_sides"}


def test_derived_defaults_have_one_rule(tmp_path):
    cfg = load_scene(write_scene(tmp_path, base_scene()))
    assert cfg.run.snapshot_interval == derived.snapshot_interval(cfg.run.t_end) == cfg.run.t_end / 20
    nu = cfg.numerics
    assert nu.h == 1.33 * 0.01
    assert nu.support_radius == 3.0 * nu.h
    assert nu.skin == 0.05 * 3.0 * nu.h and nu.reach == nu.support_radius + nu.skin
    assert derived.default_element_size("box", nu.h) == 0.5 * nu.h
    assert derived.wigley_freeboard(0.063) == 0.5 * 0.063
    assert derived.ramp_time(0.0, 2.0, 0.5) == 2.0
    assert derived.outflow_length(nu.reach, nu.dx) == nu.reach + nu.dx
    assert derived.damping_length(1.0, 9.81, 100.0) == pytest.approx(2 * math.pi / 9.81)
    assert derived.damping_length(1.0, 9.81, 0.1) == 0.1
    assert derived.sigma_max(0.5, 9.81) == 3 * 9.81 / 0.5
    assert derived.extract_cuts([0, 0, 0], [1, 2, 1]) == [1.0]
    assert derived.mean_window(8.0) == (4.0, 8.0)


def test_kernel_support_matches_the_solver():
    from solver.kernels import KERNELS

    assert {name: k.support for name, k in KERNELS.items()} == derived.KERNEL_SUPPORT
    assert set(derived.KERNEL_SUPPORT) == set(load_schema()["properties"]["numerics"]["properties"]["kernel"]["enum"])
