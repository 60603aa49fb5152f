"""`shipwave run` on a scene with a body and probes: the force columns, probes.csv and their values.

SPHERIC Test 2 at dx = 0.1 m (scale 5) for 0.1 s: the water has not reached the box, so the force on the
box is zero and the reservoir gauge H4 reads the still column: at dx = 0.1 m the 0.55 m block holds
5 lattice planes (0.05 .. 0.45 m) and the colour-function level set C = 0.5 of a lattice lies dx/2 above
the top plane, at 0.50 m.
"""
from pathlib import Path

import numpy as np
import pytest

from solver.diagnostics import COLUMNS
from solver.io import read_diagnostics

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "config" / "cases" / "spheric_test2.yaml"


def test_run_with_a_body_writes_forces_and_probes(tmp_path, helpers):
    out = tmp_path / "run"
    res = helpers.run_cli(["run", SCENE, "--out", out, "--scale", "5", "--t-end", "0.1", "--quiet",
                           "--set", "run.diagnostics_interval=0.02"], out)
    assert res.code == 0, res.stderr
    d = read_diagnostics(out / "diagnostics.csv")
    assert list(d)[:len(COLUMNS)] == COLUMNS
    assert [c for c in d if c.startswith(("force_box", "moment_box", "reaction_box"))] == [
        f"{q}_box_{a}" for q in ("force", "moment", "reaction") for a in "xyz"]
    assert np.all(d["force_box_x"] == 0.0)  # dry box: every element has p_s = 0
    assert np.all(d["reaction_box_x"] == 0.0)  # and no particle within its reach
    p = read_diagnostics(out / "probes.csv")
    assert list(p)[:3] == ["time_s", "H1_height_m", "H2_height_m"]
    # sampled at the first step end at or after each interval (and at the end): gaps of 0.02 s + < one step
    gaps = np.diff(p["time_s"])[:-1]
    assert p["time_s"][0] == 0.0 and p["time_s"][-1] == 0.1 and np.all((gaps >= 0.02 - 1e-12) & (gaps < 0.03))
    assert np.all(np.abs(p["H4_height_m"] - 0.50) < 0.01)  # still column under the reservoir gauge
    assert np.all(np.isnan(p["H1_height_m"]))  # dry gauge behind the box: no surface in the column
    assert np.all(p["P1_pressure_Pa"] == 0.0)


def test_run_with_relaxation_records_it_and_starts_at_rest(tmp_path, helpers):
    import json

    out = tmp_path / "relaxed"
    scene = ROOT / "config" / "cases" / "hydrostatic_box.yaml"
    res = helpers.run_cli(["run", scene, "--out", out, "--scale", "2", "--t-end", "0.02", "--quiet",
                           "--set", "relaxation={duration: 0.1}", "--set", "run.snapshot_interval=0.02"], out)
    assert res.code == 0, res.stderr
    rec = json.loads((out / "run.json").read_text())
    r = rec["relaxation"]
    assert r["duration_s"] == 0.1 and r["steps"] > 5 and r["kinetic_energy_end_J"] < r["kinetic_energy_peak_J"]
    assert rec["scene_config"]["relaxation"] == {"duration": 0.1, "damping_time": None}
    d = read_diagnostics(out / "diagnostics.csv")
    assert d["time"][0] == 0.0 and d["kinetic_energy"][0] == pytest.approx(r["kinetic_energy_end_J"], rel=1e-9)


def test_run_with_packing_records_it_and_starts_from_the_packed_particles(tmp_path, helpers):
    import json

    from solver.io import read_snapshot

    out = tmp_path / "packed"
    scene = ROOT / "config" / "cases" / "hydrostatic_wigley.yaml"
    res = helpers.run_cli(["run", scene, "--out", out, "--scale", "2", "--t-end", "0.01", "--quiet",
                           "--set", "packing={iterations: 8}", "--set", "run.snapshot_interval=0.01"], out)
    assert res.code == 0, res.stderr
    rec = json.loads((out / "run.json").read_text())
    pk = rec["packing"]
    assert pk["iterations"] == 8 and pk["n_movable"] > 50
    assert pk["mismatch_after"]["mean"] < 0.5 * pk["mismatch_before"]["mean"]
    assert rec["scene_config"]["packing"] == {"iterations": 8}
    first = read_snapshot(sorted((out / "snapshots").glob("particles_*.h5"))[0])
    assert first["time"] == 0.0
    # the run starts from the packed particles: some sit off the lattice planes z = dx/2 + k dx
    dx = rec["scene_config"]["numerics"]["dx"]
    off = np.abs((first["position"][:, 2] / dx - 0.5) - np.round(first["position"][:, 2] / dx - 0.5)) > 1e-6
    assert 0 < off.sum() <= pk["n_movable"]


def test_relaxing_a_fluid_that_is_not_at_rest_warns(tmp_path, helpers):
    # a dam-break column is not a balance of forces: 0.3 s of damped relaxation lets it slump by
    # more than half a spacing, and the run says so (and still runs, from the changed state)
    out = tmp_path / "slumped"
    res = helpers.run_cli(["run", ROOT / "config" / "cases" / "dam_break_quasi2d.yaml", "--out", out, "--scale", "4",
                           "--t-end", "0.01", "--quiet", "--set", "relaxation={duration: 0.3}",
                           "--set", "run.snapshot_interval=0.01"], out)
    assert res.code == 0, res.stderr
    assert "key 'relaxation'" in res.stderr and "not near a balance of forces" in res.stderr


def test_submerged_box_carries_its_buoyancy(tmp_path, helpers):
    """A non-zero expected force through the CLI: the 0.1 m cube under 0.14 m of still water (the case's
    relaxed start, dx = 0.02 m) carries its buoyancy rho0 g V = 9.81 N upwards.  Measured: the pressure
    integral 9.818-9.820 N (+0.10 %), the momentum balance 9.870-9.873 N (+0.65 %), and no sideways force
    (|F_x|, |F_y| < 1e-13 N: the scene is symmetric)."""
    out = tmp_path / "box"
    res = helpers.run_cli(["run", ROOT / "config" / "cases" / "hydrostatic_box.yaml", "--out", out,
                           "--t-end", "0.02", "--quiet", "--set", "run.diagnostics_interval=0.01"], out)
    assert res.code == 0, res.stderr
    d = read_diagnostics(out / "diagnostics.csv")
    buoyancy = 1000.0 * 9.81 * 0.1**3
    assert len(d["time"]) == 3
    np.testing.assert_allclose(d["force_box_z"], buoyancy, rtol=2e-3)
    np.testing.assert_allclose(d["reaction_box_z"], buoyancy, rtol=1.3e-2)
    assert np.all(d["reaction_box_z"] > buoyancy)  # the measured bias has a sign: a change of it shows here
    for c in ("force_box_x", "force_box_y", "reaction_box_x", "reaction_box_y"):
        assert np.abs(d[c]).max() < 1e-10, c


def test_submerged_box_across_the_band_interface_carries_its_buoyancy(tmp_path, helpers):
    """The same cube in a two-band tank whose interface (z = 0.1 m, 10 fine layers of 0.02 m above it, three
    coarse layers of 0.033 m below) cuts the cube at mid-height: the wall terms take both lattices' volumes.
    Packed (60 iterations, near the interface too: in a one-off run packing only the body's mismatch left the
    interface's volume jump to shake the cube), then to t = 0.5 s.  Measured over
    t = 0.1-0.5: the pressure integral 1.1 % below rho0 g V (spread 2.6 %; one resolution: +0.5 %, spread
    0.9 %), the momentum balance 5.6 % above it (one resolution +0.3 %): the coarse lattice next to the body
    and the interface is the larger error."""
    out = tmp_path / "box2"
    res = helpers.run_cli(["run", ROOT / "config" / "cases" / "hydrostatic_box.yaml", "--out", out, "--t-end", "0.5",
                           "--quiet", "--set", "relaxation=null", "--set", "packing={iterations: 60}",
                           "--set", "multi_resolution={band_depth: 0.2, ratio: 1.5}",
                           "--set", "run.diagnostics_interval=0.05"], out)
    assert res.code == 0, res.stderr
    d = read_diagnostics(out / "diagnostics.csv")
    buoyancy = 1000.0 * 9.81 * 0.1**3
    late = d["time"] >= 0.1 - 1e-9
    assert late.sum() == 9
    assert abs(d["force_box_z"][late].mean() / buoyancy - 1.0) < 0.022
    assert 0.0 < d["reaction_box_z"][late].mean() / buoyancy - 1.0 < 0.11
    assert d["n_coarse"].min() > 0 and np.all(d["n_fine"] + d["n_coarse"] == d["n_fluid"])
    # the cube is filled for the surface indicator: the coarse particles under it are not near a free
    # surface (without the fill, a one-off run counted a third of them)
    assert d["n_coarse_near_surface"].max() == 0
