"""End to end: a tiny campaign through every stage; re-running does nothing; a numerics change
re-runs only that case's chain.

Two cases (hydrostatic tank, 125 particles; quasi-2D dam break, 50 particles) for a few hundredths
of a simulated second: seconds of solver time, most of the ~40 s is numba compilation in each process.
"""
import json

import pytest
import xarray as xr
import yaml

from pipeline_helpers import BIN, TINY, planned_jobs, snakemake, write_config



@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    work = tmp_path_factory.mktemp("campaign")
    cfg = write_config(work / "tiny.yaml", TINY)
    res = snakemake(work, "-c2", config=cfg)
    assert res.returncode == 0, (res.stdout + res.stderr)[-4000:]
    return work, cfg


def test_every_stage_output_exists_and_parses(campaign):
    work, _ = campaign
    for case in ("hydrostatic_tank", "dam_break_quasi2d"):
        base = work / "results" / case / "4"
        rec = json.loads((base / "run" / "run.json").read_text())
        assert rec["status"] == "completed" and rec["provenance"]["argv"][-1] == "--quiet"
        assert "--threads" in rec["provenance"]["argv"]
        for name in ("grid", "mean", "cuts", "probes"):
            with xr.open_dataset(base / "extract" / f"eta_{name}.nc", decode_times=False) as ds:
                assert ds.attrs["Conventions"] == "CF-1.11" and "eta" in ds
        bench = (base / "benchmarks" / "run.tsv").read_text().splitlines()
        assert bench[0].split("\t")[0] == "s" and float(bench[1].split("\t")[0]) > 0
        assert (base / "logs" / "run.log").exists()
    hyd = json.loads((work / "results/hydrostatic_tank/4/compare/still_water/metrics.json").read_text())
    # measured 0.0079 (the campaign's own 1 % target) and -0.0005 dx at dx = 0.04 m, t = 0.05 s
    assert hyd["kind"] == "hydrostatic" and abs(hyd["bottom_pressure_rel_error"]) < 0.01
    assert abs(hyd["level_set_error_dx"]) < 0.01
    front = json.loads((work / "results/dam_break_quasi2d/4/compare/front/metrics.json").read_text())
    assert front["kind"] == "front" and len(front["front_t_s"]) == 5
    with xr.open_dataset(work / "results/dam_break_quasi2d/4/extract/eta_probes.nc", decode_times=False) as ds:
        # probe inside the column (x = 0.05 m): the water height starts at 2a = 0.2 m and drops
        assert float(ds.eta.values[0, 0]) == pytest.approx(0.2, abs=0.1 * 0.02)
        assert float(ds.eta.values[0, -1]) < float(ds.eta.values[0, 0])


def test_tables_and_report(campaign):
    work, _ = campaign
    rep = work / "results" / "report"
    summary = (rep / "validation_summary.md").read_text()
    assert "| spheric_test2 | — | not run | not in the repository yet |" in summary
    assert "rms_Z" in summary and "bottom_pressure_rel_error" in summary
    t1 = (rep / "table_I.md").read_text()
    assert "| Break1 | 0.5 | 4 | 12.5 | 0.04 | — | — | — | — | — | not run |" in t1
    assert "| Test7 |" in (rep / "table_III.md").read_text()
    tables = json.loads((rep / "tables.json").read_text())
    rows = tables["tables"]["error_vs_runtime"]["rows"]
    ran = [r for r in rows if r[9] == "benchmark"]
    assert len(ran) == 2 and all(r[10] == 1 and r[11] > 0 for r in ran)  # 1 thread x 1 rank, core-hours
    html = (rep / "report.html").read_text()
    assert html.count("data:image/png;base64") >= 2 and "not run" in html


def test_rerun_with_nothing_changed_runs_nothing(campaign):
    work, cfg = campaign
    res = snakemake(work, "-n", "-c2", config=cfg)
    assert res.returncode == 0
    assert planned_jobs(res.stdout) == [] and "Nothing to be done" in res.stdout + res.stderr


def test_numerics_change_reruns_only_that_case(campaign):
    work, _ = campaign
    changed = yaml.safe_load(yaml.safe_dump(TINY))
    changed["cases"]["dam_break_quasi2d"]["set"]["numerics.cfl"] = 1.0
    res = snakemake(work, "-n", "-c2", config=write_config(work / "changed.yaml", changed))
    assert res.returncode == 0, res.stderr[-3000:]
    jobs = planned_jobs(res.stdout)
    per_case = {(r, w) for r, w in jobs if w}
    assert ("run", "case=dam_break_quasi2d, scale=4") in per_case
    assert {r for r, _ in per_case} == {"run", "extract", "compare"}
    assert not any("hydrostatic_tank" in w for _, w in jobs)
    assert {r for r, w in jobs if not w} == {"tables", "report", "all"}
