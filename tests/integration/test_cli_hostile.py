"""Hostile input through the installed ``shipwave`` command (a subprocess each, so the exit status,
stderr and the absence of a traceback are the real ones): exit 2, one paragraph naming the file and
key (or option) and the fix, and the --out folder not created.  Kept to five processes (each imports
numba); the in-process variants are in tests/unit/hostile/."""
from __future__ import annotations

import subprocess

import pytest


def _run(helpers, *argv, timeout=120):
    res = subprocess.run([*helpers.shipwave_command(), *map(str, argv)], capture_output=True, text=True,
                         timeout=timeout, env=helpers.subprocess_env())
    return res.returncode, res.stdout, res.stderr


def _one_paragraph(err):
    body = err.strip()
    return body.startswith("shipwave: ") and "\n" not in body and "Traceback" not in err and "Fix:" in body


def _nan_scene(helpers, tmp_path):
    import re

    text = helpers.CASE.read_text(encoding="utf-8")
    bad, n = re.subn(r"^  dx: 0\.005.*$", "  dx: .nan", text, flags=re.M)
    assert n == 1
    return _write(tmp_path, "nan.yaml", bad)


def _write(tmp_path, name, data):
    p = tmp_path / name
    p.write_bytes(data if isinstance(data, bytes) else data.encode())
    return p


CASES = {
    # id: (scene maker, extra args, out maker, phrases)
    "nan_dx": (_nan_scene, [], None, ["key 'numerics.dx'", "finite", "(line "]),
    "binary_scene": (lambda h, t: _write(t, "bin.yaml", b"name: x\n\x00\x01\x02\x03"), [], None,
                     ["control character U+0000", "line 2, column 1"]),
    "memory_budget": (lambda h, t: h.CASE, ["--set", "numerics.dx=0.0001"], None,
                      ["key 'numerics.dx'", "of memory", "--force"]),
    "out_in_proc": (lambda h, t: h.CASE, ["--scale", "2"], lambda t: "/proc/shipwave_hostile_out",
                    ["option '--out'", "/proc/shipwave_hostile_out"]),
    "out_under_a_file": (lambda h, t: h.CASE, ["--scale", "2"], lambda t: t / "afile" / "run",
                         ["exists and is not a folder"]),
}


@pytest.mark.parametrize("case", list(CASES))
def test_hostile_input_exits_2_with_one_paragraph(helpers, tmp_path, case):
    make_scene, extra, make_out, phrases = CASES[case]
    (tmp_path / "afile").write_text("a regular file")
    scene = make_scene(helpers, tmp_path)
    out = tmp_path / "out" if make_out is None else make_out(tmp_path)
    code, stdout, err = _run(helpers, "run", scene, "--out", out, "--quiet", *extra)
    assert code == 2, (code, stdout, err)
    assert _one_paragraph(err), err
    for p in phrases:
        assert p in err, err
    if make_out is None:
        assert str(scene) in err, err
    import os

    assert not os.path.exists(out)
    assert (tmp_path / "afile").read_text() == "a regular file"
