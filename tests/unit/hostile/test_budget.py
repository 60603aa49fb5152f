"""shipwave.config.budget: a run too large for this machine's memory or disk, or an --out that cannot
be written, is refused before anything is allocated -- naming numerics.dx / --scale,
run.snapshot_interval or --out and the fix -- and --force overrides the estimate."""
from __future__ import annotations

import json
import math

import pytest

from hostile_util import CASE, base_scene, one_paragraph, run_main, write_yaml
from shipwave.config import SceneError, load_scene
from shipwave.config import budget
from shipwave.config.budget import (check_budget, check_out_writable, memory_estimate, output_estimate,
                                    particle_estimate)


def _cfg(tmp_path, scale=1.0, **numerics):
    d = base_scene()
    d.pop("bodies"), d.pop("relaxation"), d.pop("probes")
    d["numerics"].update(numerics)
    return load_scene(write_yaml(tmp_path / "scene.yaml", d), scale=scale)


def test_particles_and_ghosts_of_a_tank(tmp_path):
    cfg = _cfg(tmp_path)  # 20 x 10 x 20 lattice, walls x min/max and z min
    n, ghosts, buf = particle_estimate(cfg)
    assert n == 4000 and buf == 0
    reach = 3 * 1.33 * 1.05 * 0.01  # support 3h x (1 + skin)
    fx, fz = reach / 0.2, reach / 0.2
    assert ghosts == pytest.approx(n * ((1 + 2 * fx) * (1 + fz) - 1), rel=1e-9)


def test_the_quasi2d_ghost_count_matches_the_solver(tmp_path):
    # measured: 1616 ghosts for 400 particles (run.json of the --scale 2 quick run)
    n, ghosts, _ = particle_estimate(load_scene(CASE, scale=2.0))
    assert n == 400 and ghosts == pytest.approx(1616, rel=0.05)


def test_memory_scales_with_the_particle_count(tmp_path):
    a, b = memory_estimate(_cfg(tmp_path)), memory_estimate(_cfg(tmp_path, scale=0.5))
    assert b.n_fluid == 8 * a.n_fluid
    grow = (b.memory_bytes - budget.BYTES_PROCESS) / (a.memory_bytes - budget.BYTES_PROCESS)
    assert 7.0 < grow < 8.0  # fewer ghosts per particle at the finer dx
    wide = memory_estimate(_cfg(tmp_path, h_over_dx=2.0))
    assert wide.bytes_per_particle > a.bytes_per_particle + 1000  # 3.4x the table entries


def test_the_reference_point_gives_the_measured_1033_bytes():
    """docs/performance.md: 1033 B per particle at h/dx 1.33, skin 0.05, 16-bit table, 1.42 rows per particle."""
    entries = budget.TABLE_ENTRIES_REF
    per = (budget.BYTES_FLUID_ROW + 2 * entries + budget.TABLE_ROW_OVERHEAD + 0.42 * budget.BYTES_GHOST_ROW)
    assert per == pytest.approx(1033, rel=0.03)


def test_too_little_memory_names_dx_and_the_fix(tmp_path):
    cfg = _cfg(tmp_path)
    need = memory_estimate(cfg).memory_bytes
    with pytest.raises(SceneError) as info:
        check_budget(cfg, memory=need * 0.5)
    msg = str(info.value)
    assert info.value.key == "numerics.dx" and one_paragraph(msg), msg
    assert "memory" in msg and "--force" in msg and "--scale" in msg
    check_budget(cfg, memory=need * 1.01)  # fits: no error


def test_the_suggested_scale_fits(tmp_path):
    cfg = _cfg(tmp_path, scale=0.25)  # 256000 particles
    memory = budget.BYTES_PROCESS + 0.1 * (memory_estimate(cfg).memory_bytes - budget.BYTES_PROCESS)
    with pytest.raises(SceneError) as info:
        check_budget(cfg, memory=memory)
    msg = str(info.value)
    assert info.value.key == "scale" and "option 'scale'" in msg, msg
    scale = float(msg.split("--scale ")[-1].split(" ")[0])
    assert scale > 0.25
    check_budget(_cfg(tmp_path, scale=scale), memory=memory)  # the advice is enough


def test_too_little_disk_names_the_snapshot_interval(tmp_path):
    cfg = _cfg(tmp_path)
    need = output_estimate(cfg)
    assert need == pytest.approx(21 * 4000 * budget.BYTES_SNAPSHOT)  # t_end 1 s / 0.05 s + the initial one
    with pytest.raises(SceneError) as info:
        check_budget(cfg, out=tmp_path / "out", memory=1e18, disk=need / 2)
    assert info.value.key == "run.snapshot_interval" and "--force" in str(info.value)
    check_budget(cfg, out=tmp_path / "out", memory=1e18, disk=need * 2)


def test_available_memory_is_read():
    avail = budget.available_memory()
    assert avail is None or 1e8 < avail < 1e15


@pytest.mark.parametrize("where", ["/proc/shipwave_out", "/proc/self/x/y", "/sys/shipwave_out", "FILE/run"])
def test_an_out_that_cannot_be_created_is_refused_even_as_root(tmp_path, where):
    (tmp_path / "FILE").write_text("a regular file")
    out = where.replace("FILE", str(tmp_path / "FILE"))
    with pytest.raises(SceneError) as info:
        check_out_writable(out)
    msg = str(info.value)
    assert msg.startswith("Command line, option '--out'") and out in msg and one_paragraph(msg), msg
    import os

    assert not os.path.exists(out)


def test_a_writable_out_is_not_created_by_the_check(tmp_path):
    check_out_writable(tmp_path / "a" / "b")
    assert list(tmp_path.iterdir()) == []


def test_cli_refuses_then_force_runs_and_the_estimate_bounds_the_measured_memory(tmp_path, monkeypatch):
    """In-process ``shipwave run``: with too little memory (patched) exit 2 and no output folder; with
    --force the run completes, and its measured bytes per particle (run.json) is within the estimate."""
    monkeypatch.setattr(budget, "available_memory", lambda: 1e6)
    out = tmp_path / "out"
    argv = ["run", CASE, "--out", out, "--scale", "2", "--t-end", "0.005", "--quiet"]
    code, _, err = run_main(argv)
    assert code == 2 and one_paragraph(err) and "option 'scale'" in err and "--force" in err, err
    assert not out.exists()
    code, _, err = run_main(argv + ["--force"])
    assert code == 0, err
    rec = json.loads((out / "run.json").read_text())
    est = memory_estimate(load_scene(CASE, scale=2.0))
    measured = rec["memory_bytes_per_particle"]
    assert rec["n_particles"] == est.n_fluid
    # conservative, and not by more than 60 % (the estimate adds the snapshot copy the record leaves out)
    assert measured <= est.bytes_per_particle <= 1.6 * measured, (measured, est.bytes_per_particle)
    assert math.isfinite(measured)
