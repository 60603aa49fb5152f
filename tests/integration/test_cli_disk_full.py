"""An output that cannot be written during a run (a full disk): one paragraph, exit 3, no traceback, and
the files already written stay complete (atomic writes); with checkpoints the run can be continued.

The full disk is simulated: the atomic writer raises ENOSPC once the run has written some files, as
``os.write`` does on a full file system."""
import errno
import json
from pathlib import Path

import pytest

import solver.checkpoint as checkpoint
import solver.io.atomic as atomic
import solver.io.snapshot as snapshot

CASE = Path(__file__).resolve().parents[2] / "config" / "cases" / "dam_break_quasi2d.yaml"
ARGS = ["--scale", "2", "--t-end", "0.12", "--set", "run.snapshot_interval=0.01", "--quiet"]


def _fill_disk_after(monkeypatch, n_files, every_file=False):
    """Writes through solver.io.atomic fail with ENOSPC after ``n_files`` successful ones (snapshots only,
    or every file when ``every_file``)."""
    real = atomic.atomic_path
    count = {"n": 0}

    def failing(path):
        p = Path(path)
        if every_file or p.suffix == ".h5":
            count["n"] += 1
            if count["n"] > n_files:
                raise OSError(errno.ENOSPC, "No space left on device", str(p))
        return real(path)

    for mod in (atomic, snapshot, checkpoint):  # the modules that hold a reference to atomic_path
        monkeypatch.setattr(mod, "atomic_path", failing)


@pytest.mark.parametrize("every_file", [False, True])
def test_disk_full_during_the_run_is_exit_3_with_one_paragraph(tmp_path, helpers, monkeypatch, every_file):
    out = tmp_path / "run"
    _fill_disk_after(monkeypatch, 4, every_file)
    res = helpers.run_cli(["run", CASE, "--out", out, *ARGS, "--checkpoint-interval", "0.02"], out)
    assert res.code == 3, res.stderr
    helpers.assert_no_traceback(res.stderr)
    assert "No space left on device" in res.stderr and "Fix: free disk space" in res.stderr
    for h5 in (out / "snapshots").glob("*.h5"):  # what was written is complete
        helpers.check_snapshot(h5)
    if not every_file:  # run.json could still be written: it says what happened
        rec = json.loads((out / "run.json").read_text())
        assert rec["status"] == "failed" and "No space left on device" in rec["error"]
        assert "shipwave run --restart" in rec["error"]  # a checkpoint was written before the disk filled
    monkeypatch.undo()
    if not every_file:
        res = helpers.run_cli(["run", "--restart", out, "--quiet"], out)  # space freed: continue
        assert res.code == 0, res.stderr
        assert json.loads((out / "run.json").read_text())["status"] == "completed"
