"""Two-band layout (``multi_resolution:``): fine particles in a band under the still-water level, coarse
particles below, one smoothing length; the lattices fill each block exactly, without gap or overlap,
in the hydrostatic state with each particle's own volume; bad settings are refused with the key."""
from pathlib import Path

import numpy as np
import pytest

from shipwave.config import SceneError, load_scene
from shipwave.scenes import build_scene, two_band_fluid

CASES = Path(__file__).resolve().parents[3] / "config" / "cases"
TANK = CASES / "hydrostatic_tank.yaml"  # 0.2 x 0.2 m, depth 0.2 m


def _tank(scale=2.0, **mr):
    return load_scene(TANK, scale=scale, overrides={"multi_resolution": {"band_depth": 0.08, **mr}})


def test_bands_fill_the_block_exactly():
    cfg = _tank()
    fluid, rec = two_band_fluid(cfg, 9.81)
    dx = cfg.numerics.dx
    assert rec["band_depth"] == pytest.approx(0.08) and rec["interface_z"] == pytest.approx(0.12)
    V = fluid.m / fluid.rho
    assert V.sum() == pytest.approx(0.2**3, rel=1e-12)  # the volumes tile the block
    fine = fluid.x[:, 2] > rec["interface_z"]
    assert fine.sum() == rec["particles_per_band"]["fine"] == 10 * 10 * 4
    assert (~fine).sum() == rec["particles_per_band"]["coarse"] == 7 * 7 * 4
    np.testing.assert_allclose(V[fine], dx**3, rtol=1e-12)
    sx, sy, sz = rec["coarse_spacing"][0]
    assert sx == pytest.approx(0.2 / 7) and sz == pytest.approx(0.03) and 1.4 < sx / dx < 1.5
    np.testing.assert_allclose(V[~fine], sx * sy * sz, rtol=1e-12)
    # each lattice's outer layer lies half its spacing inside the walls and the interface: no gap, no overlap
    zc, zf = fluid.x[~fine, 2], fluid.x[fine, 2]
    assert zc.min() == pytest.approx(sz / 2) and zc.max() == pytest.approx(0.12 - sz / 2)
    assert zf.min() == pytest.approx(0.12 + dx / 2) and zf.max() == pytest.approx(0.2 - dx / 2)
    assert fluid.x[~fine, 0].max() == pytest.approx(0.2 - sx / 2)
    assert len(np.unique(fluid.id)) == fluid.n


def test_hydrostatic_state_and_one_smoothing_length():
    cfg = _tank()
    scene = build_scene(cfg)
    g, rho0, c0 = 9.81, cfg.physics.rho0, cfg.physics.c0
    p = scene.eos.pressure(scene.fluid.rho)
    np.testing.assert_allclose(p, rho0 * g * (0.2 - scene.fluid.x[:, 2]), rtol=1e-9, atol=1e-9)
    assert scene.h == pytest.approx(cfg.numerics.h_over_dx * cfg.numerics.dx)
    assert scene.fluid.n == 596


def test_band_rounded_to_whole_fine_layers_at_any_scale():
    cfg = _tank(scale=1.5)  # dx = 0.015: 0.08 m -> 5 layers = 0.075 m
    _, rec = two_band_fluid(cfg, 9.81)
    assert rec["band_depth"] == pytest.approx(0.075)


@pytest.mark.parametrize("over, key, text", [
    ({"multi_resolution": {"band_depth": 0.03}}, "multi_resolution.band_depth", "kernel support"),
    ({"multi_resolution": {"band_depth": 0.19}}, "multi_resolution.band_depth", "no coarse layer"),
    ({"multi_resolution": {"band_depth": 0.08, "ratio": 2.5}}, "multi_resolution.ratio", "2"),
    ({"multi_resolution": {"band_depth": 0.08}, "fluid": [{"box": {"min": [0, 0, 0], "max": [0.1, 0.2, 0.2]}},
                                                       {"box": {"min": [0.1, 0, 0], "max": [0.2, 0.2, 0.15]}}]},
     "multi_resolution", "still water"),
])
def test_bad_settings_are_refused_with_the_key(over, key, text):
    with pytest.raises(SceneError) as err:
        load_scene(TANK, scale=2.0, overrides=over)
    assert key in str(err.value) and text in str(err.value) and "Fix:" in str(err.value)


def _channel(scene_file="open_channel_ci.yaml", **over):
    return load_scene(CASES / scene_file, overrides={"multi_resolution": {"band_depth": 0.04, "ratio": 1.5}, **over})


def _planes(x):
    return np.unique(np.round(x, 9))


def test_open_channel_lattices_continue_through_both_buffers():
    """The two-band channel: the fluid, the inflow buffer and the outflow buffer's fill lie on one fine and
    one coarse lattice each (planes x_in + (k + 1/2) s_x), the inflow holds both at their own spacings, and
    every particle keeps its lattice's cell volume."""
    cfg = _channel()
    scene = build_scene(cfg)
    ch, dx = scene.channel, cfg.numerics.dx
    cb = ch.coarse_band
    assert cb.z_interface == pytest.approx(0.06) and cb.spacing == pytest.approx((0.015, 0.015, 0.015))
    f = scene.fluid
    fine = f.x[:, 2] > cb.z_interface
    for sel, s in ((fine, dx), (~fine, cb.spacing[0])):
        k = (f.x[sel, 0] - ch.x_in) / s - 0.5
        np.testing.assert_allclose(k, np.round(k), atol=1e-9)  # one lattice from the inlet through the outflow fill
        np.testing.assert_allclose(np.diff(_planes(f.x[sel, 0])), s, rtol=1e-9)  # no missing plane anywhere
    np.testing.assert_allclose((f.m / f.rho)[fine], dx**3, rtol=1e-12)
    np.testing.assert_allclose((f.m / f.rho)[~fine], np.prod(cb.spacing), rtol=1e-12)
    o = scene.open_state()
    lat_f, lat_c = o.inflow.lattices
    assert lat_f.spacing == (dx, dx, dx) and lat_c.spacing == cb.spacing
    z = o.inflow.xi[:, 2]
    assert set(_planes(z[z > cb.z_interface])) == set(_planes(f.x[fine, 2]))  # the fluid's fine layers
    assert set(_planes(z[z < cb.z_interface])) == set(_planes(f.x[~fine, 2]))  # and coarse layers
    for k, lat in enumerate((lat_f, lat_c)):
        xs = o.inflow.xi[(z > cb.z_interface) if k == 0 else (z < cb.z_interface), 0]
        assert xs.max() == pytest.approx(ch.x_in - lat.dx / 2)  # the plane before the fluid's first one
        np.testing.assert_allclose(np.diff(_planes(xs)), lat.dx, rtol=1e-9)
        assert ch.x_in - xs.min() >= scene.support_radius + scene.skin  # the inlet fluid's full support


def test_fine_band_not_a_whole_number_of_dx_long_joins_the_outflow_fill():
    """A channel 0.245 m long (24.5 fine dx, 16.3 coarse spacings): the coarse lattice is fitted to the length,
    the fine one runs on from the inlet and the outflow fill continues it without a gap."""
    cfg = _channel(**{"open_boundaries.outflow.position": 0.245, "fluid.0.box.max": [0.245, 0.03, 0.1]})
    scene = build_scene(cfg)
    f, dx, ch = scene.fluid, cfg.numerics.dx, scene.channel
    fine = f.x[:, 2] > ch.coarse_band.z_interface
    np.testing.assert_allclose(np.diff(_planes(f.x[fine, 0])), dx, rtol=1e-9)
    assert (0.245 / 16) == pytest.approx(ch.coarse_band.spacing[0])


def test_a_coarse_block_off_the_channel_lattice_is_refused():
    blocks = [{"box": {"min": [0.0, 0.0, 0.0], "max": [0.13, 0.03, 0.1]}},
              {"box": {"min": [0.13, 0.0, 0.0], "max": [0.24, 0.03, 0.1]}}]
    with pytest.raises(SceneError) as err:
        build_scene(_channel(fluid=blocks))
    msg = str(err.value)
    assert "fluid[0].box" in msg and "coarse spacings" in msg and "Fix:" in msg


@pytest.mark.parametrize("name, fine", [("test6", 0.0025 / 1.5), ("test7", 0.0025 / 3)])
def test_seed_two_band_cases(name, fine):
    """Test6/Test7 (Table III): Test4's domain and hull, the fine band at the seed's dx/L under a coarse
    lattice 1.5 x wider, t_f 4; the seed's band 0.25 D holds a kernel support at scale 1, and at a coarse
    scale the file says to widen it (the check refuses the thin band with the key and the fix)."""
    cfg = load_scene(CASES / f"{name}.yaml")
    t4 = load_scene(CASES / "test4.yaml")
    assert cfg.numerics.dx == pytest.approx(fine) and cfg.multi_resolution.ratio == 1.5
    assert cfg.multi_resolution.band_depth == pytest.approx(0.25 * 0.063, rel=1e-3)
    assert cfg.run.t_end == 4.0 and cfg.domain == t4.domain and cfg.bodies == t4.bodies
    with pytest.raises(SceneError) as err:
        load_scene(CASES / f"{name}.yaml", scale=8 if name == "test6" else 16)
    assert "multi_resolution.band_depth" in str(err.value) and "kernel support" in str(err.value)


def test_test6_coarse_band_is_test4_lattice_at_scale_8():
    """At the Table III campaign's scale (8, with its band of fine layers) Test6's coarse particles lie on
    Test4's lattice in x and y (0.02), the seed's 'same discretisation of the low-resolution region'."""
    import yaml

    campaign = yaml.safe_load((CASES.parent / "campaigns" / "table_III.yaml").read_text())
    band = campaign["cases"]["test6"]["set"]["multi_resolution.band_depth"]
    assert band / (0.02 / 1.5) == pytest.approx(round(band / (0.02 / 1.5)))  # whole fine layers
    cfg = load_scene(CASES / "test6.yaml", scale=8, overrides={"multi_resolution.band_depth": band})
    cb = build_scene(cfg).channel.coarse_band
    assert cb.spacing[0] == pytest.approx(0.02) and cb.spacing[1] == pytest.approx(0.02)
    assert cb.z_interface == pytest.approx(-band)


def test_relaxation_with_two_bands_and_a_body_is_refused():
    with pytest.raises(SceneError) as err:
        load_scene(CASES / "hydrostatic_box.yaml", overrides={"multi_resolution": {"band_depth": 0.2}})
    msg = str(err.value)
    assert "relaxation" in msg and "packing: {iterations: 60}" in msg and "Fix:" in msg
    load_scene(CASES / "hydrostatic_box.yaml", overrides={"multi_resolution": {"band_depth": 0.2},
                                                        "relaxation": None, "packing": {"iterations": 60}})
