"""Diagnostics of a two-band run (solver.multi_resolution): particles per band and coarse particles within
2h of the free surface as diagnostics columns, pair evaluations per band in run.json -- and none of it in a
single-resolution run."""
import json
from pathlib import Path

import numpy as np
import pytest

from shipwave.config import SceneError, load_scene
from shipwave.runner import run_scene
from shipwave.scenes import build_scene
from solver import Simulation, diagnostics
from solver.multi_resolution import LAMBDA_SURFACE, SurfaceIndicator, count_bands
from solver.outputs import boundary_records

CASES = Path(__file__).resolve().parents[3] / "config" / "cases"
TANK = CASES / "hydrostatic_tank.yaml"  # 0.2 x 0.2 m, depth 0.2 m; at scale 2: dx = 0.02, h = 0.0266 m


def _tank(t_end=None, **over):
    mr = {"multi_resolution": {"band_depth": 0.08}}  # 4 fine layers over 4 coarse ones: 400 + 196 particles
    extra = {"run.t_end": t_end, "run.diagnostics_interval": 0.005} if t_end is not None else {}
    return load_scene(TANK, scale=2.0, overrides={**mr, **extra, **over})


@pytest.fixture(scope="module")
def tank_run(tmp_path_factory):
    """The two-band tank for 0.02 s (20 steps), written as ``shipwave run`` writes it."""
    out = tmp_path_factory.mktemp("two_band_tank")
    rec = run_scene(_tank(t_end=0.02), out, quiet=True)
    assert rec["status"] == "completed"
    return out, rec


def _diagnostics(out):
    return np.genfromtxt(out / "diagnostics.csv", delimiter=",", names=True, skip_header=1)


def test_counts_are_the_layouts_and_no_coarse_particle_is_near_the_surface(tank_run):
    out, _ = tank_run
    d = _diagnostics(out)
    mr = json.loads((out / "run.json").read_text())["multi_resolution"]
    assert len(d) == 5  # every 0.005 s from 0
    assert (d["n_fine"] == mr["particles_per_band"]["fine"]).all() and mr["particles_per_band"]["fine"] == 400
    assert (d["n_coarse"] == mr["particles_per_band"]["coarse"]).all() and mr["particles_per_band"]["coarse"] == 196
    assert (d["n_coarse_near_surface"] == 0).all()


def _indicator(fluid, scene):
    return SurfaceIndicator(fluid.x, fluid.m / fluid.rho, scene.kernel, scene.h, scene.walls)


def test_the_surface_particles_are_the_top_layer_and_the_interface_is_interior():
    scene = build_scene(_tank())
    f = scene.fluid
    lam = _indicator(f, scene).eigenvalue
    top = np.isclose(f.x[:, 2], 0.19)
    print(f"lambda: top layer {lam[top].max():.3f}, below it {lam[~top].min():.3f}")  # pytest -rP
    assert lam[top].max() < LAMBDA_SURFACE < lam[~top].min()  # the walls' images keep the sides interior
    band = scene.boundaries[0]
    across = band.coarse(f.m) & (f.x[:, 2] > 0.1)  # the coarse layer under the interface
    assert lam[across].min() > 0.9  # volumes m/rho of each lattice: B stays ~I across the interface


def _with_coarse_particle_at(scene, z):
    """The tank's particles and one more coarse particle at height ``z`` [m], between four fine columns (a
    coarse particle moved there would leave a hole in the coarse lattice, an inner free surface)."""
    from solver import FluidParticles, concatenate

    f = scene.fluid
    k = np.nonzero(scene.boundaries[0].coarse(f.m))[0][0]
    extra = FluidParticles(x=np.array([[0.1, 0.1, z]]), v=np.zeros((1, 3)), rho=f.rho[k:k + 1], m=f.m[k:k + 1],
                           id=np.array([f.id.max() + 1]))
    g = concatenate([f, extra])  # the fine lattice's columns stand at odd multiples of 0.01 m
    return g, scene.boundaries[0].coarse(g.m)


@pytest.mark.parametrize("depth_h, expected", [(0.0, 1), (1.9, 1), (2.1, 0)])
def test_a_coarse_particle_near_the_surface_is_counted_within_2h(depth_h, expected):
    scene = build_scene(_tank())
    h, z_top = scene.h, 0.19  # the surface particles' layer
    f, coarse = _with_coarse_particle_at(scene, z_top - depth_h * h)
    n_fine, n_coarse, near = count_bands(f.x, f.m / f.rho, coarse, scene.kernel, h, scene.walls)
    assert (n_fine, n_coarse) == (400, 197)
    assert near == expected


def test_a_free_side_face_brings_the_coarse_particles_along_it_near_the_surface():
    """A column (the fluid fills half the tank in x): its face at x = 0.1 m is a free surface down to the
    floor, so the coarse particles along it count; skipping the fine band above the coarse particles
    (count_bands) gives the count of the indicator on every particle."""
    scene = build_scene(_tank(fluid=[{"box": {"min": [0.0, 0.0, 0.0], "max": [0.1, 0.2, 0.2]}}]))
    f = scene.fluid
    coarse = scene.boundaries[0].coarse(f.m)
    near = count_bands(f.x, f.m / f.rho, coarse, scene.kernel, scene.h, scene.walls)[2]
    full = _indicator(f, scene).within(2.0 * scene.h, coarse)
    assert near == int(full.sum()) > 0
    assert f.x[full, 0].min() > 0.1 - 2.0 * scene.h  # the face's particles, none elsewhere
    print(f"coarse particles within 2h of the free face: {near} of {int(coarse.sum())}")  # pytest -rP


def test_without_the_walls_images_the_side_walls_look_like_a_surface():
    """Negative control: the images are what keeps the coarse particles along the walls interior."""
    scene = build_scene(_tank())
    f = scene.fluid
    coarse = scene.boundaries[0].coarse(f.m)
    assert count_bands(f.x, f.m / f.rho, coarse, scene.kernel, scene.h, None)[2] > 0
    assert count_bands(f.x, f.m / f.rho, coarse, scene.kernel, scene.h, scene.walls)[2] == 0


def _brute_force_pairs(x, walls, radius):
    """Pairs 0 < r < R of each particle with the fluid and every mirror image in the walls (all
    combinations of one reflection per axis), O(N^2)."""
    options = []
    for a in range(3):
        opts = [None]
        opts += [("lo", a, w.position) for w in walls.planes if w.axis == a and w.side == "min"]
        opts += [("hi", a, w.position) for w in walls.planes if w.axis == a and w.side == "max"]
        options.append(opts)
    sources = []
    for ox in options[0]:
        for oy in options[1]:
            for oz in options[2]:
                xi = x.copy()
                for o in (ox, oy, oz):
                    if o is not None:
                        xi[:, o[1]] = 2.0 * o[2] - xi[:, o[1]]
                sources.append(xi)
    src = np.concatenate(sources)
    d2 = ((x[:, None, :] - src[None, :, :]) ** 2).sum(axis=2)
    return ((d2 < radius * radius) & (d2 > 0.0)).sum(axis=1)


def test_pair_evaluations_per_band_are_the_brute_force_count():
    scene = build_scene(_tank())
    sim = Simulation(scene, 1.0, progress_interval_s=0)
    band = sim.boundary("multi_resolution")
    f, rhs = sim.fluid, sim.rhs
    rhs.rebuild(f.x, f.v, f.rho, f.m)  # one evaluation of the right-hand side on the initial state
    rhs(f.x, f.v, f.rho, f.m, np.empty(f.n), np.empty((f.n, 3)))
    band.at_time(0.0)  # the stage clock after an evaluation: its pairs are counted
    band.at_time(0.0)  # and only once
    pairs = _brute_force_pairs(f.x, scene.walls, scene.support_radius)
    fine = f.x[:, 2] > scene.description["multi_resolution_layout"]["interface_z"]
    expected = {"fine": int(pairs[fine].sum()), "coarse": int(pairs[~fine].sum())}
    print(f"pairs per evaluation: {expected}")  # pytest -rP
    assert band.band_pair_evaluations == expected
    assert expected["coarse"] > 0 and expected["fine"] > 0


def test_run_json_records_the_runs_pair_evaluations_per_band(tank_run):
    out, rec = tank_run
    run = json.loads((out / "run.json").read_text())
    mr = run["multi_resolution"]
    total = mr["pair_evaluations_run_total"]
    # both passes visit the same pairs (Antuono's delta-term): run.json's count is twice the bands' sum
    assert 2 * (total["fine"] + total["coarse"]) == run["pair_interactions"] == rec["pair_interactions"]
    mean = mr["pair_evaluations_mean_per_rhs_evaluation"]
    assert mean["fine"] == pytest.approx(total["fine"] / run["rhs_evaluations"]) and run["rhs_evaluations"] == 80
    # the tank barely moves: each evaluation's pairs are the initial state's brute-force count to 0.1 %
    scene = build_scene(_tank())
    f = scene.fluid
    pairs = _brute_force_pairs(f.x, scene.walls, scene.support_radius)
    fine = f.x[:, 2] > mr["interface_z"]
    assert mean["fine"] == pytest.approx(pairs[fine].sum(), rel=1e-3)
    assert mean["coarse"] == pytest.approx(pairs[~fine].sum(), rel=1e-3)
    assert mr["particles_per_band"] == {"fine": 400, "coarse": 196} and mr["ratio"] == 1.5


def test_a_single_resolution_run_has_none_of_it(tmp_path):
    scene = build_scene(load_scene(TANK, scale=2.0))
    assert scene.boundaries == () and "multi_resolution_layout" not in scene.description
    sim = Simulation(scene, 1.0, progress_interval_s=0)
    assert sim.columns == list(diagnostics.COLUMNS) and sim.boundary("multi_resolution") is None
    assert boundary_records(sim) == {}


def test_bands_that_the_masses_cannot_tell_apart_are_refused():
    # ratio 1 in a block 0.19 m wide: 9.5 fine-spacings round to 10 coarse ones of 0.019 m, lighter than a fine cell
    cfg = _tank(**{"multi_resolution": {"band_depth": 0.08, "ratio": 1.0},
                   "fluid": [{"box": {"min": [0.0, 0.0, 0.0], "max": [0.19, 0.2, 0.2]}}]})
    with pytest.raises(SceneError) as err:
        build_scene(cfg)
    assert "multi_resolution.ratio" in str(err.value) and "cannot be told apart" in str(err.value)


def test_a_restarted_run_continues_the_counts(tmp_path):
    """The per-band pair counts are checkpoint state: a run restarted from its older checkpoint ends with
    the uninterrupted run's counts and diagnostics table."""
    import shutil

    from shipwave.restart import load_restart
    from solver.checkpoint import checkpoint_paths

    ref = tmp_path / "ref"
    run_scene(_tank(t_end=0.03), ref, quiet=True, checkpoint_interval=0.01)
    out = tmp_path / "restarted"
    shutil.copytree(ref, out)
    paths = checkpoint_paths(out)
    paths[-1].unlink()
    cfg, checkpoint, extra = load_restart(out, warn=lambda m: None)
    assert 0.0 < checkpoint[0] < 0.025  # continues from the older checkpoint, not the end
    run_scene(cfg, out, quiet=True, checkpoint_interval=0.01, resume=(checkpoint, extra))
    a, b = (json.loads((d / "run.json").read_text())["multi_resolution"] for d in (ref, out))
    assert b["pair_evaluations_run_total"] == a["pair_evaluations_run_total"]
    assert a["pair_evaluations_run_total"]["coarse"] > 0
    assert (out / "diagnostics.csv").read_bytes() == (ref / "diagnostics.csv").read_bytes()


def test_a_body_is_filled_for_the_surface_indicator():
    """The lattice inside a closed body: every point inside, within one support of the surface, at the
    given spacing (a 0.1 m cube at 0.02 m: the 5^3 = 125 cell centres, all within 3h = 0.08 m of a face)."""
    from solver.boundaries import SurfaceElements
    from solver.multi_resolution import body_interior

    cube = SurfaceElements.box(np.array([0.1, 0.1, 0.06]), np.array([0.2, 0.2, 0.16]), 0.02)
    x, V = body_interior(cube, 0.02, 0.08)
    assert x.shape == (125, 3)
    assert np.all((x > [0.1, 0.1, 0.06]) & (x < [0.2, 0.2, 0.16]))
    np.testing.assert_allclose(V, 0.02**3)
    x_near, _ = body_interior(cube, 0.02, 0.025)  # only the points within 0.025 m of a face: not the 27 inner
    assert x_near.shape[0] == 125 - 27
    assert body_interior(None, 0.02, 0.08)[0].shape == (0, 3)
