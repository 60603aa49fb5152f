"""A ``shipwave run`` killed with SIGKILL leaves no half-written output files.

Every output goes through solver.io.atomic (hidden temporary file in the same
folder, fsync, os.replace), so after a SIGKILL the only acceptable leftovers
are hidden ``.<name>.<random>.tmp`` files; every visible file must be
complete: all HDF5 snapshots open, run.json parses (status still
"running"), diagnostics.csv parses, the XDMF index parses and refers only to
complete snapshots.

A separate process is essential here.  The run writes a snapshot every
simulated millisecond so that the kill is likely to land while files are
being written.
"""
import os
import random
import signal
import subprocess
import time

import h5py
import pytest

POLL_LIMIT_S = 120.0
MIN_SNAPSHOTS = 3


def _visible_snapshots(out):
    d = out / "snapshots"
    return sorted(d.glob("particles_*.h5")) if d.is_dir() else []


def _start_and_kill(helpers, base, min_snapshots=MIN_SNAPSHOTS, extra_delay_s=0.0):
    """Start a long run in a subprocess, SIGKILL it once ``min_snapshots`` exist (+ a delay)."""
    out = base / "run"
    argv = helpers.shipwave_command() + helpers.quick_run_args(
        out, 1.0, "run.snapshot_interval=0.001") + ["--threads", "1"]
    log_out, log_err = open(base / "stdout.txt", "w"), open(base / "stderr.txt", "w")
    proc = subprocess.Popen(argv, stdout=log_out, stderr=log_err, cwd=base,
                            env=helpers.subprocess_env(), start_new_session=True)
    t0 = time.monotonic()
    try:
        while len(_visible_snapshots(out)) < min_snapshots:
            if proc.poll() is not None:
                log_err.flush()
                pytest.fail(f"run ended by itself (exit {proc.returncode}) before it could be killed:\n"
                            + (base / "stderr.txt").read_text())
            if time.monotonic() - t0 > POLL_LIMIT_S:
                pytest.fail(f"no {min_snapshots} snapshots after {POLL_LIMIT_S} s")
            time.sleep(0.02)
        # right after a snapshot file appears the writer rewrites the XDMF index and diagnostics.csv
        if extra_delay_s > 0:
            time.sleep(extra_delay_s)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:  # only our own child, by its pid
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait(timeout=60)
        log_out.close()
        log_err.close()
    assert proc.returncode == -signal.SIGKILL, proc.returncode
    return out, proc.pid, time.monotonic() - t0


@pytest.fixture(scope="module")
def killed_run(tmp_path_factory, helpers):
    return _start_and_kill(helpers, tmp_path_factory.mktemp("killed"))


# ---------------------------------------------------------------- checks (shared by both tests)
def _check_temp_files(out, helpers):
    leftovers = helpers.tmp_files(out)
    bad = [p for p in leftovers if not helpers.is_temp_name(p)]
    assert bad == [], f"visible temporary files: {bad}"
    # nothing else half-written under a visible name: every visible file is an expected output
    visible = sorted(p.relative_to(out).as_posix() for p in out.rglob("*")
                     if p.is_file() and not p.name.startswith("."))
    allowed = {"run.json", "diagnostics.csv", "particles.xdmf"}
    unexpected = [v for v in visible if v not in allowed
                  and not (v.startswith("snapshots/particles_") and v.endswith(".h5"))]
    assert unexpected == [], unexpected
    return leftovers


def _check_snapshots(out, helpers, min_snapshots):
    files = _visible_snapshots(out)
    assert len(files) >= min_snapshots
    snaps = []
    for f in files:
        with h5py.File(f, "r") as h5:  # opens: not truncated
            assert set(helpers.SNAPSHOT_FIELDS) <= set(h5)
        snaps.append(helpers.check_snapshot(f, n=400))
    return snaps


def _check_run_json(out, pid, helpers):
    rec = helpers.load_json_strict(out / "run.json")
    assert rec["status"] == "running"  # the process never got to write its final status
    assert rec["provenance"]["pid"] == pid
    assert rec["t_end"] == 1.0
    assert "updated" in rec


def _check_diagnostics(out, helpers, snaps):
    d = helpers.check_diagnostics(out / "diagnostics.csv")
    # flushed with every snapshot, so it reaches at least the second-to-last snapshot written
    assert d["step"][-1] >= snaps[-2]["step"]
    assert d["mass"].max() / d["mass"].min() - 1 <= 1e-12


def _check_xdmf(out, helpers):
    grids = helpers.check_xdmf(out / "particles.xdmf", expect_name="particles")
    files = [f.resolve() for f in _visible_snapshots(out)]
    # the index is rewritten after each snapshot, so it lists all of them or all but the newest
    listed = [g.h5 for g in grids]
    assert listed in (files, files[:-1]), (listed, files)
    assert len(listed) >= 1


# ---------------------------------------------------------------- tests
def test_only_hidden_temp_files_may_remain(killed_run, helpers):
    out, _, _ = killed_run
    _check_temp_files(out, helpers)


def test_every_snapshot_complete(killed_run, helpers):
    out, _, _ = killed_run
    _check_snapshots(out, helpers, MIN_SNAPSHOTS)


def test_run_json_parses_and_says_running(killed_run, helpers):
    out, pid, _ = killed_run
    _check_run_json(out, pid, helpers)


def test_diagnostics_parse(killed_run, helpers):
    out, _, _ = killed_run
    _check_diagnostics(out, helpers, _check_snapshots(out, helpers, MIN_SNAPSHOTS))


def test_xdmf_parses_and_refers_to_complete_snapshots(killed_run, helpers):
    out, _, _ = killed_run
    _check_xdmf(out, helpers)


@pytest.mark.slow
def test_repeated_kills_at_random_moments(tmp_path, helpers):
    """Kill four more runs at random moments after their second snapshot; all checks must hold."""
    rng = random.Random(20240607)
    for k in range(4):
        base = tmp_path / f"kill{k}"
        base.mkdir()
        out, pid, _ = _start_and_kill(helpers, base, min_snapshots=2,
                                      extra_delay_s=rng.uniform(0.0, 1.5))
        _check_temp_files(out, helpers)
        snaps = _check_snapshots(out, helpers, 2)
        _check_run_json(out, pid, helpers)
        _check_diagnostics(out, helpers, snaps)
        _check_xdmf(out, helpers)
