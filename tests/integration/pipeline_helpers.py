"""Helpers of the Snakemake pipeline tests: run snakemake on the repository's Snakefile in a scratch folder."""
import os
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent

#: the tiny campaign: two cases, a few hundredths of a simulated second at dx = 0.02-0.04 m
TINY = {
    "solver": {"threads": 1},
    "cases": {
        "hydrostatic_tank": {"scene": "config/cases/hydrostatic_tank.yaml", "scales": [4],
                             "set": {"run.t_end": 0.05, "run.snapshot_interval": 0.025},
                             "compare": {"still_water": {"kind": "hydrostatic", "depth": 0.2}}},
        "dam_break_quasi2d": {"scene": "config/cases/dam_break_quasi2d.yaml", "scales": [4],
                              "set": {"run.t_end": 0.04, "run.snapshot_interval": 0.01},
                              "extract": {"probes": {"p": [0.05, 0.01]}, "cuts": [0.01]},
                              "compare": {"front": {"kind": "front", "column_width": 0.1}}},
        "spheric_test2": {"enabled": False, "scene": "config/cases/spheric_test2.yaml",
                          "pending_reason": "not in the repository yet"},
    },
}


def write_config(path, cfg):
    Path(path).write_text(yaml.safe_dump(cfg, sort_keys=False))
    return Path(path)


def snakemake(workdir, *args, config=None, env=None, timeout=600):
    """Run snakemake (this interpreter's) on the repository Snakefile with ``workdir`` as working folder."""
    cmd = [str(BIN / "snakemake"), "-s", str(REPO / "Snakefile"), "--directory", str(workdir)]
    if config is not None:
        cmd += ["--configfile", str(config)]
    e = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}", **(env or {}))
    return subprocess.run(cmd + list(args), capture_output=True, text=True, timeout=timeout, env=e, cwd=workdir)


def planned_jobs(stdout):
    """(rule, wildcards string) of every job of a dry run's output."""
    jobs, rule = [], None
    for line in stdout.splitlines():
        s = line.strip()
        if s.startswith(("rule ", "localrule ")) and s.endswith(":"):
            rule = s.split()[1].rstrip(":")
            jobs.append([rule, ""])
        elif s.startswith("wildcards:") and jobs:
            jobs[-1][1] = s.split(":", 1)[1].strip()
    return [tuple(j) for j in jobs]
