"""Tests for solver.io.diagnostics: CSV round trip and column checks."""

import numpy as np
import pytest

from solver.io import DiagnosticsWriter, read_diagnostics


def test_round_trip_exact(tmp_path):
    path = tmp_path / "diag.csv"
    rng = np.random.default_rng(1)
    times = np.cumsum(rng.random(20))
    writer = DiagnosticsWriter(path, ["time", "step", "energy"], units={"time": "s", "energy": "J"})
    for i, t in enumerate(times):
        writer.append({"time": t, "step": i, "energy": float(rng.standard_normal()) * 1e-300})
    writer.append({"energy": float("nan"), "step": np.int64(20), "time": 1.0})
    writer.append({"time": float("inf"), "step": 21, "energy": 0.1})
    writer.close()
    lines = path.read_text().splitlines()
    assert lines[0] == "# units: s,,J" and lines[1] == "time,step,energy"
    data = read_diagnostics(path)
    assert list(data) == ["time", "step", "energy"]
    assert data["step"].dtype == np.int64 and data["time"].dtype == np.float64
    np.testing.assert_array_equal(data["step"], np.arange(22))
    np.testing.assert_array_equal(data["time"][:20], times)  # bit-exact
    assert data["time"][20] == 1.0 and data["time"][21] == np.inf
    assert np.isnan(data["energy"][20]) and data["energy"][21] == 0.1


def test_flush_is_incremental_and_atomic(tmp_path):
    path = tmp_path / "diag.csv"
    with DiagnosticsWriter(path, ["t", "x"]) as writer:
        writer.append({"t": 0.0, "x": 1.0})
        writer.flush()
        assert read_diagnostics(path)["x"].tolist() == [1.0]
        writer.append({"t": 1.0, "x": 2.0})
        assert len(read_diagnostics(path)["x"]) == 1  # not yet flushed
    assert read_diagnostics(path)["x"].tolist() == [1.0, 2.0]
    assert read_diagnostics(path)["x"].dtype == np.float64  # 1.0 stays float
    assert [p.name for p in tmp_path.iterdir()] == ["diag.csv"]
    with pytest.raises(ValueError):
        writer.append({"t": 2.0, "x": 3.0})  # closed


def test_missing_and_unknown_columns(tmp_path):
    writer = DiagnosticsWriter(tmp_path / "d.csv", ["time", "energy"])
    with pytest.raises(KeyError, match="energy"):
        writer.append({"time": 0.0})
    with pytest.raises(KeyError, match="momentum"):
        writer.append({"time": 0.0, "energy": 1.0, "momentum": 2.0})
    with pytest.raises(TypeError, match="energy"):
        writer.append({"time": 0.0, "energy": "high"})
    assert len(writer) == 0


@pytest.mark.parametrize("columns, units", [
    (["a", "a"], None), (["a,b"], None), ([], None), (["#a"], None), (["a"], {"b": "m"}),
])
def test_invalid_definition(tmp_path, columns, units):
    with pytest.raises((ValueError, KeyError)):
        DiagnosticsWriter(tmp_path / "d.csv", columns, units=units)


def test_empty_table(tmp_path):
    path = DiagnosticsWriter(tmp_path / "d.csv", ["t", "e"]).flush()
    data = read_diagnostics(path)
    assert data["t"].shape == (0,) and data["e"].dtype == np.float64
