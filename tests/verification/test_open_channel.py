"""Uniform open-channel flow at a coarse scale (acceptance of the inflow/outflow buffers, CI form).

config/cases/open_channel_ci.yaml: depth 10 dx, Fn = 0.8, 24 dx long, 3 layers in y,
start-up ramp of half a flow-through, then 2 flow-throughs measured after a quarter
flow-through of settling.  The thresholds are those of that acceptance; the full-resolution
run is validation/open_channel/run.py (numbers in docs/validation.md).  Both outflow
modes must meet them: the case's default (hydrostatic, behind its damping zone) and the
free outflow (the crossing fluid's state extrapolated), which must not disturb a flow
that the hydrostatic buffer matches exactly.  The two-band channel (``multi_resolution:``, a fine band
of 4 layers over coarse particles, both buffers holding both lattices) must meet them too: at the
seed's ratio 1.5 it meets all but the hydrostatic pressure (measured 1.38 % of rho g H against the 1 %
threshold; docs/validation.md, two-band section, gives the cause: the pressure-gradient sum of the
coarse lattice at h/dx 0.89), at ratio 1.33 all of them.
"""
from pathlib import Path

import numba
import pytest

from shipwave.config import load_scene
from shipwave.analysis.open_channel import UniformFlowProbe, acceptance
from shipwave.scenes import build_scene
from solver import Simulation

CASE = Path(__file__).resolve().parents[2] / "config" / "cases" / "open_channel_ci.yaml"


#: (outflow mode, two-band ratio or None)
RUNS = {"hydrostatic": ("hydrostatic", None), "free": ("free", None), "two-band 1.5": ("hydrostatic", 1.5),
        "two-band 1.33": ("hydrostatic", 1.33)}
TWO_BAND_DEPTH = 0.04  # 4 fine layers: one kernel support 3h = 0.04 m


@pytest.fixture(scope="module", params=list(RUNS))
def channel_run(request):
    mode, ratio = RUNS[request.param]
    threads = numba.get_num_threads()
    numba.set_num_threads(1)  # a few hundred rows per parallel region: thread wake-ups cost more than the work
    try:
        over = {"open_boundaries.outflow.mode": mode}
        if ratio is not None:
            over["multi_resolution"] = {"band_depth": TWO_BAND_DEPTH, "ratio": ratio}
        cfg = load_scene(CASE, overrides=over)
        assert cfg.open_boundaries.outflow_mode == mode
        scene = build_scene(cfg)
        ch = scene.channel
        flow_through = (ch.x_out - ch.x_in) / ch.stream.U
        t_start = ch.stream.ramp_time + 0.25 * flow_through
        sim = Simulation(scene, t_end=cfg.run.t_end, progress_interval_s=0)
        probe = UniformFlowProbe(t_start)
        sim.add_callback(probe, 0.02 * flow_through)
        rec = sim.run()
    finally:
        numba.set_num_threads(threads)
    return sim, rec, probe.metrics(sim), request.param


def test_run_covers_two_flow_throughs_after_the_start_up(channel_run):
    sim, rec, m, _ = channel_run
    assert rec["status"] == "completed"
    assert m["flow_throughs"] >= 2.0
    assert sim.boundary("open_channel").open.totals["entered"] > 0 and sim.boundary("open_channel").open.totals["deleted"] > 0


@pytest.mark.parametrize("name", ["surface_level_max_dev_over_depth", "mean_velocity_over_U", "count_drift",
                                  "mass_flux_imbalance", "pressure_max_err_over_rho_g_H"])
def test_uniform_flow_meets_the_acceptance_threshold(channel_run, name, request):
    sim, rec, m, run = channel_run
    if run == "two-band 1.5" and name == "pressure_max_err_over_rho_g_H":
        # strict: the mark fails the test the day the threshold is met, so the note cannot go stale
        request.applymarker(pytest.mark.xfail(strict=True, reason="the coarse band's pressure-gradient sum at "
                                              "h/dx 0.89 (measured 1.38 % against 1 %)"))
    value, threshold, passed = acceptance(m)[name]
    print(f"{run}: {name} = {value:.4g} (threshold {threshold:g})")  # the table of docs/validation.md (pytest -rP)
    assert passed, f"{name} = {value:.4g} (threshold {threshold:g})"


def test_count_fluctuates_by_at_most_about_one_inflow_plane(channel_run):
    sim, rec, m, _ = channel_run
    # planes enter whole while the outlet removes particles one by one: the spread's floor is one plane
    assert m["count_spread"] <= 1.5 * m["count_spread_floor_one_plane"]


def test_two_band_columns_and_a_fine_surface(channel_run):
    """The band columns exist exactly in the two-band runs; there the bands add up to the fluid at every
    row and no coarse particle comes within 2h of the free surface (the buffers are the fluid's neighbours,
    so the inlet and the outlet do not count as a surface)."""
    sim, rec, m, run = channel_run
    two_band = RUNS[run][1] is not None
    assert all(("n_coarse_near_surface" in r) == two_band for r in sim.history)
    if two_band:
        assert max(r["n_coarse_near_surface"] for r in sim.history) == 0
        assert all(r["n_fine"] + r["n_coarse"] == r["n_fluid"] for r in sim.history)
        assert min(r["n_coarse"] for r in sim.history) > 0
