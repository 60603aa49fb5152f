"""Comparison metrics against analytic values; gauges matched by position (the SPHERIC H1/H3 label trap)."""
import json
import shutil

import numpy as np
import pytest

from shipwave.cli import main
from shipwave.compare.metrics import common_grid, series_metrics
from shipwave.compare.reference import load_mapping, read_table

from pathlib import Path

REPO = Path(__file__).resolve().parents[3]
MAPPING = REPO / "config" / "reference" / "spheric_test2.yaml"


def test_scaled_series_rms_nrms_max_and_correlation():
    t = np.linspace(0.0, 2.0, 2001)
    e = np.sin(2 * np.pi * t)
    m = series_metrics(t, 1.1 * e, t, e)
    assert m["rms"] == pytest.approx(0.1 * np.sqrt(np.mean(e**2)), rel=1e-6)
    assert m["nrms"] == pytest.approx(m["rms"] / 2.0, rel=1e-4)     # range of e is 2
    assert m["max_error"] == pytest.approx(0.1, rel=1e-4)
    assert m["correlation"] == pytest.approx(1.0, abs=1e-12)
    assert abs(m["phase_lag"]) < 1e-3


def test_phase_lag_sign_and_value_on_a_pulse_train():
    t = np.arange(0.0, 4.0, 1e-3)
    def e_fn(tt):
        return np.exp(-((tt - 1.0) / 0.1) ** 2) + 0.5 * np.exp(-((tt - 2.2) / 0.15) ** 2)
    ts = np.arange(0.0, 4.0, 2.5e-3)   # the simulation on its own, coarser times
    m = series_metrics(ts, e_fn(ts - 0.047), t, e_fn(t))
    assert m["phase_lag"] == pytest.approx(0.047, abs=1e-3)  # simulation late -> positive
    m = series_metrics(ts, e_fn(ts + 0.03), t, e_fn(t))
    assert m["phase_lag"] == pytest.approx(-0.03, abs=1e-3)
    assert m["step"] == pytest.approx(2.5e-3)  # resampled at the coarser step


def test_constant_series_has_no_correlation_and_no_phase():
    t = np.linspace(0.0, 1.0, 101)
    m = series_metrics(t, np.zeros_like(t), t, np.sin(6 * t))   # e.g. a gauge that stays dry
    assert m["correlation"] is None and m["phase_lag"] is None and m["rms"] > 0


def test_common_grid_is_the_overlap():
    g = common_grid(np.linspace(0.5, 3.0, 11), np.linspace(0.0, 2.0, 2001))
    assert g[0] == pytest.approx(0.5) and g[-1] <= 2.0 + 1e-12 and g[1] - g[0] == pytest.approx(0.25)
    with pytest.raises(ValueError):
        common_grid(np.array([0.0, 1.0]), np.array([2.0, 3.0]))


def test_spheric_file_reads_with_labels():
    m = load_mapping(MAPPING)
    labels, data = read_table(m.file, m.fmt, m.header_lines)
    assert labels[0] == "Time (s)" and labels[9] == "H1 (m)" and data.shape == (7395, 13)


def _probes_csv(path, columns):
    m = load_mapping(MAPPING)
    t, ref = m.load()
    ts = np.arange(0.0, 6.0, 0.004)
    cols, names = [ts], ["time_s"]
    for name, gauge_col, shift in columns:
        gi = [g.column for g in m.gauges].index(gauge_col)
        cols.append(np.interp(ts - shift, t, ref[gi]))
        names.append(name)
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(names), comments="")
    return t, ref


def test_series_matched_by_position_not_label(tmp_path):
    """Probe H3 of the TNL-SPH naming sits at x = 1.488 m: it must be scored against the file's column
    labelled "H1 (m)" (the probe that wets first), and probe H1 (x = 0.496 m) against "H3 (m)"."""
    sim = tmp_path / "probes.csv"
    _probes_csv(sim, [("H3_height_m", 9, 0.02), ("H1_height_m", 11, 0.0), ("P1_pressure_Pa", 1, -0.01)])
    assert main(["compare", "series", "--sim", str(sim), "--mapping", str(MAPPING), "--out", str(tmp_path / "c"),
                 "--case", "spheric_test2"]) == 0
    doc = json.loads((tmp_path / "c" / "metrics.json").read_text())
    by = {p["probe"]: p for p in doc["pairs"]}
    assert by["H3"]["gauge_label_in_file"] == "H1 (m)" and by["H1"]["gauge_label_in_file"] == "H3 (m)"
    assert by["H3"]["phase_lag"] == pytest.approx(0.02, abs=2e-3)
    assert by["H1"]["rms"] < 2e-3 and by["H1"]["correlation"] > 0.999
    assert by["P1"]["phase_lag"] == pytest.approx(-0.01, abs=2e-3)
    assert by["H3"]["arrival_ref_s"] == pytest.approx(0.218, abs=2e-3)   # wets first: nearest the gate
    assert {r["metric"] for r in doc["summary"]} >= {"nrms_height", "nrms_pressure", "phase_lag_height"}
    assert (tmp_path / "c" / "series_height.png").stat().st_size > 10_000


def test_dry_gauge_nan_is_zero_height(tmp_path):
    """In-run gauges write NaN when their column is dry; the mapping's dry_value makes that 0 m."""
    sim = tmp_path / "probes.csv"
    t, _ = _probes_csv(sim, [("H3_height_m", 9, 0.0)])
    data = np.loadtxt(sim, delimiter=",", skiprows=1)
    data[data[:, 1] < 1e-3, 1] = np.nan   # dry before the front arrives
    np.savetxt(sim, data, delimiter=",", header="# units: s,m\ntime_s,H3_height_m", comments="")
    assert main(["compare", "series", "--sim", str(sim), "--mapping", str(MAPPING), "--out", str(tmp_path / "c")]) == 0
    pair = json.loads((tmp_path / "c" / "metrics.json").read_text())["pairs"][0]
    assert pair["rms"] < 1e-3 and pair["arrival_sim_s"] == pytest.approx(0.218, abs=5e-3)


def test_wrong_label_in_mapping_stops_with_a_clear_error(tmp_path, capsys):
    bad = tmp_path / "m.yaml"
    text = MAPPING.read_text().replace('label_in_file: "H1 (m)"', 'label_in_file: "H3 (m)"')
    bad.write_text(text)
    shutil.copytree(MAPPING.parent / "spheric_test2", tmp_path / "spheric_test2")
    sim = tmp_path / "probes.csv"
    _probes_csv(sim, [("H3_height_m", 9, 0.0)])
    assert main(["compare", "series", "--sim", str(sim), "--mapping", str(bad), "--out", str(tmp_path / "c")]) == 2
    err = capsys.readouterr().err
    assert "labelled 'H1 (m)'" in err and "position" in err


def test_probe_without_a_matching_gauge(tmp_path, capsys):
    sim = tmp_path / "probes.csv"
    _probes_csv(sim, [("Q9_height_m", 9, 0.0)])
    assert main(["compare", "series", "--sim", str(sim), "--mapping", str(MAPPING), "--out", str(tmp_path / "c")]) == 2
    assert "no position" in capsys.readouterr().err


def test_bad_mapping_key(tmp_path, capsys):
    bad = tmp_path / "m.yaml"
    bad.write_text("reference: {file: x.dat}\ngauges:\n  - {column: 1, quantity: height, unit: m}\n")
    assert main(["compare", "series", "--sim", str(bad), "--mapping", str(bad), "--out", str(tmp_path / "c")]) == 2
    assert "gauges[0].position_m" in capsys.readouterr().err
