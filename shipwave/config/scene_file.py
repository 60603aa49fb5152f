"""load_scene: read, override, validate and build a scene file.

Order of work: check ``scale`` -> read YAML (syntax, duplicate keys) -> apply
``overrides`` -> JSON Schema + finiteness -> fill defaults -> scale dx ->
magnitudes (limits.py) -> cross-field checks -> warnings -> frozen :class:`SceneConfig`.  Any problem
raises one :class:`SceneError`; nothing else escapes for bad input.
"""
from __future__ import annotations

import copy
import math
import numbers
import os
import re
from pathlib import Path
from typing import Any, Mapping

import yaml

from .checks import scene_warnings, semantic_problems
from .derived import derive_c0, snapshot_interval
from .errors import Problem, SceneError, a_type_name, join_path, show
from .limits import magnitude_problems
from .model import (AXES, Body, Domain, ExtractSettings, FluidBlock, MultiResolution, Probe, Numerics,
                    OpenBoundariesConfig, Packing, ParticleShifting, Physics, Relaxation, RunSettings, SceneConfig,
                    Wall)
from .schema import fill_defaults, schema_problems
from .yaml_io import _SceneLoader, read_scene_yaml

__all__ = ["load_scene", "parse_override"]

_EXAMPLE = "see config/cases/dam_break_quasi2d.yaml for a complete, commented example"


def load_scene(path: str | os.PathLike, scale: float = 1.0,
               overrides: Mapping[str, Any] | None = None) -> SceneConfig:
    """Load and validate a scene file; raise :class:`SceneError` on any bad input.

    ``scale`` (> 0) multiplies ``numerics.dx`` (``--scale 2`` doubles dx).
    ``overrides`` maps dotted keys to values, e.g. ``{"run.t_end": 0.1,
    "fluid.0.box.max": [0.1, 0.02, 0.2]}`` (``fluid[0].box.max`` also works);
    they are applied before validation, so they are checked like file values.
    """
    fname = os.fspath(path)
    scale = _check_scale(fname, scale)
    data, index = read_scene_yaml(fname)
    if data is None:
        raise SceneError(fname, "is empty", f"write a scene mapping; {_EXAMPLE}")
    if not isinstance(data, dict):
        raise SceneError(fname, f"the top level must be a mapping (name:, domain:, walls:, "
                         f"fluid:, numerics:, run:, ...), not {a_type_name(data)}",
                         f"write the scene as 'key: value' lines without a leading '-'; "
                         f"{_EXAMPLE}", line=1)
    applied, o_paths = _apply_overrides(fname, data, overrides)
    _raise_first(fname, schema_problems(data), index, o_paths)
    filled = fill_defaults(data)
    filled["numerics"]["dx"] = filled["numerics"]["dx"] * scale
    _raise_first(fname, magnitude_problems(filled, scale), index, o_paths)  # dx, c0, t_end beyond reason
    _raise_first(fname, semantic_problems(filled, scale), index, o_paths)
    scene_warnings(filled, fname)
    return _build(filled, Path(fname), scale, applied)


def _check_scale(fname: str, scale: Any) -> float:
    ok = (isinstance(scale, numbers.Real) and not isinstance(scale, bool)
          and math.isfinite(float(scale)) and float(scale) > 0)
    if not ok:
        raise SceneError(fname, f"must be a finite number > 0 (got {show(scale)})",
                         "pass a positive factor for dx, e.g. --scale 2 doubles dx for a "
                         "quick run; 1 keeps the file's dx", key="scale", label="option")
    return float(scale)


# ----------------------------------------------------------------- overrides
_PART = re.compile(r"\[(\d+)\]|([^.\[\]]+)")


def _split_key(fname: str, key: Any) -> list[str | int]:
    text = key if isinstance(key, str) else ""
    parts: list[str | int] = []
    pos = 0
    for m in _PART.finditer(text):
        if text[pos:m.start()] not in ("", "."):
            break
        parts.append(int(m.group(1)) if m.group(1) else m.group(2))
        pos = m.end()
    if not parts or pos != len(text):
        raise SceneError(fname, f"is not a dotted key path (got {show(key)})",
                         "write overrides as 'section.key' (list items as 'fluid.0.box.max' "
                         "or 'fluid[0].box.max'), e.g. run.t_end=0.1", key=str(key),
                         label="override")
    return parts


def _plain(value: Any) -> Any:
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        return int(value)
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return float(value)
    return copy.deepcopy(value)


def _apply_overrides(fname: str, data: dict, overrides: Any) -> tuple[tuple, list]:
    if overrides is None:
        return (), []
    if not isinstance(overrides, Mapping):
        raise SceneError(fname, f"must be a mapping of dotted keys to values, not "
                         f"{a_type_name(overrides)}", "pass e.g. {'run.t_end': 0.1}",
                         key="overrides", label="option")
    applied, paths = [], []
    for key, value in overrides.items():
        parts = _split_key(fname, key)
        node: Any = data
        for n, part in enumerate(parts):
            last = n == len(parts) - 1
            if isinstance(node, list) and isinstance(part, str) and part.isdigit():
                part = parts[n] = int(part)
            where = join_path(parts[:n]) if n else "the top level"
            if isinstance(node, dict) and isinstance(part, str):
                if last:
                    node[part] = _plain(value)
                elif not isinstance(node.get(part), (dict, list)):
                    if isinstance(parts[n + 1], int) or node.get(part) is not None:
                        _bad_override(fname, key, f"'{join_path(parts[:n + 1])}' is "
                                      f"{show(node.get(part))}, not a section or list")
                    node[part] = {}
            elif isinstance(node, list) and isinstance(part, int):
                if part >= len(node):
                    _bad_override(fname, key, f"{where} has only {len(node)} item(s), "
                                  f"so item {part} does not exist")
                if last:
                    node[part] = _plain(value)
            else:
                _bad_override(fname, key, f"{where} is {show(node)}, so "
                              f"'{part}' cannot be set inside it")
            if not last:
                node = node[part]
        applied.append((str(key), _plain(value)))
        paths.append(tuple(parts))
    return tuple(applied), paths


def _bad_override(fname: str, key: str, why: str) -> None:
    raise SceneError(fname, f"cannot be applied: {why}",
                     "check the key path against the scene file (list items are numbered "
                     "from 0, e.g. fluid.0.box.max)", key=str(key), label="override")


def parse_override(text: str) -> tuple[str, Any]:
    """'run.t_end=0.1' -> ('run.t_end', 0.1); the value is read as YAML (e.g. [0, 0, -9.81])."""
    key, sep, raw = str(text).partition("=")
    if not sep or not key.strip():
        raise SceneError("", f"is not of the form key=value (got {show(text)})",
                         "write e.g. run.t_end=0.1 or physics.gravity=[0,0,-9.81]",
                         key=str(text), label="override", subject="Command line")
    try:
        value = yaml.load(raw, Loader=_SceneLoader)
    except yaml.YAMLError as exc:
        raise SceneError("", f"value {show(raw)} is not valid YAML "
                         f"({' '.join(str(exc).split())})",
                         "quote strings and close brackets, e.g. physics.gravity=[0,0,-9.81]",
                         key=key.strip(), label="override", subject="Command line") from None
    return key.strip(), value


# -------------------------------------------------------------- reporting
def _raise_first(fname: str, problems: list[Problem], index: dict, o_paths: list) -> None:
    if not problems:
        return
    errors = [_as_error(fname, p, index, o_paths) for p in problems]
    order = sorted(range(len(errors)), key=lambda i: (errors[i].line or 0, i))
    first, rest = errors[order[0]], [str(errors[i]) for i in order[1:]]
    p = problems[order[0]]
    raise SceneError(fname, p.problem, p.fix, key=first.key, line=first.line,
                     label=p.label, others=rest, where=first.where) from None


def _as_error(fname: str, p: Problem, index: dict, o_paths: list) -> SceneError:
    path = p.path or ()
    where, line = None, None
    for op in o_paths:
        if path[:len(op)] == op or op[:len(path)] == path:
            where = f"set by override '{join_path(op)}'"
            break
    for n in range(len(path), 0, -1):
        if path[:n] in index:
            line = index[path[:n]]
            if n != len(path) and where is None:
                where = f"in the section at line {line}"
            break
    return SceneError(fname, p.problem, p.fix, key=join_path(path) if path else None,
                      line=line, label=p.label, where=where)


# ------------------------------------------------------------------ build
def _v3(values: list) -> tuple[float, float, float]:
    return (float(values[0]), float(values[1]), float(values[2]))


def _build(d: dict, source: Path, scale: float, applied: tuple) -> SceneConfig:
    dom = Domain(_v3(d["domain"]["min"]), _v3(d["domain"]["max"]))
    walls = tuple(Wall(w["axis"], w["side"],
                       (dom.min if w["side"] == "min" else dom.max)[AXES.index(w["axis"])])
                  for w in d["walls"])
    fluid = tuple(FluidBlock(_v3(b["box"]["min"]), _v3(b["box"]["max"])) for b in d["fluid"])
    bodies = tuple(_body(b, source) for b in d["bodies"])
    probes = tuple(Probe(p["name"], p["quantity"], _v3(p["position"])) for p in d["probes"])
    ob = d["open_boundaries"]
    open_boundaries = None if ob is None else OpenBoundariesConfig(
        inflow_position=float(ob["inflow"]["position"]), velocity=float(ob["inflow"]["velocity"]),
        depth=float(ob["inflow"]["depth"]), ramp_time=ob["inflow"]["ramp_time"],
        outflow_position=float(ob["outflow"]["position"]), outflow_length=ob["outflow"]["length"],
        damping_length=ob["damping"]["length"], sigma_max=ob["damping"]["sigma_max"],
        relax_density=bool(ob["damping"]["relax_density"]), outflow_mode=str(ob["outflow"]["mode"]),
        lateral_width=float(ob["damping"]["lateral_width"]),
        lateral_sides=tuple(dict.fromkeys(ob["damping"]["lateral_sides"])))
    rx = d["relaxation"]
    relaxation = None if rx is None else Relaxation(
        duration=float(rx["duration"]),
        damping_time=None if rx["damping_time"] is None else float(rx["damping_time"]))
    ps = d["particle_shifting"]
    shifting = None if ps is None else ParticleShifting(coefficient=float(ps["coefficient"]))
    pk = d["packing"]
    packing = None if pk is None else Packing(iterations=int(pk["iterations"]))
    mr = d["multi_resolution"]
    multi_resolution = None if mr is None else MultiResolution(band_depth=float(mr["band_depth"]),
                                                               ratio=float(mr["ratio"]))
    ph = d["physics"]
    c0_derived = ph["c0"] is None
    physics = Physics(rho0=float(ph["rho0"]), gravity=_v3(ph["gravity"]),
                      c0=float(derive_c0(d) if c0_derived else ph["c0"]),
                      c0_factor=float(ph["c0_factor"]), u_max=float(ph["u_max"]),
                      c0_derived=c0_derived)
    nu = d["numerics"]
    numerics = Numerics(**{k: (v if isinstance(v, str) else float(v)) for k, v in nu.items()})
    run = d["run"]
    snap = run["snapshot_interval"]
    settings = RunSettings(
        t_end=float(run["t_end"]),
        snapshot_interval=float(snapshot_interval(run["t_end"]) if snap is None else snap),
        diagnostics_interval=float(run["diagnostics_interval"]),
        progress_interval_s=float(run["progress_interval_s"]))
    ex = d["extract"]
    extract = ExtractSettings(
        mean_window=None if ex["mean_window"] is None else (float(ex["mean_window"][0]), float(ex["mean_window"][1])),
        cuts=tuple(float(y) for y in ex["cuts"]), spacing=None if ex["spacing"] is None else float(ex["spacing"]))
    return SceneConfig(name=d["name"], description=d["description"], domain=dom, walls=walls,
                       fluid=fluid, physics=physics, numerics=numerics, run=settings,
                       source=source, scale=scale, overrides=applied, bodies=bodies, probes=probes,
                       open_boundaries=open_boundaries, relaxation=relaxation,
                       packing=packing, extract=extract, multi_resolution=multi_resolution,
                       particle_shifting=shifting)


def _body(b: dict, source: Path) -> Body:
    kind = next(k for k in ("box", "wigley", "file") if k in b)
    if kind == "file":
        path = Path(b["file"])
        params = (("path", str(path if path.is_absolute() else (Path(source).parent / path).resolve())),)
    else:
        params = tuple(sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in b[kind].items()))
    es = b["element_size"]
    return Body(b["name"], kind, params, None if es is None else float(es))
