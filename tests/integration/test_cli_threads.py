"""``--threads`` outside 1..NUMBA_NUM_THREADS: a clear error naming the allowed range, no traceback.

The check happens before the scene is loaded, so nothing is compiled and the
output folder is not created.
"""
import subprocess

import numba
import pytest


def _allowed():
    return f"1..{numba.config.NUMBA_NUM_THREADS}"


@pytest.mark.parametrize("n", [99, 0, -1, numba.config.NUMBA_NUM_THREADS + 1])
def test_bad_threads_in_process(helpers, capsys, tmp_path, n):
    out = tmp_path / "out"
    before = numba.get_num_threads()
    res = helpers.run_cli_capsys(helpers.quick_run_args(out, 0.01) + ["--threads", str(n)], capsys)
    assert res.code != 0
    helpers.assert_no_traceback(res.stdout, res.stderr)
    assert f"--threads {n}" in res.stderr
    assert _allowed() in res.stderr, res.stderr
    assert "NUMBA_NUM_THREADS" in res.stderr  # says how to allow more
    assert not out.exists()
    assert numba.get_num_threads() == before  # the thread count of this process is untouched


def test_bad_threads_subprocess(helpers, tmp_path):
    """The real process: exit status, stderr text, nothing on stdout, no traceback."""
    out = tmp_path / "out"
    argv = helpers.shipwave_command() + helpers.quick_run_args(out, 0.01) + ["--threads", "99"]
    proc = subprocess.run(argv, capture_output=True, text=True, timeout=120, cwd=tmp_path,
                          env=helpers.subprocess_env())
    assert proc.returncode != 0
    helpers.assert_no_traceback(proc.stdout, proc.stderr)
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("shipwave: --threads 99 is not possible here")
    assert _allowed() in lines[0]
    assert not out.exists()


def test_bad_threads_exit_code_is_the_bad_input_code(helpers, capsys, tmp_path):
    res = helpers.run_cli_capsys(helpers.quick_run_args(tmp_path / "o", 0.01) + ["--threads", "99"],
                                 capsys)
    assert res.code == 2


def test_threads_must_be_an_integer(helpers, capsys, tmp_path):
    res = helpers.run_cli_capsys(helpers.quick_run_args(tmp_path / "o", 0.01) + ["--threads", "2.5"],
                                 capsys)
    assert res.code == 2  # argparse
    helpers.assert_no_traceback(res.stderr)
    assert "--threads" in res.stderr and "invalid int value" in res.stderr
