"""Two-band standing wave, CI size: the sloshing tank's first mode at H/dx = 10 over 3 linear periods, one
resolution against the two bands (2 runs on one thread, ~30 s).

The case, the measurement and the full-size runs are validation/multi_resolution/standing_wave.py (its rows
and functions are used here) and shipwave/analysis/standing_wave.py; the numbers are in
validation/multi_resolution/standing_wave_metrics.json.  Linear theory (Lamb 1932, Arts. 227-228):
omega^2 = g k tanh kH, k = pi/L, T = 0.7474 s; the initial state is u = grad phi at the phase of zero
elevation.

The acceptance (the two-band period within 1 % of the single-resolution run's) is not met: the two-band
layout shortens the period, -12 % at this size (3 coarse layers 1.67 dx apart vertically, h/dx_coarse =
0.80), -2.6 % at H/dx = 20, -1.7 % at H/dx = 30, and damps the wave 2-3 times faster.  The target stays in
:func:`test_two_band_period_within_one_percent_of_single`, a strict expected failure: a fix shows as an
unexpected pass (and then :func:`test_two_band_period_and_decay_as_measured` fails, to be updated).
"""
import importlib.util
import math
from pathlib import Path

import numba
import numpy as np
import pytest

from shipwave.analysis import AnalysisError
from shipwave.analysis.standing_wave import (angular_frequency, fit_damped_cosine, initial_velocity, linear_period,
                                             modal_amplitude, viscous_decay_rate, wavenumber)

ROOT = Path(__file__).resolve().parents[2]


def _module():
    spec = importlib.util.spec_from_file_location("standing_wave", ROOT / "validation" / "multi_resolution"
                                                  / "standing_wave.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


sw = _module()
# the validation script's rows at the CI size and length (H/dx = 10, 3 periods)
SINGLE, TWO_BAND = "single, H/dx = 10", "two-band, H/dx = 10"
#: these rows' values in validation/multi_resolution/standing_wave_metrics.json
MEASURED = {"single T / T_linear": 1.0171, "single gamma / bulk": 1.26, "T two-band / single - 1": -0.1200,
            "two-band gamma / single": 2.50}


# ---------------------------------------------------------------------------------------- no run
def test_linear_period_and_decay():
    """T = 2 pi / sqrt(g k tanh kH): kH = pi/2 in the 0.4 m x 0.2 m tank; deep and shallow limits."""
    assert linear_period(0.4, 0.2) == pytest.approx(0.747446, rel=1e-6)
    k = wavenumber(0.4)
    assert angular_frequency(k, 100.0) == pytest.approx(math.sqrt(9.81 * k), rel=1e-12)  # deep water
    assert angular_frequency(k, 1e-4) == pytest.approx(k * math.sqrt(9.81e-4), rel=1e-6)  # shallow: c = sqrt(gH)
    assert viscous_decay_rate(1e-6, 2.0) == pytest.approx(8e-6)


def test_initial_velocity_is_the_potential_flow_of_the_mode():
    """u = grad phi: no flow through the walls and the bed, divergence- and curl-free, and w = d eta/dt at
    the still level (the kinematic condition: eta = a cos kx sin omega t)."""
    L, H, a = 0.4, 0.2, 0.01
    k, omega = wavenumber(L), angular_frequency(wavenumber(L), H)
    rng = np.random.default_rng(1)
    x = np.column_stack([rng.uniform(0, L, 200), rng.uniform(0, 0.03, 200), rng.uniform(0, H, 200)])
    e = 1e-6

    def u(p):
        return initial_velocity(p, L, H, a)

    def d(p, axis):
        dp = np.zeros(3)
        dp[axis] = e
        return (u(p + dp) - u(p - dp)) / (2 * e)

    scale = a * omega * k
    assert np.abs(d(x, 0)[:, 0] + d(x, 2)[:, 2]).max() < 1e-6 * scale  # div u
    assert np.abs(d(x, 2)[:, 0] - d(x, 0)[:, 2]).max() < 1e-6 * scale  # curl u
    walls = np.array([[0.0, 0.01, 0.1], [L, 0.01, 0.1], [0.1, 0.01, 0.0]])
    assert np.abs(u(walls)[:2, 0]).max() < 1e-15 and abs(u(walls)[2, 2]) < 1e-15
    top = np.column_stack([np.linspace(0, L, 9), np.zeros(9), np.full(9, H)])
    assert u(top)[:, 2] == pytest.approx(a * omega * np.cos(k * top[:, 0]), abs=1e-15)
    assert np.all(u(x)[:, 1] == 0.0)


def test_fit_recovers_a_damped_cosine():
    """Synthetic record: 4 periods, 1 % noise, the guess 5 % off; period to 1e-4, decay to 5 %."""
    rng = np.random.default_rng(2)
    t = np.linspace(0, 3.0, 200)
    omega, gamma = 8.4, 0.05
    s = 0.01 * np.exp(-gamma * t) * np.cos(omega * t - 1.5) + 2e-4 + 1e-4 * rng.standard_normal(t.size)
    fit = fit_damped_cosine(t, s, 1.05 * omega)
    assert fit["period_s"] == pytest.approx(2 * math.pi / omega, rel=1e-4)
    assert fit["decay_rate_1_s"] == pytest.approx(gamma, rel=0.05)
    assert fit["amplitude_m"] == pytest.approx(0.01, rel=0.01)
    assert fit["residual_rms_over_amplitude"] < 0.02
    with pytest.raises(AnalysisError, match="two periods"):
        fit_damped_cosine(t[t < 1.0], s[t < 1.0], omega)


def test_modal_amplitude_on_cell_centres():
    """The cos kx coefficient of a level offset plus modes 1 and 2 on 40 cell centres: exactly mode 1's."""
    L, n = 0.4, 40
    xc = (np.arange(n) + 0.5) * L / n
    k = wavenumber(L)
    eta = 0.005 + 0.01 * np.cos(k * xc) + 0.003 * np.cos(2 * k * xc)
    assert modal_amplitude(eta, xc, k) == pytest.approx(0.01, rel=1e-12)


# ---------------------------------------------------------------------------------------- the runs
@pytest.fixture(scope="module")
def runs():
    threads = numba.get_num_threads()
    # a few hundred particles: the parallel regions' thread wake-ups cost more than their work, and on
    # shared cores two threads ran 4 times slower than one (130 s against 30 s, the same numbers)
    numba.set_num_threads(1)
    try:
        return {name: sw.run_case(sw.ROWS[name])[0] for name in (SINGLE, TWO_BAND)}
    finally:
        numba.set_num_threads(threads)


def test_runs_oscillate_in_the_first_mode(runs):
    for name, m in runs.items():
        assert m["status"] == "completed", (name, m["error"])
        fit = m["end_wall_fit"]
        assert fit["n_periods"] > 0.8 * sw.CI_PERIODS, name
        assert 0.8 < m["amplitude_over_a"] < 1.1, name  # the wave started is the wave measured (0.84, 1.04)
        assert fit["residual_rms_over_amplitude"] < 0.15, name  # a damped cosine describes it (0.09, 0.004)
        # the end walls and the 40 columns' cos kx projection give the same period
        assert m["modal_fit"]["period_s"] == pytest.approx(m["period_s"], rel=2e-3), name
        gamma = m["decay_rate_1_s"]
        assert math.isfinite(gamma) and gamma > 5 * fit["decay_rate_1_s_stderr"], name  # decays, measurably
        assert m["decay_per_period"] < 0.2, name


def test_single_resolution_period_and_decay(runs):
    m = runs[SINGLE]
    # longer than linear theory at this resolution (1.004 at H/dx = 20): within twice the measured excess
    assert 1.0 < m["period_over_linear"] < 1.0 + 2 * (MEASURED["single T / T_linear"] - 1.0)
    # the scheme's damping: above the artificial viscosity's bulk 2 nu k^2 (the delta-term and the
    # surface add theirs), within twice the measured ratio
    bulk = m["viscous_decay_rate_bulk_1_s"]
    assert bulk < m["decay_rate_1_s"] < 2 * MEASURED["single gamma / bulk"] * bulk


def test_two_band_layout_and_surface(runs):
    m, single = runs[TWO_BAND], runs[SINGLE]
    assert m["particles_per_band"] == {"fine": 300, "coarse": 78}  # 20 x 3 x 5 fine, 13 x 2 x 3 coarse
    assert m["n_particles"] == 378 and single["n_particles"] == 600
    assert m["interface_z_m"] == pytest.approx(0.1)
    assert m["n_coarse_near_surface_max"] == 0  # the surface stays fine
    assert m["pair_interactions"] < 0.5 * single["pair_interactions"]  # 0.46 measured


def test_two_band_period_and_decay_as_measured(runs):
    """The default layout (h/dx_coarse = 0.80 vertically here): the period shorter than the
    single-resolution run's by the measured amount (-12 %) and the decay faster (2.5 times), each within a
    factor of 2 either way."""
    diff, _ = sw.period_difference(runs[TWO_BAND], runs[SINGLE])
    measured = MEASURED["T two-band / single - 1"]
    assert 2 * measured < diff < 0.5 * measured
    ratio = runs[TWO_BAND]["decay_rate_1_s"] / runs[SINGLE]["decay_rate_1_s"]
    assert 0.5 * MEASURED["two-band gamma / single"] < ratio < 2 * MEASURED["two-band gamma / single"]


@pytest.mark.xfail(strict=True, reason="the two-band layout at ratio 1.5 shortens the period: -12 % at this size, "
                   "-2.6 / -1.7 / -1.24 % at H/dx = 20 / 30 / 50 (validation/multi_resolution/standing_wave_metrics.json)")
def test_two_band_period_within_one_percent_of_single(runs):
    diff, _ = sw.period_difference(runs[TWO_BAND], runs[SINGLE])
    assert abs(diff) <= sw.TARGET
