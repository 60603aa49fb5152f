"""CI subset of the free-jet stability rows (validation/stability/free_jet.py): the stretching free sheet
(u = a (x - x_c), w = -a (z - z_c), a = 8 1/s; 576 particles, quasi-2D, 200 steps to t = 0.18 s) thins
below the kernel support and tears apart in the air with the renormalisation's ill-conditioned fallback
in use, and runs to its end: no blow-up, no energy gain, the committed row's numbers within a factor of
two (validation/stability/free_jet_metrics.json: fallbacks up to 64 of 576 particles, from t = 0.103 s;
E(end)/E(0) = 0.9982; max |rho - rho0|/rho0 = 0.0014; 24 fragments at the end)."""
import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "validation" / "stability"))
import free_jet  # noqa: E402

NAME = "stretching free sheet, a = 8 1/s, in the air (c0 = 20 m/s)"
COMMITTED = json.loads((ROOT / "validation" / "stability" / "free_jet_metrics.json").read_text())["rows"][NAME]


@pytest.fixture(scope="module")
def row():
    return free_jet.run_case(free_jet.CASES[NAME])


def test_the_stretching_sheet_runs_to_its_end(row):
    assert row["status"] == "completed", row["error"]
    assert row["t_reached"] == pytest.approx(free_jet.CASES[NAME]["t_end"])
    assert row["steps"] == pytest.approx(COMMITTED["steps"], rel=0.1)


def test_the_fallback_is_in_use_as_committed(row):
    """The measured 64 particles (11 %) at most in fallback, first at t = 0.103 s: within a factor of two."""
    assert COMMITTED["gradient_fallbacks_max"] / 2 <= row["gradient_fallbacks_max"] <= 2 * COMMITTED["gradient_fallbacks_max"]
    assert COMMITTED["first_fallback_time"] / 2 <= row["first_fallback_time"] <= 2 * COMMITTED["first_fallback_time"]


def test_no_energy_gain_and_the_committed_dissipation(row):
    """The closed box feeds no energy in: E never rises over a diagnostics interval, and the loss by the end
    (measured 0.18 % of E(0)) is at most twice the committed one."""
    assert row["energy_max_rise_over_initial"] < 0.0
    loss, committed_loss = 1.0 - row["energy_end_over_initial"], 1.0 - COMMITTED["energy_end_over_initial"]
    assert 0.0 < loss <= 2 * committed_loss


def test_density_and_break_up_as_committed(row):
    assert row["max_density_deviation"] <= 2 * COMMITTED["max_density_deviation"]
    assert COMMITTED["fragments_end"] / 2 <= row["fragments_end"] <= 2 * COMMITTED["fragments_end"]
    assert row["wall_corrections"] == 0  # it stays in the air: no wall is reached
