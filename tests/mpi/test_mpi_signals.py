"""Failing ranks and Ctrl-C under ``mpiexec``.

* One rank killed with SIGKILL: the launcher (MPICH hydra) ends every rank at once, names the dead
  process and its signal, and exits non-zero -- no rank is left waiting in a collective.
* Ctrl-C (SIGINT to mpiexec, which hydra forwards to every rank): every rank stops at the same step
  (the stop request is agreed over the ranks), rank 0 writes a last checkpoint holding both ranks'
  parts, run.json says 'interrupted', and ``--restart`` continues the run to its end.
(An exception raised on one rank: tests/mpi/test_mpi_cli.py.)
"""
import json
import os
import signal
import subprocess
import time

from mpi_testing import REPO, mpi_env, mpiexec
from solver.checkpoint import checkpoint_paths, read_checkpoint

SCENE = REPO / "config" / "cases" / "dam_break_quasi2d.yaml"
LIMIT_S = 30.0  # a failure must end every rank within this


def _start(out):
    argv = [mpiexec(), "-n", "2", "python", "-m", "shipwave.cli", "run", str(SCENE), "--out", str(out),
            "--scale", "2", "--t-end", "2", "--threads", "1"]
    return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=mpi_env(),
                            cwd=REPO, start_new_session=True)


def _wait_running(proc, out):
    t0 = time.monotonic()
    while not (out / "diagnostics.csv").exists():  # rank 0 wrote the first snapshot: every rank is stepping
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() - t0 < 300, "the run did not start in 300 s"
        time.sleep(0.05)
    time.sleep(1.0)


def _ranks(proc):
    """The rank processes: the children of mpiexec's proxy."""
    kids = lambda pid: [int(p) for p in subprocess.run(["ps", "-o", "pid=", "--ppid", str(pid)],  # noqa: E731
                                                        capture_output=True, text=True).stdout.split()]
    return [r for proxy in kids(proc.pid) for r in kids(proxy)]


def _finish(proc, timeout):
    try:
        return proc.communicate(timeout=timeout)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def test_one_rank_killed_ends_all_ranks_with_the_cause(tmp_path):
    out = tmp_path / "run"
    proc = _start(out)
    _wait_running(proc, out)
    ranks = _ranks(proc)
    assert len(ranks) == 2, ranks
    t0 = time.monotonic()
    os.kill(ranks[1], signal.SIGKILL)
    so, se = _finish(proc, LIMIT_S)
    assert time.monotonic() - t0 < LIMIT_S
    assert proc.returncode != 0
    text = so + se
    assert "BAD TERMINATION" in text and f"PID {ranks[1]}" in text and "signal 9" in text, text[-2000:]
    for pid in ranks:  # no rank left behind
        assert subprocess.run(["ps", "-p", str(pid)], capture_output=True).returncode != 0, pid


def test_ctrl_c_under_mpiexec_stops_every_rank_with_a_last_checkpoint(tmp_path):
    out = tmp_path / "run"
    proc = _start(out)
    _wait_running(proc, out)
    os.kill(proc.pid, signal.SIGINT)
    so, se = _finish(proc, LIMIT_S)
    assert proc.returncode == 130, (proc.returncode, so, se)  # the ranks' exit code for an interrupted run
    assert "stopped by SIGINT" in se and "shipwave run --restart" in se, (so, se)
    rec = json.loads((out / "run.json").read_text())
    assert rec["status"] == "interrupted" and rec["parallel"]["ranks"] == 2
    (ck,) = checkpoint_paths(out)
    t, step, state, run = read_checkpoint(ck)
    assert step == rec["steps"] and len(state["ranks"]) == 2 and run["ranks"] == 2
    assert sum(p["fluid"]["@component"]["id"].size for p in state["ranks"]) == 400
    r = subprocess.run([mpiexec(), "-n", "2", "python", "-m", "shipwave.cli", "run", "--restart", str(out),
                        "--t-end", repr(t + 0.02), "--quiet", "--threads", "1"],
                       capture_output=True, text=True, env=mpi_env(), cwd=REPO, timeout=300)
    assert r.returncode == 0, r.stderr
    rec = json.loads((out / "run.json").read_text())
    assert rec["status"] == "completed" and abs(rec["time_reached"] - (t + 0.02)) < 1e-12
    assert rec["restarts"][-1]["step"] == step
