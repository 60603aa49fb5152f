"""Property-based fuzzing (Hypothesis) of the two readers of user files.

* the scene loader: random mutations of a valid scene (wrong types, non-finite and huge numbers,
  deleted required keys, unknown keys, replaced sections) either load or raise SceneError naming a
  key -- never another exception;
* the hull reader: random bytes, truncated copies and dataset-level damage of a valid hull file raise
  HullError -- never another exception, never a silently wrong body.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import h5py
import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from hostile_util import BASE, base_scene, write_yaml
from shipwave.config import SceneError, load_scene
from shipwave.config.errors import printable

# derandomize: the same 500 examples on every run, so CI is repeatable (a new find is a test to add, not a flake)
FUZZ = settings(max_examples=500, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
WORK = Path(tempfile.mkdtemp(prefix="shipwave-fuzz-"))

# ------------------------------------------------------------------ scene loader
scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([float("nan"), float("inf"), float("-inf"), 0.0, -0.0, -1.0, 1e-300, 1e300, 1e-9, 1e30]),
    st.integers(min_value=-10 ** 20, max_value=10 ** 20), st.just(10 ** 400), st.just(-(10 ** 400)),
    st.booleans(), st.none(),
    st.text(max_size=12), st.sampled_from(["gaussian", "x", "min", "0.01", "", "null", ".nan"]),
)
values = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                       st.dictionaries(st.text(max_size=6), inner, max_size=3)),
                      max_leaves=8)


def _paths(node, path=()):
    yield path
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, path + (i,))


PATHS = [p for p in _paths(BASE) if p]
mutation = st.tuples(st.sampled_from(["set", "delete", "unknown"]), st.sampled_from(PATHS), values,
                     st.text(min_size=1, max_size=8))


def _apply(d, op, path, value, name):
    parent = d
    for part in path[:-1]:
        if isinstance(parent, dict) and part in parent:
            parent = parent[part]
        elif isinstance(parent, list) and isinstance(part, int) and part < len(parent):
            parent = parent[part]
        else:
            return  # an earlier mutation removed or replaced this branch
    leaf = path[-1]
    if isinstance(parent, dict):
        if op == "set":
            parent[leaf] = value
        elif op == "delete":
            parent.pop(leaf, None)
        else:
            parent[name] = value
    elif isinstance(parent, list) and isinstance(leaf, int) and leaf < len(parent):
        if op == "delete":
            del parent[leaf]
        else:
            parent[leaf] = value


@FUZZ
@given(st.lists(mutation, min_size=1, max_size=4))
def test_scene_loader_loads_or_names_the_key(mutations):
    d = base_scene()
    for m in mutations:
        _apply(d, *m)
    path = write_yaml(WORK / "fuzz_scene.yaml", d)
    try:
        cfg = load_scene(path)
    except SceneError as err:
        msg = str(err)
        assert err.key is not None, msg
        assert f"'{printable(err.key)}'" in msg and str(path) in msg and "Fix:" in msg and "\n" not in msg, msg
    else:
        assert cfg.numerics.dx > 0 and np.isfinite(cfg.run.t_end)


# ------------------------------------------------------------------ hull reader
def _valid_hull() -> bytes:
    from shipwave.hull import make_body, write_elements

    p = write_elements(WORK / "valid_hull.h5", make_body("box", lo=(0, 0, -0.5), hi=(1, 0.6, 0.25), element_size=0.3))
    return p.read_bytes()


VALID = _valid_hull()
DATASETS = ["elements/centroid", "elements/area", "elements/normal", "mesh/vertices", "mesh/faces"]
ATTRS = ["format", "format_version", "n_elements", "closed"]


def _read(path):
    from shipwave.hull import HullError, read_elements

    try:
        el = read_elements(path)
    except HullError as err:
        msg = str(err)
        assert msg.startswith(f"Hull elements file {path}") and "Fix:" in msg and "\n" not in msg, msg
        return None
    return el


@FUZZ
@given(st.one_of(st.binary(max_size=4096), st.integers(0, len(VALID) - 1).map(lambda n: VALID[:n]),
                 st.binary(min_size=1, max_size=64).map(lambda b: b + VALID[len(b):])))  # damaged header
def test_hull_reader_refuses_random_and_truncated_bytes(data):
    path = WORK / "fuzz_hull.h5"
    path.write_bytes(data)
    el = _read(path)
    assert el is None or data == VALID  # a damaged or foreign file is never read as a body


arrays = st.one_of(
    st.tuples(st.sampled_from([(0,), (3,), (12,), (12, 3), (12, 2), (3, 3), (13, 3), (12, 3, 1)]),
              st.sampled_from(["f8", "i8", "f4", "u1"]),
              st.sampled_from(["zeros", "ones", "nan", "inf", "huge", "random", "negative"])),
    st.none())


@settings(max_examples=500, deadline=None, derandomize=True)
@given(st.sampled_from(DATASETS), arrays, st.sampled_from(ATTRS + [None]), scalars)
def test_hull_reader_refuses_damaged_datasets_or_reads_a_sane_body(name, array, attr, attr_value):
    path = WORK / "fuzz_hull_ds.h5"
    path.write_bytes(VALID)
    with h5py.File(path, "a") as h:
        n = h["elements/area"].shape[0]
        del h[name]
        if array is not None:
            shape, dtype, fill = array
            shape = tuple(n if s == 12 else s for s in shape)
            a = {"zeros": np.zeros(shape), "ones": np.ones(shape), "nan": np.full(shape, np.nan),
                 "inf": np.full(shape, np.inf), "huge": np.full(shape, 1e300),
                 "random": np.random.default_rng(0).random(shape), "negative": -np.ones(shape)}[fill]
            with np.errstate(invalid="ignore", over="ignore"):
                h[name] = a.astype(dtype)
        if attr is not None:
            if attr_value is None:
                del h.attrs[attr]
            elif isinstance(attr_value, int) and abs(attr_value) > 2 ** 62:
                h.attrs[attr] = str(attr_value)
            else:
                # h5py cannot store a string with an embedded NUL at all: no file can hold one to read back
                assume(not (isinstance(attr_value, str) and "\x00" in attr_value))
                h.attrs[attr] = attr_value
    el = _read(path)
    if el is not None:  # whatever was accepted is a usable body
        assert el.n > 0 and np.isfinite(el.centroid).all() and (el.area > 0).all()
        assert el.faces.min() >= 0 and el.faces.max() < len(el.vertices)
        assert np.allclose(np.linalg.norm(el.normal, axis=1), 1.0, atol=1e-6)
