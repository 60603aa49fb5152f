"""CI subset of the ship scene's stability suite (validation/stability/ship.py): the Wigley in the stream at
D/dx = 1.5 to t sqrt(g/L) = 4 at the schema's largest CFL and with no artificial viscosity completes, and
its hull force (Cw over t sqrt(g/L) = 3-4) stays within 3 % of the committed reference row (measured:
+1.3 % and +2.1 %, validation/stability/ship_metrics.json)."""
import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "validation" / "stability"))
import ship  # noqa: E402

COMMITTED = json.loads((ROOT / "validation" / "stability" / "ship_metrics.json").read_text())
REFERENCE = next(r for name, r in COMMITTED["rows"].items() if name.startswith("reference"))


@pytest.mark.parametrize("name", ["CFL 3.2 (the schema's limit)", "alpha = 0"])
def test_extreme_setting_completes_with_the_reference_force(name, tmp_path):
    row = ship.run_case(name, ship.CASES[name], tmp_path / "run", threads=None)
    assert row["status"] == "completed", row["error"]
    assert row["time_reached"] == pytest.approx(ship.T_END)
    assert row["cw_pressure_window"] == pytest.approx(REFERENCE["cw_pressure_window"], rel=0.03)
    assert row["mass_flux_out_over_in"] == pytest.approx(1.0, abs=0.02)
