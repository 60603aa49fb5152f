"""Hull-profile metrics and units, and the Wigley resistance series (U. Tokyo and SRI experiments, McCarthy 1985,
as digitised from Hendrix & Noblesse)."""
import numpy as np
import pytest

from shipwave.analysis import AnalysisError
from shipwave.analysis import hull_profile as hp
from shipwave.analysis import resistance as rs


def test_profile_files_deduplicated_and_bow_peaks():
    ut, sri = hp.read_profile(0.25)["U. Tokyo"], hp.read_profile(0.25)["SRI"]
    assert np.all(np.diff(ut[0]) > 0.02)  # near-duplicate pairs (< 0.001 L apart) merged, 0.025 L stations
    assert ut[0][0] == pytest.approx(0.0, abs=0.002) and ut[0][-1] == pytest.approx(1.0, abs=0.002)  # FP 0, AP 1
    # bow peaks of the digitised U. Tokyo and SRI profiles: 0.395 (U. Tokyo), 0.44 (SRI) at Fn 0.25, 0.31 at 0.354
    assert hp.bow_peak(*ut) == pytest.approx(0.395, abs=0.001)
    assert hp.bow_peak(*sri) == pytest.approx(0.44, abs=0.001)
    assert hp.bow_peak(*hp.read_profile(0.354)["U. Tokyo"]) == pytest.approx(0.31, abs=0.002)
    assert set(hp.read_profile(0.408)) == {"U. Tokyo"}
    with pytest.raises(AnalysisError, match="--fn 0.3"):
        hp.profile_file(0.3)


def test_unit_conversion_round_trip():
    # Fn 0.316, L = g = 1: U^2 = 0.099856, so eta = 0.01 -> 2 g eta/U^2 = 0.200288; bow at 0
    xi, z = hp.to_profile_units([0.0, 0.25, 1.0], [0.01, 0.0, -0.005], 0.316, 1.0, 1.0)
    assert xi == pytest.approx([0.0, 0.25, 1.0]) and z == pytest.approx([0.02 / 0.099856, 0.0, -0.01 / 0.099856])
    # SI: L = 2.5 m, g = 9.81, bow at x = -1.25 (midship origin)
    x, eta = np.linspace(-1.25, 1.25, 11), np.linspace(-0.01, 0.02, 11)
    xi, z = hp.to_profile_units(x, eta, 0.25, 2.5, 9.81, x_bow=-1.25)
    assert xi[0] == 0.0 and xi[-1] == pytest.approx(1.0)
    assert z[-1] == pytest.approx(2 * 9.81 * 0.02 / (0.25**2 * 9.81 * 2.5))
    back = hp.from_profile_units(xi, z, 0.25, 2.5, 9.81, x_bow=-1.25)
    assert back[0] == pytest.approx(x) and back[1] == pytest.approx(eta)


def test_experiment_against_itself():
    xe, ze = hp.read_profile(0.316)["U. Tokyo"]
    m = hp.profile_metrics(xe, ze, xe, ze)
    assert m["rms"] == 0.0 and m["nrms_bow_peak"] == 0.0
    assert m["correlation"] == pytest.approx(1.0) and m["phase_lag_xi"] == pytest.approx(0.0, abs=1e-12)
    assert m["n_stations"] == xe.size and m["bow_peak_exp"] == pytest.approx(0.329, abs=1e-3)


@pytest.mark.parametrize("shift", [0.02, -0.035])
def test_shifted_copy_lag_recovered(shift):
    # the U. Tokyo profile moved aft by `shift` (x/L), sampled like an SPH profile every 0.005 L:
    # measured lag errors 5e-6 (+0.02) and 7e-6 (-0.035); r 0.959 / 0.944
    xe, ze = hp.read_profile(0.316)["U. Tokyo"]
    xs = np.arange(0.0, 1.0, 0.005)
    zs = np.interp(xs - shift, xe, ze)
    m = hp.profile_metrics(xs, zs, xe, ze)
    assert m["phase_lag_xi"] == pytest.approx(shift, abs=2e-5)
    assert 0.9 < m["correlation"] < 0.97 and m["nrms_bow_peak"] > 0.1


def test_profile_metrics_need_overlap():
    xe, ze = hp.read_profile(0.316)["U. Tokyo"]
    with pytest.raises(AnalysisError, match="--length"):
        hp.profile_metrics(xe + 5.0, ze, xe, ze)


# 10^3 Cw of the SRI and U. Tokyo resistance tests (McCarthy 1985) interpolated in Fn from the copied files
# (SRI, UT1, UT2, UT3)
TABLE = {0.250: (0.87, 1.07, 0.98, 0.92), 0.267: (1.17, 1.30, 1.30, 1.15), 0.289: (1.42, 1.49, 1.49, 1.46),
         0.300: (1.45, 1.49, 1.53, 1.48), 0.316: (1.36, 1.44, 1.45, 1.47), 0.350: (1.39, 1.51, 1.50, 1.46),
         0.354: (1.45, 1.52, 1.54, 1.48), 0.400: (None, 2.14, None, None)}


def test_resistance_series_at_fn_0316_to_the_stated_digits():
    e = rs.experimental_cw(0.316)
    assert {k: round(1e3 * v, 2) for k, v in e["series"].items()} == {"SRI": 1.36, "UT1": 1.44, "UT2": 1.45,
                                                                       "UT3": 1.47}
    assert e["n"] == 4 and 1e3 * e["mean"] == pytest.approx(1.428, abs=5e-4)
    assert 1e3 * e["spread"] == pytest.approx(1.466 - 1.355, abs=1e-3)


@pytest.mark.parametrize("fn", sorted(TABLE))
def test_resistance_series_reproduce_the_table(fn):
    e = rs.experimental_cw(fn)
    for name, want in zip(("SRI", "UT1", "UT2", "UT3"), TABLE[fn]):
        got = e["series"][name]
        if want is None:
            assert got is None
        else:  # two decimals, with the half-unit of the last digit (1.495 -> 1.49 in the table)
            assert 1e3 * got == pytest.approx(want, abs=0.0051)


def test_resistance_relative_differences():
    sim = {"cw_pressure": 1.5e-3, "cw_reaction": None}
    r = rs.resistance_comparison(sim, 0.316, michell_cw=1.832e-3)
    e = rs.experimental_cw(0.316)
    assert r["relative"]["cw_pressure"]["experimental_mean"] == pytest.approx(1.5e-3 / e["mean"] - 1)
    assert r["relative"]["cw_pressure"]["SRI"] == pytest.approx(1.5e-3 / e["series"]["SRI"] - 1)
    assert r["relative"]["cw_pressure"]["michell"] == pytest.approx(1.5 / 1.832 - 1)
    assert r["relative"]["cw_reaction"]["experimental_mean"] is None
    assert rs.experimental_cw(0.6)["mean"] is None
