"""A short open-channel run: exact mass and id bookkeeping across inflow, fluid and outflow."""
import numpy as np
import pytest

from open_testing import channel_scene
from solver import Simulation
from solver.open_boundaries import BUFFER


@pytest.fixture(scope="module")
def run():
    scene = channel_scene(dx=0.01, depth_cells=8, length_cells=24, width_cells=3, froude=0.5, ramp_time=0.0)
    sim = Simulation(scene, t_end=0.06, progress_interval_s=0)
    m0 = sim.fluid.m.sum()
    rec = sim.run()
    return scene, sim, m0, rec


def test_run_completes_with_particles_crossing_both_planes(run):
    scene, sim, m0, rec = run
    assert rec["status"] == "completed"
    tot = sim.boundary("open_channel").open.totals
    assert tot["entered"] > 0 and tot["left"] > 0 and tot["created"] > 0 and tot["deleted"] > 0


def test_fluid_mass_changes_only_by_the_fluxes(run):
    scene, sim, m0, rec = run
    o = sim.boundary("open_channel").open
    assert sim.fluid.m.sum() == pytest.approx(m0 + o.mass_in - o.mass_out, rel=1e-13)
    last = sim.history[-1]
    assert last["mass"] == pytest.approx(m0 + last["mass_in"] - last["mass_out"], rel=1e-13)
    # the inflow lattice: what entered is whole planes (no mass drift)
    planes = o.mass_in / o.inflow.plane_mass()
    assert planes == pytest.approx(round(planes), abs=1e-6)
    # and the stream moved about that many spacings (within the one-plane creation slack)
    assert abs(planes - o.displacement(sim.time) / scene.dx) <= 1.0 + 1e-9


def test_ids_are_unique_over_fluid_and_buffers(run):
    scene, sim, m0, rec = run
    ids = np.concatenate((sim.fluid.id, sim.boundary("open_channel").open.all_ids()))
    assert np.unique(ids).size == ids.size
    f = sim._fields()
    assert (f["kind"] == BUFFER).sum() == sim.boundary("open_channel").open.n_imposed
    assert f["position"].shape[0] == sim.fluid.n + sim.boundary("open_channel").open.n_imposed


def test_fluid_stays_between_the_planes_and_keeps_the_stream(run):
    scene, sim, m0, rec = run
    x = sim.fluid.x[:, 0]
    skin_advance = 0.5 * scene.skin + 2 * sim.dt * scene.channel.stream.U
    assert x.min() >= -skin_advance and x.max() < scene.channel.x_out + skin_advance
    assert np.mean(sim.fluid.v[:, 0]) == pytest.approx(scene.channel.stream.U, rel=0.01)
    cols = sim.columns
    for c in ("mass_in", "mass_out", "created", "deleted", "n_inflow_buffer", "n_outflow_buffer"):
        assert c in cols and c in sim.history[-1]


def test_closed_scenes_carry_no_open_boundary_code():
    import dataclasses

    from solver import Scene
    from solver.rhs import RightHandSide

    open_scene = channel_scene()
    fields = {f.name: getattr(open_scene, f.name) for f in dataclasses.fields(Scene)}
    sim = Simulation(Scene(**fields), t_end=0.01)
    assert type(sim.rhs) is RightHandSide
    assert not set(sim.columns) & {"mass_in", "mass_out", "created", "deleted"}
