"""shipwave.body_hydrostatics.measure on a short run of the submerged-box tank: the settled-window figures
are the plain means of the diagnostics rows and snapshots inside the window (checked against a direct
computation from the files), and the whole-run figures are unchanged by the window."""
import math
from pathlib import Path

import numpy as np

import shipwave.body_hydrostatics as bh
from solver.io import read_diagnostics

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "config" / "cases" / "hydrostatic_box.yaml"


def test_the_settled_window_is_the_end_of_the_run(tmp_path, helpers, monkeypatch):
    out = tmp_path / "run"
    res = helpers.run_cli(["run", SCENE, "--out", out, "--scale", "2", "--t-end", "0.2", "--quiet",
                           "--set", "relaxation=null", "--set", "run.snapshot_interval=0.05",
                           "--set", "run.diagnostics_interval=0.01"], out)
    assert res.code == 0, res.stderr
    monkeypatch.setattr(bh, "SETTLED_WINDOW", 0.5)  # t sqrt(g/H) runs to 1.14: the window is its last 44 %
    m, _ = bh.measure(out, 0.3, {"box": 0.1**3})
    d = read_diagnostics(out / "diagnostics.csv")
    tnd = np.asarray(d["time"]) * math.sqrt(9.81 / 0.3)
    lo, hi = m["settled_window_t_nondim"]
    assert hi == tnd[-1] and math.isclose(hi - lo, 0.5)
    last = tnd >= lo
    assert 3 < last.sum() < len(tnd) - 3  # a real sub-window
    body = m["bodies"]["box"]
    for q in ("force", "reaction"):
        fz = np.asarray(d[f"{q}_box_z"]) / (1000.0 * 9.81 * 0.1**3)
        assert math.isclose(body[f"{q}_ratio_mean_last"], fz[last].mean(), rel_tol=1e-12)
        assert math.isclose(body[f"{q}_ratio_max_dev_last"], np.abs(fz[last] - 1).max(), rel_tol=1e-12)
        assert body[f"{q}_ratio_mean_after_5"] is None  # the run ends before t sqrt(g/H) = 5
    closing = [s for s in m["snapshots"] if s["t_nondim"] >= lo - 1e-9]
    assert 0 < len(closing) < len(m["snapshots"])
    assert math.isclose(m["p_s_rel_error_mean_last"], np.mean([s["p_s_rel_error_mean"] for s in closing]))
    assert m["p_s_rel_error_mean_last_max"] == max(s["p_s_rel_error_mean"] for s in closing)
    assert m["p_s_rel_error_mean_final"] == m["snapshots"][-1]["p_s_rel_error_mean"]
