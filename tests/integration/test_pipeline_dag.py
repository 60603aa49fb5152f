"""The workflow resolves (dry runs), is lint-clean, validates its config and works with the SLURM profile."""

import pytest
import yaml

from pipeline_helpers import REPO, TINY, planned_jobs, snakemake, write_config



def test_default_campaign_dag_resolves(tmp_path):
    res = snakemake(tmp_path, "-n", "-c2", "--configfile", str(REPO / "config" / "config.yaml"))
    assert res.returncode == 0, res.stderr[-3000:]
    jobs = planned_jobs(res.stdout)
    rules = [r for r, _ in jobs]
    cfg = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    n_runs = sum(len(c.get("scales", [1])) for c in cfg["cases"].values() if c.get("enabled", True))
    assert rules.count("run") + rules.count("run_probes") == n_runs
    assert rules.count("extract") == n_runs
    assert {"compare", "tables", "report", "all"} <= set(rules)
    assert not any("spheric_test2" in w for _, w in jobs)  # disabled: a "not run" row, no job


def test_lint_is_clean():
    res = snakemake(REPO, "--lint")
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    assert "Congratulations" in res.stdout + res.stderr


def test_solver_job_declares_threads_and_ranks(tmp_path):
    cfg = yaml.safe_load(yaml.safe_dump(TINY))
    cfg["cases"]["hydrostatic_tank"]["mpi_tasks"] = 3
    cfg["cases"]["hydrostatic_tank"]["threads"] = 2
    res = snakemake(tmp_path, "-n", "-c4", "-p", "results/hydrostatic_tank/4/run/run.json",
                    config=write_config(tmp_path / "c.yaml", cfg))
    assert res.returncode == 0, res.stderr[-3000:]
    assert "NUMBA_NUM_THREADS=2 mpiexec -n 3 shipwave run" in res.stdout
    assert "--threads 2" in res.stdout and "tasks=3" in res.stdout and "mpi_slots=6" in res.stdout


def test_solver_job_checkpoints_and_resumes(tmp_path):
    """A case's checkpoint_interval reaches shipwave run, and every run job resumes (a retried job
    continues from its last checkpoint, tests/integration/test_cli_restart.py)."""
    cfg = yaml.safe_load(yaml.safe_dump(TINY))
    cfg["cases"]["hydrostatic_tank"]["checkpoint_interval"] = 0.25
    res = snakemake(tmp_path, "-n", "-c2", "-p", "results/hydrostatic_tank/4/run/run.json",
                    config=write_config(tmp_path / "c.yaml", cfg))
    assert res.returncode == 0, res.stderr[-3000:]
    assert "--checkpoint-interval 0.25 --resume" in res.stdout


def test_bad_config_is_refused_with_the_key(tmp_path):
    cfg = yaml.safe_load(yaml.safe_dump(TINY))
    cfg["cases"]["hydrostatic_tank"]["scales"] = [-1]
    res = snakemake(tmp_path, "-n", config=write_config(tmp_path / "c.yaml", cfg))
    out = res.stdout + res.stderr
    assert res.returncode != 0 and "key cases.hydrostatic_tank.scales.0" in out and "Fix:" in out
    cfg = yaml.safe_load(yaml.safe_dump(TINY))
    cfg["cases"]["hydrostatic_tank"]["scene"] = "config/cases/nope.yaml"
    res = snakemake(tmp_path, "-n", config=write_config(tmp_path / "c.yaml", cfg))
    out = res.stdout + res.stderr
    assert res.returncode != 0
    assert "cases.hydrostatic_tank.scene" in out and "enabled: false" in out


def test_slurm_profile_dry_run(tmp_path):
    res = snakemake(tmp_path, "--profile", str(REPO / "profiles" / "slurm"), "-n",
                    config=write_config(tmp_path / "c.yaml", TINY))
    assert res.returncode == 0, res.stderr[-3000:]
    assert "srun --cpus-per-task=4 -n 2 shipwave run" in res.stdout


def test_spheric_case_wires_in_run_probes_to_the_series_comparison(tmp_path):
    cfg = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    cfg["cases"] = {"spheric_test2": {**cfg["cases"]["spheric_test2"], "enabled": True}}
    res = snakemake(tmp_path, "-n", "-p", config=write_config(tmp_path / "c.yaml", cfg))
    assert res.returncode == 0, res.stderr[-3000:]
    rules = {r for r, _ in planned_jobs(res.stdout)}
    assert {"run_probes", "extract", "compare"} <= rules and "run" not in rules
    assert "shipwave compare series --sim results/spheric_test2/3/run/probes.csv" in res.stdout
    assert "--mapping " + str(REPO / "config" / "reference" / "spheric_test2.yaml") in res.stdout


def test_shipwave_campaign_command_dry_run(tmp_path, capsys):
    from shipwave.cli import main

    cfg = write_config(tmp_path / "c.yaml", TINY)
    assert main(["campaign", "--directory", str(tmp_path), "--configfile", str(cfg), "--", "-n"]) == 0
    out = capsys.readouterr().out
    assert "--snakefile" in out and str(cfg) in out
    assert not (tmp_path / "results").exists()  # a dry run writes nothing


def _break1_campaign(tmp_path, scale, hulls=None):
    cfg = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    case = {**cfg["cases"]["break1"], "enabled": True, "scales": [scale], "set": {"run.t_end": 0.01}}
    if hulls is not None:
        case["hulls"] = hulls
    cfg["cases"] = {"break1": case}
    return write_config(tmp_path / "c.yaml", cfg)


def test_hull_rule_meshes_the_body_for_each_scale_and_the_run_reads_it(tmp_path):
    from shipwave.hull import read_elements

    cfg = _break1_campaign(tmp_path, 5)
    res = snakemake(tmp_path, "-n", "-p", "-c1", config=cfg)
    assert res.returncode == 0, res.stderr[-3000:]
    assert {"hull", "run"} <= {r for r, _ in planned_jobs(res.stdout)}
    assert ("shipwave hull --ruled --ruled-length 10 --scene " + str(REPO / "config" / "cases" / "break1.yaml")
            + " --scene-scale 5 --out results/break1/5/hull/ruled_wall.h5") in res.stdout
    assert f"--set bodies.0.file={tmp_path.resolve()}/results/break1/5/hull/ruled_wall.h5" in res.stdout
    # the hull job itself (about a second): elements of 0.5 h of the run at scale 5 (h = 1.33 * 0.2 m)
    res = snakemake(tmp_path, "-c1", "results/break1/5/hull/ruled_wall.h5", config=cfg)
    assert res.returncode == 0, res.stderr[-3000:]
    el = read_elements(tmp_path / "results" / "break1" / "5" / "hull" / "ruled_wall.h5")
    h = 1.33 * 0.2
    assert 0.4 * h < el.attrs["element_size_max"] <= 0.5 * h * (1 + 1e-6)


def test_hull_of_a_body_the_scene_does_not_have_is_refused(tmp_path):
    cfg = _break1_campaign(tmp_path, 5, hulls={"keel": {"args": "--ruled"}})
    res = snakemake(tmp_path, "-n", config=cfg)
    out = res.stdout + res.stderr
    assert res.returncode != 0 and "cases.break1.hulls.keel" in out and "ruled_wall" in out and "Fix:" in out


def test_table_I_campaign_chains_hull_run_jet_comparison_and_tables(tmp_path):
    """config/campaigns/table_I.yaml: Break1 at scale 8.3333333333 (the scale as written: 1/3 m, three
    whole layers in H) meshed, run, compared (kind jet, the configured window) and tabulated."""
    res = snakemake(tmp_path, "-n", "-p", "-c2", config=REPO / "config" / "campaigns" / "table_I.yaml")
    assert res.returncode == 0, res.stderr[-3000:]
    jobs = planned_jobs(res.stdout)
    assert {"hull", "run", "compare", "tables", "report"} <= {r for r, _ in jobs}
    assert ("case=break1, scale=8.3333333333, comparison=jet" in [w for r, w in jobs if r == "compare"]), jobs
    assert "--scale 8.3333333333 " in res.stdout
    assert "shipwave compare jet --run results/break1/8.3333333333/run --window 4 5.75 " in res.stdout
    assert "--out results/break1/8.3333333333/compare/jet --case break1" in res.stdout
    assert "--pending " in res.stdout and "break2:" in res.stdout  # Break2 a 'not run' row with its reason
