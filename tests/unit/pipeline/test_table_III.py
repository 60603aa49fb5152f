"""Table III: the seed's columns beside ours at the scale run -- N_part, D/dx, dx/L, t_f sqrt(g/L), our error
(the wave-pattern comparison's primary metric) and wall time; a seed row with no run says so."""
import json

import pytest

from shipwave.report.tables import Campaign, RunEntry, table_III


def test_table_III_beside_the_seed(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    cfg = {"bodies": [{"name": "hull", "wigley": {"length": 1.0, "beam": 0.186, "draft": 0.063}}],
           "physics": {"gravity": [0.0, 0.0, -1.0]}, "run": {"t_end": 5.0}}
    (run / "run.json").write_text(json.dumps({"status": "completed", "n_particles": 35436, "wall_time_s": 3316.0,
                                              "scene": {"dx": 0.02}, "scene_config": cfg}))
    cmp = tmp_path / "metrics.json"
    cmp.write_text(json.dumps({"kind": "wave-pattern", "primary": "kelvin_angle_difference",
                               "summary": [{"metric": "kelvin_angle_difference", "value": -1.25, "unit": "deg"}]}))
    camp = Campaign(runs=[RunEntry("test4", "8", run, None, 1)], compares=[("test4", "8", str(cmp))],
                    pending=[("test6", "needs the multi-resolution layer")])
    title, header, rows = table_III(camp)
    t4 = dict(zip(header, next(r for r in rows if r[0] == "Test4")))
    assert t4["N_part_1e6 [10^6] (seed)"] == 17 and t4["N_part (ours) [10^6]"] == pytest.approx(0.035436)
    assert t4["D/dx (ours)"] == pytest.approx(3.15) and t4["dx/L (ours)"] == pytest.approx(0.02)
    assert t4["t_f sqrt(g/L) (ours)"] == pytest.approx(5.0) and t4["wall time (ours) [s]"] == 3316.0
    assert t4["error (ours)"] == "kelvin_angle_difference = -1.25 deg" and t4["status"] == "scale 8: completed"
    t6 = dict(zip(header, next(r for r in rows if r[0] == "Test6")))
    assert t6["D/dx (ours)"] is None and t6["status"] == "not run: needs the multi-resolution layer"
    t5 = dict(zip(header, next(r for r in rows if r[0] == "Test5")))
    assert t5["status"] == "not run"


def test_wall_time_of_a_resumed_run_adds_up_every_attempt(tmp_path):
    """A job retried from a checkpoint: the benchmark TSV holds only the last attempt, run.json all of them."""
    run, bench = tmp_path / "run", tmp_path / "run.tsv"
    run.mkdir()
    bench.write_text("s\th:m:s\n1200.5\t0:20:00\n")
    record = {"status": "completed", "wall_time_s": 5400.0}
    (run / "run.json").write_text(json.dumps(record))
    assert RunEntry("test5", "8", run, bench, 1).wall_s() == (1200.5, "benchmark")
    record["restarts"] = [{"checkpoint": "checkpoint_00000155.h5", "time": 0.81, "step": 155}]
    (run / "run.json").write_text(json.dumps(record))
    assert RunEntry("test5", "8", run, bench, 1).wall_s() == (5400.0, "run.json (all attempts)")
