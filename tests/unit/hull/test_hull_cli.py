"""``shipwave hull`` end to end: files written, preview, element size from a scene, lazy trimesh."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from shipwave.hull import read_elements

from hull_testutil import run_cli

REPO = Path(__file__).resolve().parents[3]


def test_wigley_with_preview(tmp_path):
    out, png = tmp_path / "wigley.h5", tmp_path / "wigley.png"
    code, stdout, err = run_cli("--wigley", "--element-size", 0.03, "--out", out, "--preview", png)
    assert code == 0, err
    assert "volume" in stdout and "Cb 0.4" in stdout and str(out) in stdout
    el = read_elements(out)
    assert el.attrs["kind"] == "wigley" and el.attrs["element_size_target"] == 0.03
    assert json.loads(el.attrs["options"])["wigley"] is True
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000  # a real picture, not a stub
    assert sorted(p.name for p in tmp_path.iterdir()) == ["wigley.h5", "wigley.png"]  # no temporaries


def test_element_size_from_scene(tmp_path):
    scene = REPO / "config" / "cases" / "hydrostatic_tank.yaml"
    from shipwave.config import load_scene

    h = load_scene(scene, scale=3.0).numerics.h
    code, _, err = run_cli("--wigley", "--scene", scene, "--scene-scale", 3, "--out", tmp_path / "w.h5")
    assert code == 0, err
    el = read_elements(tmp_path / "w.h5")
    assert el.attrs["element_size_target"] == pytest.approx(0.5 * h, rel=1e-12)
    assert el.attrs["element_size_max"] <= 0.5 * h
    assert json.loads(el.attrs["options"])["element_size_from_scene"]["h"] == pytest.approx(h)


def test_ruled_wall_cli(tmp_path):
    code, stdout, err = run_cli("--ruled", "--ruled-length", 4, "--element-size", 0.4, "--out", tmp_path / "r.h5",
                                "--preview", tmp_path / "r.png")
    assert code == 0, err
    assert "not computed: open sheet" in stdout
    el = read_elements(tmp_path / "r.h5")
    assert el.attrs["ruled_length"] == 4.0 and (el.normal[:, 1] > 0).all()


def test_import_does_not_load_trimesh_and_module_entry_point(tmp_path):
    code = ("import sys, shipwave.cli, shipwave.hull, shipwave.hull.cli; "
            "shipwave.cli._parser(); assert 'trimesh' not in sys.modules, 'trimesh imported eagerly'")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=REPO, timeout=120)
    res = subprocess.run([sys.executable, "-m", "shipwave.hull.cli", "--box", "0", "0", "-1", "1", "1", "1",
                          "--element-size", "0.5", "--out", str(tmp_path / "b.h5")],
                         cwd=REPO, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert read_elements(tmp_path / "b.h5").attrs["displaced_volume"] == pytest.approx(1.0, rel=1e-12)
    res = subprocess.run([sys.executable, "-m", "shipwave.hull.cli", "missing.stl", "--element-size", "0.5",
                          "--out", str(tmp_path / "m.h5")], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and "Traceback" not in res.stderr and "does not exist" in res.stderr
