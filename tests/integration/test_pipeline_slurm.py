"""SLURM profile with stub ``sbatch``/``srun``/``sacct``/``squeue`` on PATH: the solver job is submitted
with the declared MPI ranks and threads, and inside the job the solver is launched by ``srun -n <ranks>``
with ``NUMBA_NUM_THREADS`` = threads.

The stub ``sbatch`` records its arguments and runs the ``--wrap`` job script at once (as SLURM would,
on the same machine), the stub ``srun`` records its arguments and environment without starting the
solver (the job then fails for want of outputs, which ``sacct`` reports, so Snakemake stops at once).
"""
import os
import signal
import stat
import subprocess

import pytest

from pipeline_helpers import BIN, REPO, TINY, write_config


SBATCH = r'''#!{python}
import os, shlex, subprocess, sys
d = os.environ["STUB_DIR"]
args = sys.argv[1:]
open(os.path.join(d, "sbatch.args"), "a").write(shlex.join(args) + "\n")
wrap = next(a.split("=", 1)[1] for a in args if a.startswith("--wrap="))
opts = dict(a.lstrip("-").split("=", 1) for a in args if a.startswith("--") and "=" in a and not a.startswith("--wrap"))
env = dict(os.environ, SLURM_JOB_ID="4242", SLURM_NTASKS=opts.get("ntasks", "1"),
           SLURM_CPUS_PER_TASK=opts.get("cpus-per-task", "1"))
with open(os.path.join(d, "job.log"), "w") as log:
    rc = subprocess.call(["bash", "-c", wrap], env=env, stdout=log, stderr=subprocess.STDOUT, timeout=120)
open(os.path.join(d, "job.state"), "w").write("COMPLETED" if rc == 0 else "FAILED")
print("4242")
'''
SRUN = r'''#!/bin/bash
echo "srun $* NUMBA_NUM_THREADS=$NUMBA_NUM_THREADS" >> "$STUB_DIR/srun.log"
'''
SACCT = r'''#!/bin/bash
echo "4242|$(cat "$STUB_DIR/job.state" 2>/dev/null || echo RUNNING)"
'''
ACCOUNT = "#!/bin/bash\necho testaccount\n"
QUIET = "#!/bin/bash\nexit 0\n"


def _stub(path, text):
    path.write_text(text)
    path.chmod(path.stat().st_mode | stat.S_IXUSR)


def test_solver_job_submitted_with_ranks_and_threads(tmp_path):
    stubs = tmp_path / "bin"
    stubs.mkdir()
    import sys

    _stub(stubs / "sbatch", SBATCH.format(python=sys.executable))
    _stub(stubs / "srun", SRUN)
    _stub(stubs / "sacct", SACCT)
    for name in ("sacctmgr", "sshare"):
        _stub(stubs / name, ACCOUNT)
    for name in ("scontrol", "squeue", "sinfo", "scancel"):
        _stub(stubs / name, QUIET)
    profile = tmp_path / "profile"
    profile.mkdir()
    text = (REPO / "profiles" / "slurm" / "profile.yaml").read_text()
    assert 'slurm_account: "CHANGE_ME_account"' in text  # the shipped placeholder
    # inside a job Snakemake caps threads at the cores of the node (here the 2 of this machine), so the
    # test declares 2 threads per rank instead of the profile's 4
    text = text.replace("run: 4", "run: 2").replace("run_probes: 4", "run_probes: 2")
    text = text.replace("cpus_per_task: 4", "cpus_per_task: 2").replace("--cpus-per-task=4", "--cpus-per-task=2")
    assert "4" not in "".join(ln for ln in text.splitlines() if "cpus" in ln or ln.strip().startswith("run"))
    (profile / "profile.yaml").write_text(text.replace("CHANGE_ME_account", "testaccount")
                                          .replace("CHANGE_ME_partition", "testpartition"))
    cfg = write_config(tmp_path / "c.yaml", TINY)
    env = dict(os.environ, STUB_DIR=str(tmp_path), PATH=f"{stubs}{os.pathsep}{BIN}{os.pathsep}{os.environ['PATH']}")
    cmd = [str(BIN / "snakemake"), "-s", str(REPO / "Snakefile"), "--directory", str(tmp_path), "--configfile",
           str(cfg), "--profile", str(profile), "--retries", "0", "--latency-wait", "1",
           "--slurm-init-seconds-before-status-checks", "1", "--seconds-between-status-checks", "1",
           "results/hydrostatic_tank/4/run/run.json"]
    proc = subprocess.Popen(cmd, env=env, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=150)
    except subprocess.TimeoutExpired:  # Snakemake ignores SIGTERM while polling: end our own process group
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        pytest.fail("snakemake did not finish with the stub SLURM:\n" + out[-3000:])
    sbatch = (tmp_path / "sbatch.args").read_text().splitlines()
    assert len(sbatch) == 1, out[-3000:]
    line = sbatch[0]
    for flag in ("--ntasks=2", "--cpus-per-task=2", "-A testaccount", "-p testpartition", "-t 720",
                 "--mem-per-cpu 1800"):
        assert flag in line, line
    srun = (tmp_path / "srun.log").read_text().splitlines()
    assert len(srun) == 1, (tmp_path / "job.log").read_text()[-3000:]
    assert srun[0].startswith("srun --cpus-per-task=2 -n 2 shipwave run ")
    assert "--threads 2" in srun[0] and srun[0].endswith("NUMBA_NUM_THREADS=2")
    # the stub srun produced no outputs, so the job failed and Snakemake said so instead of hanging
    assert proc.returncode != 0 and (tmp_path / "job.state").read_text() == "FAILED"
