"""Launching ``mpiexec`` from the tests: the venv's MPICH, one numba thread per rank, a hard timeout."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]


def mpiexec() -> str:
    cand = Path(sys.executable).parent / "mpiexec"
    path = str(cand) if cand.exists() else shutil.which("mpiexec")
    if path is None:
        pytest.fail("mpiexec not found: install the MPI extra (pip install -e '.[dev]' brings mpi4py and mpich)")
    return path


def mpi_env(**extra) -> dict:
    env = dict(os.environ)
    # 2 cores: one numba thread per rank (3 ranks already oversubscribe); no inherited launcher state
    env.update(NUMBA_NUM_THREADS="1", PYTHONUNBUFFERED="1")
    for k in list(env):
        if k.startswith(("PMI_", "OMPI_", "HYDRA_")):
            del env[k]
    env.update(extra)
    return env


def run_mpi(n: int, args, timeout: float = 240.0, cwd=None, **env) -> subprocess.CompletedProcess:
    """``mpiexec -n n <args>``; a deadlock fails the test after ``timeout`` seconds instead of hanging CI."""
    cmd = [mpiexec(), "-n", str(n), *[str(a) for a in args]]
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=mpi_env(**env),
                              cwd=cwd or REPO)
    except subprocess.TimeoutExpired as exc:
        pytest.fail(f"{' '.join(cmd)} did not finish in {timeout} s (deadlock?)\nstdout: {exc.stdout}\n"
                    f"stderr: {exc.stderr}")


def relative_differences(a, b) -> dict:
    """Largest differences of two runs' states, per particle id, relative to the state's scale."""
    assert np.array_equal(a["id"], b["id"]), "the two runs hold different particle ids"
    return {
        "x": float(np.abs(a["x"] - b["x"]).max() / np.abs(b["x"]).max()),
        "v": float(np.abs(a["v"] - b["v"]).max() / np.abs(b["v"]).max()),
        "rho": float(np.abs(a["rho"] - b["rho"]).max() / np.abs(b["rho"]).max()),
    }
