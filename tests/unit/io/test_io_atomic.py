"""Tests for solver.io.atomic: atomic replace semantics and strict JSON."""

import json
import math
import os

import numpy as np
import pytest

from solver.io.atomic import atomic_path, to_jsonable, write_json_atomic, write_text_atomic


def _leftovers(directory):
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


def test_atomic_path_commits_and_removes_temp(tmp_path):
    target = tmp_path / "out.txt"
    with atomic_path(target) as tmp:
        assert tmp.parent == tmp_path
        assert tmp.name.startswith(".") and tmp.name.endswith(".tmp")
        assert not target.exists()  # nothing visible before the commit
        tmp.write_text("hello")
    assert target.read_text() == "hello"
    assert _leftovers(tmp_path) == []


@pytest.mark.parametrize("exc", [RuntimeError, KeyboardInterrupt])
def test_exception_mid_write_keeps_old_file_and_no_temp(tmp_path, exc):
    target = tmp_path / "out.txt"
    target.write_text("old content")
    with pytest.raises(exc):
        with atomic_path(target) as tmp:
            with open(tmp, "w") as fh:
                fh.write("partial new cont")
                fh.flush()
                raise exc("killed mid-write")
    assert target.read_text() == "old content"
    assert _leftovers(tmp_path) == []
    assert sorted(os.listdir(tmp_path)) == ["out.txt"]


def test_write_text_atomic_overwrites_and_sets_normal_permissions(tmp_path):
    target = tmp_path / "a.txt"
    write_text_atomic(target, "one\n")
    write_text_atomic(target, "two\r\n")  # written verbatim
    assert target.read_bytes() == b"two\r\n"
    umask = os.umask(0o022)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


def test_write_json_atomic_strict_and_converts_numpy(tmp_path):
    target = tmp_path / "x.json"
    obj = {"b": np.float64(1.5), "a": np.arange(3), "nan": float("nan"),
           "inf": np.array([1.0, np.inf, -np.inf]), "flag": np.bool_(True),
           "i": np.int8(-3), "nested": ({"x": np.nan},), "path": tmp_path}
    write_json_atomic(target, obj)
    text = target.read_text()

    def reject(token):  # strict parse: NaN/Infinity tokens are not JSON
        raise AssertionError(f"non-standard JSON constant {token}")

    data = json.loads(text, parse_constant=reject)
    assert list(data) == list(obj)  # key order kept (sort_keys off)
    assert data["b"] == 1.5 and data["a"] == [0, 1, 2] and data["nan"] is None
    assert data["inf"] == [1.0, None, None] and data["flag"] is True and data["i"] == -3
    assert data["nested"] == [{"x": None}] and data["path"] == str(tmp_path)
    assert text.startswith('{\n  "b"')  # indent=2


def test_write_json_atomic_unserialisable_keeps_old_file(tmp_path):
    target = tmp_path / "x.json"
    write_json_atomic(target, {"ok": 1})
    with pytest.raises(TypeError):
        write_json_atomic(target, {"bad": object()})
    assert json.loads(target.read_text()) == {"ok": 1}
    assert _leftovers(tmp_path) == []


def test_to_jsonable_scalars():
    assert to_jsonable(np.float32(0.5)) == 0.5
    assert to_jsonable(math.inf) is None
    assert to_jsonable({1: "a"}) == {"1": "a"}
