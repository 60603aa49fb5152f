"""A completed ``shipwave run``: exit code, run.json, diagnostics.csv, XDMF index, snapshots.

One in-process run of the quasi-2D dam break (``--scale 2``: 400 particles,
``--t-end 0.03`` with the file's snapshot_interval 0.015 s -> snapshots at
t = 0, 0.015, 0.03) is shared by every test of this module.
"""
import importlib.metadata
import math
import re
import shutil

import numpy as np
import pytest

T_END = 0.03
SNAPSHOT_INTERVAL = 0.015  # from config/cases/dam_break_quasi2d.yaml
DOMAIN = ([0.0, 0.0, 0.0], [0.6, 0.02, 0.3])


@pytest.fixture(scope="module")
def completed(tmp_path_factory, helpers):
    out = tmp_path_factory.mktemp("completed") / "run"  # not created yet: the CLI must create it
    argv = helpers.quick_run_args(out, T_END, quiet=False)
    res = helpers.run_cli(argv, out=out)
    if res.code != 0:
        pytest.fail(f"run failed with exit code {res.code}\nstdout:\n{res.stdout}\nstderr:\n{res.stderr}")
    return res


@pytest.fixture(scope="module")
def record(completed, helpers):
    return helpers.load_json_strict(completed.out / "run.json")


@pytest.fixture(scope="module")
def diag(completed, helpers):
    return helpers.check_diagnostics(completed.out / "diagnostics.csv")


def test_exit_code_and_console(completed, helpers):
    assert completed.code == 0
    helpers.assert_no_traceback(completed.stdout, completed.stderr)
    assert "400 fluid particles" in completed.stdout
    m = re.search(r"shipwave: completed (\d+) steps in [0-9.]+ s; results in (\S+)", completed.stdout)
    assert m, completed.stdout
    assert int(m.group(1)) > 0
    assert str(completed.out) in completed.stdout
    assert "particles.xdmf" in completed.stdout
    assert "Run stopped" not in completed.stderr


def test_output_files_exist(completed):
    out = completed.out
    for name in ("run.json", "diagnostics.csv", "particles.xdmf"):
        assert (out / name).is_file(), name
        assert (out / name).stat().st_size > 0, name
    assert not (out / "last_good.xdmf").exists()  # only written after a blow-up
    assert not list((out / "snapshots").glob("last_good_*"))


def test_no_leftover_temp_files(completed, helpers):
    assert helpers.tmp_files(completed.out) == []
    hidden = [p for p in completed.out.rglob("*") if p.name.startswith(".")]
    assert hidden == []


def test_run_json(completed, record):
    rec = record
    assert rec["status"] == "completed"
    assert rec["error"] is None
    assert isinstance(rec["steps"], int) and rec["steps"] > 0
    assert rec["n_particles"] == 400  # 10 x 2 x 20 at dx = 0.01
    assert rec["pair_interactions"] > 0
    assert rec["rhs_evaluations"] == 4 * rec["steps"]  # RK4
    assert rec["neighbour_rebuilds"] >= 1
    assert isinstance(rec["wall_time_s"], float) and 0 < rec["wall_time_s"] < completed.seconds + 1
    assert rec["t_end"] == T_END
    assert rec["time_reached"] == pytest.approx(T_END, rel=0, abs=1e-12)
    assert rec["memory_bytes_per_particle"] is None or rec["memory_bytes_per_particle"] > 0
    assert "updated" in rec


def test_run_json_provenance(record, helpers):
    prov = record["provenance"]
    for dist in ("numpy", "numba", "h5py"):
        assert prov["versions"][dist] == importlib.metadata.version(dist)
    assert prov["python"].count(".") == 2
    assert prov["python_executable"] and prov["hostname"] and prov["platform"]
    assert isinstance(prov["pid"], int)
    assert isinstance(prov["argv"], list)
    assert re.match(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d", prov["start_time"])
    git = prov["git"]
    if (helpers.REPO / ".git").exists() and shutil.which("git"):
        assert isinstance(git, dict), git
        assert re.fullmatch(r"[0-9a-f]{40}", git["revision"]), git
        assert isinstance(git["dirty"], bool)
    else:  # an unpacked source tree: the record must say "unknown", not invent a revision
        assert git is None or isinstance(git, dict)


def test_run_json_scene(record, helpers):
    assert record["scene_file"] == str(helpers.CASE)
    cfg = record["scene_config"]
    assert cfg["name"] == "dam_break_quasi2d"
    assert cfg["numerics"]["dx"] == pytest.approx(0.01, rel=1e-12)  # 0.005 * --scale 2
    assert cfg["run"]["t_end"] == T_END
    assert cfg["provenance"]["scale"] == 2.0
    assert cfg["provenance"]["overrides"] == {"run.t_end": T_END}
    scene = record["scene"]
    assert scene["n_fluid"] == record["n_particles"]
    assert scene["dx"] == pytest.approx(0.01, rel=1e-12)
    assert scene["c0"] == pytest.approx(10 * 1.981, rel=1e-12)
    assert len(scene["walls"]) == 5


def test_diagnostics_table(completed, record, diag):
    d = diag
    assert d["step"][-1] == record["steps"]
    assert d["time"][-1] == pytest.approx(T_END, rel=0, abs=1e-12)
    assert (d["dt"][1:] > 0).all()
    assert np.allclose(np.diff(d["time"]), d["dt"][1:], rtol=1e-9, atol=1e-15)
    assert (d["n_fluid"] == record["n_particles"]).all()
    # diagnostics.csv carries a units line for the physical columns
    first = (completed.out / "diagnostics.csv").read_text(encoding="utf-8").splitlines()[0]
    assert first.startswith("# units:")
    assert first.split(",")[1].endswith("s")  # time [s]


def test_diagnostics_mass_conserved(diag):
    mass = diag["mass"]
    assert mass[0] > 0
    assert np.abs(mass / mass[0] - 1.0).max() <= 1e-12
    # m = rho dx^3 with rho slightly above rho0 (hydrostatic): ~ rho0 * fluid volume
    assert mass[0] == pytest.approx(1000.0 * 0.1 * 0.02 * 0.2, rel=0.01)


def test_diagnostics_momentum_and_energy(diag):
    d = diag
    mass = d["mass"][0]
    scale = mass * max(d["max_speed"].max(), 1e-12)
    # the column starts at rest
    assert d["momentum_x"][0] == d["momentum_y"][0] == d["momentum_z"][0] == 0.0
    assert d["kinetic_energy"][0] == 0.0
    # the dam break flows towards +x and falls; the y walls are symmetric, so p_y stays ~0
    assert d["momentum_x"][-1] > 0
    assert d["momentum_z"][-1] < 0
    assert np.abs(d["momentum_y"]).max() <= 1e-9 * scale
    assert (np.abs(np.c_[d["momentum_x"], d["momentum_z"]]) <= mass * d["max_speed"][:, None] + 1e-15).all()
    assert (d["kinetic_energy"] >= 0).all() and (d["elastic_energy"] >= 0).all()
    assert np.allclose(d["total_energy"],
                       d["kinetic_energy"] + d["potential_energy"] + d["elastic_energy"], rtol=1e-12)
    # delta-SPH with free-slip walls may only dissipate mechanical energy (up to time-integration error)
    e0 = d["total_energy"][0]
    assert d["total_energy"].max() <= e0 * (1 + 1e-6)
    assert d["total_energy"][-1] < e0
    assert (d["max_density_deviation"] < 0.2).all()  # numerics.density_bound


def test_xdmf_index(completed, record, helpers):
    grids = helpers.check_xdmf(completed.out / "particles.xdmf", expect_name="particles")
    times = [g.time for g in grids]
    n_expected = int(math.floor(T_END / SNAPSHOT_INTERVAL + 1e-9)) + 1
    assert len(grids) == n_expected
    assert times == pytest.approx([i * SNAPSHOT_INTERVAL for i in range(n_expected)], abs=1e-12)
    assert all(g.n == record["n_particles"] for g in grids)
    for g in grids:
        assert sorted(g.attributes) == ["density", "id", "kind", "pressure", "velocity"]
        assert g.h5.parent == (completed.out / "snapshots").resolve()
    # the index lists exactly the snapshot files on disk
    on_disk = sorted(p.resolve() for p in (completed.out / "snapshots").glob("*.h5"))
    assert sorted(g.h5 for g in grids) == on_disk


def test_snapshots_readable(completed, record, diag, helpers):
    files = sorted((completed.out / "snapshots").glob("particles_*.h5"))
    assert len(files) >= 2
    n = record["n_particles"]
    c0, rho0 = record["scene"]["c0"], record["scene"]["rho0"]
    for f in files:
        snap = helpers.check_snapshot(f, n=n, domain=DOMAIN)
        assert f.name == f"particles_{snap['step']:08d}.h5"
        # snapshot time and step agree with the diagnostics row of that step
        assert diag["time"][snap["step"]] == snap["time"]
        # linear EOS: p = c0^2 (rho - rho0)
        assert np.allclose(snap["pressure"], c0 ** 2 * (snap["density"] - rho0), rtol=1e-9, atol=1e-6)
        assert np.abs(snap["density"] / rho0 - 1).max() == pytest.approx(
            diag["max_density_deviation"][snap["step"]], rel=1e-12)
    first = helpers.check_snapshot(files[0], n=n)
    assert first["step"] == 0 and first["time"] == 0.0
    assert (first["velocity"] == 0).all()
    last = helpers.check_snapshot(files[-1], n=n)
    assert last["step"] == record["steps"]
    assert last["time"] == pytest.approx(T_END, abs=1e-12)
    assert np.abs(last["velocity"]).max() > 0


def test_progress_lines_go_to_current_stdout(helpers, capsys, tmp_path):
    res = helpers.run_cli_capsys(helpers.quick_run_args(tmp_path / "run", 0.005, "run.snapshot_interval=0.005", quiet=False), capsys)
    assert res.code == 0
    assert "shipwave: completed" in res.stdout  # printed by the CLI itself: captured
    assert re.search(r"^step +\d+  t = ", res.stdout, re.M), res.stdout  # printed by Simulation
