"""Checkpoint/restart: ``shipwave run --checkpoint-interval DT`` and ``shipwave run --restart DIR``.

The contract: a run restarted from one of its checkpoints ends **bit-identical** to the run that
went on uninterrupted -- every snapshot array, diagnostics.csv and probes.csv byte for byte.  Each
scenario runs once with checkpoints to the end (the reference), then a copy of its folder loses the
newest checkpoint (and so must continue from the older one) and is restarted.  Scenarios: a closed
dam break; the ship scene (open channel with both buffers, damping zones, a hull of surface
elements, packing) with a wave gauge and a pressure probe.  A run killed with SIGKILL restarts
from the newest checkpoint on disk and ends as the uninterrupted run.  Damaged checkpoints, an
edited scene, a too-early --t-end and misuse of the options end with exit 2 and one paragraph.
"""
import json
import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from solver.checkpoint import checkpoint_paths, read_checkpoint

ROOT = Path(__file__).resolve().parents[2]
DAM = ROOT / "config" / "cases" / "dam_break_quasi2d.yaml"
SHIP = ROOT / "config" / "cases" / "wigley_fn0.316.yaml"
SHIP_ARGS = ["--scale", "4", "--t-end", "0.4", "--checkpoint-interval", "0.15", "--quiet",
             "--set", "probes=[{name: G1, quantity: height, position: [0.3, 0.2, 0.0]}, "
                      "{name: P1, quantity: pressure, position: [0.05, 0.02, -0.03]}]",
             "--set", "run.diagnostics_interval=0.02"]
DAM_ARGS = ["--scale", "2", "--t-end", "0.12", "--checkpoint-interval", "0.04", "--quiet"]


def _same_outputs(a: Path, b: Path) -> None:
    snaps = sorted(p.name for p in (a / "snapshots").glob("particles_*.h5"))
    assert snaps == sorted(p.name for p in (b / "snapshots").glob("particles_*.h5"))
    assert len(snaps) >= 3
    for name in snaps:
        with h5py.File(a / "snapshots" / name) as fa, h5py.File(b / "snapshots" / name) as fb:
            for k, ds in fa.items():
                if isinstance(ds, h5py.Dataset):
                    assert np.array_equal(ds[()], fb[k][()]), (name, k)
            assert fa.attrs["time"] == fb.attrs["time"]
    for table in ("diagnostics.csv", "probes.csv"):
        if (a / table).exists():
            assert (a / table).read_bytes() == (b / table).read_bytes(), table


def _restart_from_older(helpers, ref: Path, tmp: Path, extra=()):
    """Copy ``ref``, drop its newest checkpoint, restart the copy; returns (copy, result, step restarted)."""
    out = tmp / "restarted"
    shutil.copytree(ref, out)
    paths = checkpoint_paths(out)
    assert len(paths) == 2, paths  # the newest two are kept
    paths[-1].unlink()
    step = read_checkpoint(paths[0])[1]
    res = helpers.run_cli(["run", "--restart", out, "--quiet", *extra], out)
    return out, res, step


def _reference(tmp_path_factory, helpers, name, scene, args):
    """The uninterrupted run with checkpoints (one per module and scenario)."""
    out = tmp_path_factory.mktemp(name) / "ref"
    res = helpers.run_cli(["run", scene, "--out", out, *args], out)
    assert res.code == 0, res.stderr
    return out


@pytest.fixture(scope="module")
def dam_reference(tmp_path_factory, helpers):
    return _reference(tmp_path_factory, helpers, "dam", DAM, DAM_ARGS)


@pytest.fixture(scope="module")
def ship_reference(tmp_path_factory, helpers):
    return _reference(tmp_path_factory, helpers, "ship", SHIP, SHIP_ARGS)


def test_closed_scene_restart_is_bit_identical(dam_reference, tmp_path, helpers):
    out, res, step = _restart_from_older(helpers, dam_reference, tmp_path)
    assert res.code == 0, res.stderr
    _same_outputs(dam_reference, out)
    rec = json.loads((out / "run.json").read_text())
    ref = json.loads((dam_reference / "run.json").read_text())
    assert rec["status"] == "completed" and rec["steps"] == ref["steps"]
    assert rec["neighbour_rebuilds"] == ref["neighbour_rebuilds"]
    assert rec["pair_interactions"] == ref["pair_interactions"]
    assert rec["restarts"] == [{"checkpoint": f"checkpoint_{step:08d}.h5", "time": rec["restarts"][0]["time"],
                                "step": step}]


def test_ship_scene_with_probes_restart_is_bit_identical(ship_reference, tmp_path, helpers):
    out, res, _ = _restart_from_older(helpers, ship_reference, tmp_path)
    assert res.code == 0, res.stderr
    _same_outputs(ship_reference, out)
    rec = json.loads((out / "run.json").read_text())
    ref = json.loads((ship_reference / "run.json").read_text())
    for k in ("steps", "created", "deleted", "entered", "left", "mass_in", "mass_out", "n_particles"):
        assert rec.get(k) == ref.get(k), k
    assert rec["packing"] == ref["packing"]  # the start-only record survives the restart


def test_checkpoints_keep_the_newest_two_and_hold_the_state(dam_reference):
    paths = checkpoint_paths(dam_reference)
    assert [p.name for p in paths] == sorted(p.name for p in paths) and len(paths) == 2
    t, step, state, run = read_checkpoint(paths[-1])
    assert 0.08 - 1e-9 <= t < 0.12 and state["step"] == step
    assert state["fluid"]["@component"]["x"].shape == (400, 3)
    assert run["checkpoint_interval"] == 0.04 and run["scene"]["scale"] == 2.0


def test_restart_with_a_later_end_time_continues(dam_reference, tmp_path, helpers):
    out = tmp_path / "longer"
    shutil.copytree(dam_reference, out)
    res = helpers.run_cli(["run", "--restart", out, "--t-end", "0.16", "--quiet"], out)
    assert res.code == 0, res.stderr
    rec = json.loads((out / "run.json").read_text())
    assert rec["status"] == "completed" and rec["time_reached"] == pytest.approx(0.16, abs=1e-12)
    t = helpers.check_diagnostics(out / "diagnostics.csv")["time"]
    assert np.all(np.diff(t) > 0) and t[-1] == pytest.approx(0.16, abs=1e-12)


def test_damaged_newest_checkpoint_falls_back_to_the_previous(dam_reference, tmp_path, helpers):
    out = tmp_path / "damaged"
    shutil.copytree(dam_reference, out)
    newest = checkpoint_paths(out)[-1]
    newest.write_bytes(newest.read_bytes()[:2000])  # truncated
    res = helpers.run_cli(["run", "--restart", out, "--quiet"], out)
    assert res.code == 0, res.stderr
    assert "warning" in res.stderr and newest.name in res.stderr and "previous checkpoint" in res.stderr
    _same_outputs(dam_reference, out)


@pytest.mark.parametrize("damage", ["truncated", "foreign", "none"])
def test_no_usable_checkpoint_is_exit_2_with_one_paragraph(dam_reference, tmp_path, helpers, damage):
    out = tmp_path / "bad"
    shutil.copytree(dam_reference, out)
    for p in checkpoint_paths(out):
        if damage == "truncated":
            p.write_bytes(p.read_bytes()[:500])
        elif damage == "foreign":
            p.unlink()
            with h5py.File(p, "w") as h5:
                h5["data"] = np.arange(3)
        else:
            p.unlink()
    before = sorted(q.name for q in out.rglob("*"))
    res = helpers.run_cli(["run", "--restart", out], out)
    assert res.code == 2
    helpers.assert_no_traceback(res.stderr)
    assert "Fix:" in res.stderr and "checkpoint" in res.stderr
    assert sorted(q.name for q in out.rglob("*")) == before  # nothing written


def test_edited_scene_or_early_end_is_refused(dam_reference, tmp_path, helpers):
    scene = tmp_path / "scene.yaml"
    scene.write_text(DAM.read_text())
    out = tmp_path / "run"
    res = helpers.run_cli(["run", scene, "--out", out, *DAM_ARGS], out)
    assert res.code == 0, res.stderr
    res = helpers.run_cli(["run", "--restart", out, "--t-end", "0.05"], out)
    assert res.code == 2 and "t_end" in res.stderr and "--t-end" in res.stderr
    scene.write_text(DAM.read_text().replace("alpha: 0.01", "alpha: 0.02"))
    assert scene.read_text() != DAM.read_text()
    res = helpers.run_cli(["run", "--restart", out], out)
    assert res.code == 2 and "differs from the scene this run was started with" in res.stderr
    helpers.assert_no_traceback(res.stderr)


@pytest.mark.parametrize("argv", [
    ["run", DAM, "--restart", "X"],
    ["run", "--restart", "X", "--scale", "2"],
    ["run", "--restart", "X", "--set", "run.cfl=1"],
    ["run", DAM],
    ["run", DAM, "--out", "Y", "--checkpoint-interval", "0"],
    ["run", DAM, "--out", "Y", "--checkpoint-interval", "nan"],
])
def test_option_misuse_is_exit_2(argv, tmp_path, helpers, monkeypatch):
    monkeypatch.chdir(tmp_path)
    res = helpers.run_cli(argv)
    assert res.code == 2
    helpers.assert_no_traceback(res.stderr)
    assert not (tmp_path / "Y").exists()


def test_sigkill_then_restart_loses_at_most_one_interval(dam_reference, tmp_path, helpers):
    """A separate process, killed once two checkpoints exist; the restart starts from the newest on
    disk (so at most one interval of work is redone) and ends as the uninterrupted run."""
    out = tmp_path / "killed"
    argv = helpers.shipwave_command() + ["run", str(DAM), "--out", str(out), *DAM_ARGS, "--threads", "1"]
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=tmp_path,
                            env=helpers.subprocess_env(), start_new_session=True)
    t0 = time.monotonic()
    try:
        while len(checkpoint_paths(out)) < 2:
            assert proc.poll() is None, "the run ended before it could be killed: " + proc.stderr.read().decode()
            assert time.monotonic() - t0 < 300, "no two checkpoints after 300 s"
            time.sleep(0.01)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait(timeout=60)
        proc.stderr.close()
    newest = read_checkpoint(checkpoint_paths(out)[-1])[1]
    assert json.loads((out / "run.json").read_text())["status"] == "running"  # killed, not finished
    res = helpers.run_cli(["run", "--restart", out, "--quiet"], out)
    assert res.code == 0, res.stderr
    assert json.loads((out / "run.json").read_text())["restarts"][0]["step"] == newest
    _same_outputs(dam_reference, out)


def test_resume_after_a_workflow_deleted_the_outputs(dam_reference, tmp_path, helpers):
    """A retried cluster job: Snakemake deleted the failed job's declared outputs (run.json,
    diagnostics.csv, particles.xdmf); ``run SCENE --out DIR --resume`` continues from the checkpoint
    and rewrites them as the uninterrupted run's."""
    out = tmp_path / "retried"
    shutil.copytree(dam_reference, out)
    for name in ("run.json", "diagnostics.csv", "particles.xdmf"):
        (out / name).unlink()
    res = helpers.run_cli(["run", DAM, "--out", out, *DAM_ARGS, "--resume"], out)
    assert res.code == 0, res.stderr
    _same_outputs(dam_reference, out)
    assert json.loads((out / "run.json").read_text())["restarts"][0]["step"] == read_checkpoint(
        checkpoint_paths(dam_reference)[-1])[1]
    other = helpers.run_cli(["run", DAM, "--out", out, *DAM_ARGS, "--set", "numerics.alpha=0.05", "--resume"], out)
    # the checkpoints of another scene are not continued: the run starts afresh, said so
    assert other.code == 0 and "another scene" in other.stderr and "starting afresh" in other.stderr
    assert "restarts" not in json.loads((out / "run.json").read_text())


def test_resume_without_checkpoints_starts_the_run(tmp_path, helpers):
    out = tmp_path / "fresh"
    res = helpers.run_cli(["run", DAM, "--out", out, *DAM_ARGS, "--resume"], out)
    assert res.code == 0, res.stderr
    assert "restarts" not in json.loads((out / "run.json").read_text())


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_stop_signal_ends_with_a_last_checkpoint_and_the_restart_continues(dam_reference, tmp_path, helpers, sig):
    """Ctrl-C, or a batch system's SIGTERM at its wall-time limit: the run stops at the next step boundary
    with a checkpoint (none was due: no --checkpoint-interval here), exit 130 and run.json 'interrupted';
    --restart then ends where the uninterrupted run does.  Not bit-identical: the restarted run rebuilds
    its neighbour table at that step, the uninterrupted one did not (summation order only)."""
    out = tmp_path / "stopped"
    argv = helpers.shipwave_command() + ["run", str(DAM), "--out", str(out), "--scale", "2", "--t-end", "0.12",
                                         "--threads", "1"]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path,
                            env=helpers.subprocess_env(), start_new_session=True)
    try:
        t0 = time.monotonic()
        while not (out / "diagnostics.csv").exists():  # written at the first snapshot, t = 0
            assert proc.poll() is None and time.monotonic() - t0 < 300
            time.sleep(0.01)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 130, err
    assert f"stopped by {sig.name}" in err and "shipwave run --restart" in err
    helpers.assert_no_traceback(err)
    rec = json.loads((out / "run.json").read_text())
    assert rec["status"] == "interrupted" and rec["time_reached"] < 0.12
    (ck,) = checkpoint_paths(out)
    assert read_checkpoint(ck)[1] == rec["steps"]
    res = helpers.run_cli(["run", "--restart", out, "--quiet"], out)
    assert res.code == 0, res.stderr
    with h5py.File(sorted((dam_reference / "snapshots").glob("*.h5"))[-1]) as a, \
            h5py.File(sorted((out / "snapshots").glob("*.h5"))[-1]) as b:
        assert a.attrs["time"] == b.attrs["time"]
        ia, ib = np.argsort(a["id"][()]), np.argsort(b["id"][()])
        for k in ("position", "velocity", "density"):
            x, y = a[k][()][ia], b[k][()][ib]
            assert np.abs(x - y).max() <= 1e-12 * np.abs(x).max(), k
