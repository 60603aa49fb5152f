"""The blow-up guard through ``shipwave run``: exit code 3, a clear message, run.json, last_good snapshot.

Three ways to make the tiny dam break fail (one in-process run each, shared
by the tests of this module):

* ``c0``: ``physics.c0=0.5`` m/s, far too low a sound speed: the hydrostatic start already has
  |rho - rho0|/rho0 >> 0.2, so the guard stops the run before the first step (step 0, "initial state");
* ``bound``: ``numerics.density_bound=0.006``, just above the hydrostatic compression (0.005): the
  collapse exceeds it after a few steps;
* ``domain``: no x-max wall and a domain ending 2 mm past the column -> particles leave the box.
"""
import types

import numpy as np
import pytest

NO_XMAX_WALLS = "walls=[{axis: x, side: min}, {axis: y, side: min}, {axis: y, side: max}, {axis: z, side: min}]"
#: ``step``: the step each scenario stops at (measured; the run is deterministic)
SCENARIOS = {
    "c0": dict(sets=["physics.c0=0.5"], t_end=0.02, cause="|rho - rho0|/rho0", bound="0.2", initial=True,
               step=0),
    "bound": dict(sets=["numerics.density_bound=0.006"], t_end=0.05, cause="|rho - rho0|/rho0",
                  bound="0.006", step=18),
    "domain": dict(sets=[NO_XMAX_WALLS, "domain.max=[0.102, 0.02, 0.3]"], t_end=0.1,
                   cause="particles left the domain", bound=None, step=28),
}


@pytest.fixture(scope="module", params=sorted(SCENARIOS))
def blowup(request, tmp_path_factory, helpers):
    spec = SCENARIOS[request.param]
    out = tmp_path_factory.mktemp(f"blowup_{request.param}") / "run"
    argv = helpers.quick_run_args(out, spec["t_end"], *spec["sets"])
    res = helpers.run_cli(argv, out=out)
    res.name, res.spec = request.param, spec
    return res


@pytest.fixture(scope="module")
def parsed(blowup, helpers):
    """(step, time, cause, ids, record) from the stderr message and run.json."""
    m = helpers.BLOWUP_RE.search(blowup.stderr)
    assert m, f"no guard message in stderr:\n{blowup.stderr}"
    ids = [int(i) for i in m.group("ids").split(",") if i.strip()]
    rec = helpers.load_json_strict(blowup.out / "run.json")
    return types.SimpleNamespace(step=int(m.group("step")), time=float(m.group("time")),
                                 cause=m.group("cause"), ids=ids, record=rec,
                                 message=m.string[m.start():].splitlines()[0])


def test_exit_code_3(blowup, helpers):
    assert blowup.code == 3, (blowup.code, blowup.stdout, blowup.stderr)
    helpers.assert_no_traceback(blowup.stdout, blowup.stderr)
    assert "completed" not in blowup.stdout


def test_message_names_step_time_particles_cause(blowup, parsed):
    err = blowup.stderr
    spec = blowup.spec
    if spec.get("initial"):
        assert parsed.step == 0 and parsed.time == 0.0
        assert "initial state" in parsed.cause
    else:
        assert parsed.step >= 1
        assert 0 < parsed.time <= spec["t_end"]
    assert spec["cause"] in parsed.cause
    if spec["bound"] is not None:
        assert f"exceeds the bound {spec['bound']}" in parsed.cause
    assert 1 <= len(parsed.ids) <= 10
    assert all(0 <= i < 400 for i in parsed.ids)
    assert len(set(parsed.ids)) == len(parsed.ids)
    assert "last good state was written" in parsed.message
    # the CLI's summary line points at run.json
    run_json = str(blowup.out / "run.json")
    assert f"shipwave: run failed: {parsed.message} (details in {run_json})" in err


def test_scene_warning_only_for_low_c0(blowup):
    """Only the low-c0 scene is suspicious at load time: it warns, the other two do not."""
    texts = [str(w.message) for w in blowup.warnings]
    warned = any("physics.c0" in t and "0.5" in t for t in texts)
    assert warned == (blowup.name == "c0"), texts


def test_each_scenario_stops_at_its_step(blowup, parsed):
    assert parsed.step == blowup.spec["step"], blowup.stderr


def test_run_json_failed(blowup, parsed):
    rec = parsed.record
    assert rec["status"] == "failed"
    assert rec["error"] == parsed.message
    assert rec["steps"] == parsed.step
    assert rec["time_reached"] == pytest.approx(parsed.time, rel=1e-5)  # message prints 6 digits
    assert rec["time_reached"] < rec["t_end"]
    assert rec["n_particles"] == 400
    assert rec["provenance"]["versions"]["numba"]


def test_last_good_snapshot(blowup, parsed, helpers):
    if blowup.spec.get("initial"):
        assert not (blowup.out / "last_good.xdmf").exists()  # nothing good to keep: the start is faulty
        return
    out = blowup.out
    grids = helpers.check_xdmf(out / "last_good.xdmf", expect_name="last_good")
    assert len(grids) == 1
    (g,) = grids
    good_step = parsed.step - 1  # the state before the failing step
    h5 = out / "snapshots" / f"last_good_{good_step:08d}.h5"
    assert g.h5 == h5.resolve()
    assert sorted((out / "snapshots").glob("last_good_*.h5")) == [h5]
    snap = helpers.check_snapshot(h5, n=400)  # readable, all fields, finite
    assert snap["step"] == good_step
    assert snap["time"] < parsed.time
    # diagnostics stop at the last good step and agree with the snapshot
    d = helpers.check_diagnostics(out / "diagnostics.csv")
    assert d["step"][-1] == good_step
    assert d["time"][-1] == snap["time"]
    assert np.abs(snap["density"] / 1000.0 - 1).max() == pytest.approx(
        d["max_density_deviation"][-1], rel=1e-12)


def test_last_good_passes_the_guard(blowup, parsed, helpers):
    """The domain-exit run fails mid-way: its last good state must satisfy the guard."""
    if blowup.spec.get("initial"):  # the c0 scene violates the density bound at t = 0: no good state
        assert not list((blowup.out / "snapshots").glob("last_good_*.h5"))
        return
    from shipwave.config import load_scene, parse_override
    from shipwave.scenes import build_scene
    from solver.guard import check_state

    cfg = load_scene(helpers.CASE, scale=2.0,
                     overrides=dict(parse_override(s) for s in blowup.spec["sets"]))
    scene = build_scene(cfg)
    h5 = blowup.out / "snapshots" / f"last_good_{parsed.step - 1:08d}.h5"
    snap = helpers.check_snapshot(h5, n=400, domain=(cfg.domain.min, cfg.domain.max))
    fluid = types.SimpleNamespace(x=snap["position"], v=snap["velocity"], rho=snap["density"],
                                  id=snap["id"])
    check_state(snap["step"], snap["time"], fluid, scene.eos.rho0, scene.density_bound,
                scene.walls, scene.domain_lo, scene.domain_hi)  # raises BlowUpError if not good
    if blowup.name != "domain":
        return
    # the particles named in the message are the leading edge of the column
    x = dict(zip(snap["id"].tolist(), snap["position"][:, 0].tolist()))
    front = max(x.values())
    assert all(x[i] > front - 0.01 for i in parsed.ids), (parsed.ids, front)


def test_outputs_complete_after_blowup(blowup, helpers):
    out = blowup.out
    assert helpers.tmp_files(out) == []
    grids = helpers.check_xdmf(out / "particles.xdmf", expect_name="particles")
    assert grids and grids[0].time == 0.0
    for p in sorted((out / "snapshots").glob("*.h5")):
        helpers.check_snapshot(p, n=400)
