"""Two-band standing wave: the period of a sloshing tank's first mode with the band interface under the wave.

Usage (from the repository root; the 24 rows take ~65 min on 2 idle cores, the longest, one resolution at
H/dx = 50, 24 min; each row's wall_time_s in the JSON; ``--only NAME ...`` runs some, ``--only`` alone
recomputes the comparisons):

    python validation/multi_resolution/standing_wave.py --out results/validation/multi_resolution/standing_wave \\
        --json validation/multi_resolution/standing_wave_metrics.json [--only NAME ...] [--periods N]

The acceptance (seed section V.B): a standing wave with the band interface below it keeps its period
within 1 % of the single-resolution fine run; the decay rate is reported.

**The case.**  ``config/cases/hydrostatic_tank.yaml`` (mirror walls on the four sides and the bed, open
top) overridden to a quasi-2D tank: length L = 0.4 m, depth H = 0.2 m (kH = pi/2, an intermediate depth:
the orbital motion reaches the bed at cosh(0)/cosh(kH) = 0.40 of its surface value), a slab of 3 fine
layers in y between two mirror walls (the flow keeps its layers identical, so it is 2D; the wall images
complete every support across 3 layers).  The first mode, k = pi/L, amplitude a = 0.05 H (a k = 0.079),
starts from the still-water lattice with the linear velocity u = grad phi at the phase of zero elevation
(:func:`shipwave.analysis.standing_wave.initial_velocity`; the surface is flat and the pressure
hydrostatic then, so this is the wave's exact linear state).  Linear theory (Lamb 1932, Arts. 227-228):
omega^2 = g k tanh kH, T = 2 pi / omega = 0.7474 s.

**The rows** (:data:`ROWS`; 6 periods, the CI rows 3):

* ``single, H/dx = 20``: one resolution at dx = 0.01 m, h = 1.33 dx (the reference);
* ``two-band, H/dx = 20``: ``multi_resolution: {band_depth: 5 dx, ratio: 1.5}``: fine particles in the 5
  layers under the surface, coarse ones about 1.5 dx apart below (the interface at z = 0.75 H, where the
  wave's horizontal velocity is still 0.71 of its surface value: the coarse band carries most of the
  flow); one h everywhere; and the band 8 dx deep (the still-water tank's, validation/multi_resolution/tank.py);
* the resolution: H/dx = 30 (the band 8 layers, 0.053 m), H/dx = 50 (13 layers, 0.052 m) and H/dx = 10
  (the CI size and length, tests/verification/test_two_band_standing_wave.py; also at a/H = 0.025);
* the coarse spacing 1.33 dx instead of the seed's 1.5 dx (h/dx_coarse = 1.0) at H/dx = 20 and 30;
* the kernel's width against the coarse spacing: h/dx = 2 (Gaussian; h/dx_coarse = 1.33, 3.4 times the
  neighbours) and the Wendland C2 kernel at h/dx = 2 (support 2h = 4 dx, the default's neighbour count),
  each in both layouts; one resolution at the coarse band's h/dx (Gaussian 1.33/1.5 = 0.887 at H/dx = 13
  and 20, Wendland 2/1.5 = 1.333 at H/dx = 20) against its default.

**Measured** (:mod:`shipwave.analysis.standing_wave`): the elevation at the two end walls every T/50 by the
colour-function level set, s = (eta(0) - eta(L))/2 (the odd modes), fitted by a damped cosine
A exp(-gamma t) cos(omega t + phase) + c over the whole run: the period 2 pi/omega and the decay rate
gamma with their standard errors, the same fit of the cos(kx) projection of 40 columns across the tank
(a cross-check), the period ratios of :data:`COMPARISONS`, the particles per band, the coarse particles
within 2h of the free surface (max over the run), the pair evaluations and the wall time.  For context:
the linear period, and the bulk viscous decay 2 nu k^2 (Lamb, Art. 348) of the artificial viscosity's
nu = alpha h c0 / 10 (the density diffusion and the surface add to the scheme's).

**Result** (standing_wave_metrics.json): the acceptance is not met.  The two-band period is shorter than
the single-resolution one's by 2.6 % at H/dx = 20 (2.2 % with the band 8 dx deep), 1.7 % at H/dx = 30,
1.24 % at H/dx = 50, 12 % at H/dx = 10, and the wave decays 2.2-3 times faster; at ratio 1.33 by 1.0 % at
H/dx = 20 and 0.65 % at H/dx = 30 (within the target), decaying 1.2-1.3 times faster.  Not the amplitude (halving a moves the
two-band period by -0.17 +- 0.32 %) nor the measurement (the modal fit agrees to 0.06 %).  A lattice whose
kernel is narrow against its spacing is the main part: one resolution at the coarse band's h/dx = 0.887 is
3.0 % short at H/dx = 20 (4.7 % at H/dx = 13), the Wendland kernel at h/dx = 1.333 3.6 %; widening the
kernel against the coarse spacing, Gaussian h/dx = 2, leaves the two-band period 1.05 +- 0.06 % short at
H/dx = 20 (0.26 % at H/dx = 10) with the single-resolution decay (x 1.07); the Wendland kernel at h/dx = 2
(as narrow as the default) 2.2 %.
"""
import datetime
import json
import math
import sys
import time
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "validation" / "stability"))
from envelope import Metrics, parse_args  # noqa: E402  (the shared --out/--json/--only and metrics document)

SCENE = ROOT / "config" / "cases" / "hydrostatic_tank.yaml"
LENGTH = 0.4  # m, L: kH = pi/2 with the depth below
DEPTH = 0.2  # m, H (the scene's)
AMPLITUDE = 0.05 * DEPTH  # m, a: a/H = 0.05, a k = 0.079 (linear)
SLAB_LAYERS = 3  # fine layers across the quasi-2D slab (y)
BAND_LAYERS = 5  # fine layers of the two-band runs' band (>= 3h = 3.99 dx, the scene check)
RATIO = 1.5
N_PERIODS = 6.0
CI_PERIODS = 3.0
SAMPLES_PER_PERIOD = 50
N_COLUMNS = 40  # columns across the tank of the modal cross-check
TARGET = 0.01  # |T_two-band / T_single - 1| (the acceptance)

#: the runs: H/dx, one resolution or the two bands, and what differs from the defaults (h/dx = 1.33, the band
#: of BAND_LAYERS fine layers, a = AMPLITUDE)
ROWS = {
    # the acceptance
    "single, H/dx = 20": {"n": 20},
    "two-band, H/dx = 20": {"n": 20, "two_band": True},
    "two-band, H/dx = 20, band 8 dx": {"n": 20, "two_band": True, "band_layers": 8},  # the still-water tank's band
    # the Wendland C2 kernel at h/dx = 2 (h/dx_coarse = 1.33; its support 2h = 4 dx holds as many neighbours
    # as the default Gaussian's 3h at h/dx = 1.33); the band 6 layers (the scene check asks 3h = 6 dx)
    "single, H/dx = 20, Wendland C2 h/dx = 2": {"n": 20, "kernel": "wendland_c2", "h_over_dx": 2.0},
    "two-band, H/dx = 20, Wendland C2 h/dx = 2": {"n": 20, "two_band": True, "kernel": "wendland_c2",
                                                  "h_over_dx": 2.0, "band_layers": 6},
    "single, H/dx = 20, Wendland C2 h/dx = 1.333": {"n": 20, "kernel": "wendland_c2", "h_over_dx": 2.0 / RATIO},
    # the Gaussian at h/dx = 2 (h/dx_coarse = 1.33, 3.4 times the neighbours), the band 6 layers (3h)
    "single, H/dx = 20, h/dx = 2": {"n": 20, "h_over_dx": 2.0},
    "two-band, H/dx = 20, h/dx = 2": {"n": 20, "two_band": True, "h_over_dx": 2.0, "band_layers": 6},
    # the resolution: H/dx = 30 with the band about as deep as at H/dx = 20 (8 layers, 0.053 m)
    "single, H/dx = 30": {"n": 30},
    "two-band, H/dx = 30, band 8 dx": {"n": 30, "two_band": True, "band_layers": 8},
    # and H/dx = 50 (the band 13 layers, 0.052 m): does the gap keep closing with dx?
    "single, H/dx = 50": {"n": 50},
    "two-band, H/dx = 50, band 13 dx": {"n": 50, "two_band": True, "band_layers": 13},
    # the coarse spacing 1.33 dx (h/dx_coarse = 1.0 in x and z; the slab's 3 fine layers in y stay 2 coarse ones)
    "two-band, H/dx = 20, ratio 1.33": {"n": 20, "two_band": True, "ratio": 1.33},
    "two-band, H/dx = 30, band 8 dx, ratio 1.33": {"n": 30, "two_band": True, "band_layers": 8, "ratio": 1.33},
    # H/dx = 10, 3 periods: the CI size and length (tests/verification/test_two_band_standing_wave.py runs
    # the first two), then the wider kernels (the band 3h = 6 fine layers deep) and the amplitude halved
    "single, H/dx = 10": {"n": 10, "periods": CI_PERIODS},
    "two-band, H/dx = 10": {"n": 10, "two_band": True, "periods": CI_PERIODS},
    "single, H/dx = 10, h/dx = 2": {"n": 10, "h_over_dx": 2.0, "periods": CI_PERIODS},
    "two-band, H/dx = 10, h/dx = 2": {"n": 10, "two_band": True, "h_over_dx": 2.0, "band_layers": 6,
                                      "periods": CI_PERIODS},
    "two-band, H/dx = 10, a/H = 0.025": {"n": 10, "two_band": True, "amplitude": 0.025 * DEPTH, "periods": CI_PERIODS},
    "single, H/dx = 10, Wendland C2 h/dx = 2": {"n": 10, "kernel": "wendland_c2", "h_over_dx": 2.0,
                                                "periods": CI_PERIODS},
    "two-band, H/dx = 10, Wendland C2 h/dx = 2": {"n": 10, "two_band": True, "kernel": "wendland_c2",
                                                  "h_over_dx": 2.0, "band_layers": 6, "periods": CI_PERIODS},
    # one resolution at the coarse band's h/dx = 1.33/1.5 against the default h/dx
    "single, H/dx = 13": {"n": 13},
    "single, H/dx = 13, h/dx = 0.887": {"n": 13, "h_over_dx": 1.33 / RATIO},
    "single, H/dx = 20, h/dx = 0.887": {"n": 20, "h_over_dx": 1.33 / RATIO},
}
#: period ratios reported (label: numerator row, denominator row); the first is the acceptance
COMPARISONS = {
    "two-band / single, H/dx = 20": ("two-band, H/dx = 20", "single, H/dx = 20"),
    "two-band band 8 dx / single, H/dx = 20": ("two-band, H/dx = 20, band 8 dx", "single, H/dx = 20"),
    "two-band / single, H/dx = 20, Wendland C2 h/dx = 2": ("two-band, H/dx = 20, Wendland C2 h/dx = 2",
                                                           "single, H/dx = 20, Wendland C2 h/dx = 2"),
    "single Wendland C2 h/dx = 1.333 / 2, H/dx = 20": ("single, H/dx = 20, Wendland C2 h/dx = 1.333",
                                                       "single, H/dx = 20, Wendland C2 h/dx = 2"),
    "two-band / single, H/dx = 20, h/dx = 2": ("two-band, H/dx = 20, h/dx = 2", "single, H/dx = 20, h/dx = 2"),
    "two-band band 8 dx / single, H/dx = 30": ("two-band, H/dx = 30, band 8 dx", "single, H/dx = 30"),
    "two-band band 13 dx / single, H/dx = 50": ("two-band, H/dx = 50, band 13 dx", "single, H/dx = 50"),
    "two-band ratio 1.33 / single, H/dx = 20": ("two-band, H/dx = 20, ratio 1.33", "single, H/dx = 20"),
    "two-band band 8 dx ratio 1.33 / single, H/dx = 30": ("two-band, H/dx = 30, band 8 dx, ratio 1.33",
                                                          "single, H/dx = 30"),
    "two-band / single, H/dx = 10": ("two-band, H/dx = 10", "single, H/dx = 10"),
    "two-band / single, H/dx = 10, h/dx = 2": ("two-band, H/dx = 10, h/dx = 2", "single, H/dx = 10, h/dx = 2"),
    "two-band / single, H/dx = 10, Wendland C2 h/dx = 2": ("two-band, H/dx = 10, Wendland C2 h/dx = 2",
                                                           "single, H/dx = 10, Wendland C2 h/dx = 2"),
    "two-band a/H = 0.025 / a/H = 0.05, H/dx = 10": ("two-band, H/dx = 10, a/H = 0.025", "two-band, H/dx = 10"),
    "single h/dx = 0.887 / 1.33, H/dx = 13": ("single, H/dx = 13, h/dx = 0.887", "single, H/dx = 13"),
    "single h/dx = 0.887 / 1.33, H/dx = 20": ("single, H/dx = 20, h/dx = 0.887", "single, H/dx = 20"),
}


def overrides(case):
    """Scene overrides of the quasi-2D tank of a :data:`ROWS` entry (H/dx ``n``, one resolution or the two bands)."""
    dx = DEPTH / case["n"]
    width = SLAB_LAYERS * dx
    over = {"numerics.dx": dx, "domain.max": [LENGTH, width, DEPTH + 0.05],
            "fluid.0.box.max": [LENGTH, width, DEPTH]}
    if case.get("h_over_dx") is not None:
        over["numerics.h_over_dx"] = case["h_over_dx"]
    if case.get("kernel") is not None:
        over["numerics.kernel"] = case["kernel"]
    if case.get("two_band"):
        over["multi_resolution"] = {"band_depth": case.get("band_layers", BAND_LAYERS) * dx,
                                    "ratio": case.get("ratio", RATIO)}
    return over


def build(case):
    """``(cfg, scene)``: the tank of a :data:`ROWS` entry with the standing wave's initial velocity set on
    the built scene."""
    from shipwave.analysis.standing_wave import initial_velocity
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cfg = load_scene(SCENE, overrides=overrides(case))
    scene = build_scene(cfg)
    g = abs(cfg.physics.gravity[2])
    scene.fluid.v[:] = initial_velocity(scene.fluid.x, LENGTH, DEPTH, case.get("amplitude", AMPLITUDE), g)
    return cfg, scene


def run_case(case, n_periods=N_PERIODS):
    """One run of a :data:`ROWS` entry, ``n_periods`` linear periods long unless the entry gives its own
    ``periods``; returns ``(metrics, recorder, simulation)``."""
    from shipwave.analysis.standing_wave import (ElevationRecorder, angular_frequency, fit_damped_cosine,
                                                 linear_period, viscous_decay_rate, wavenumber)
    from shipwave.extract.images import walls_from_scene
    from solver import Simulation

    cfg, scene = build(case)
    g = abs(cfg.physics.gravity[2])
    k = wavenumber(LENGTH)
    omega, period = angular_frequency(k, DEPTH, g), linear_period(LENGTH, DEPTH, g)
    t_end = case.get("periods", n_periods) * period
    walls = walls_from_scene(cfg.to_dict())
    rec_cb = ElevationRecorder(walls, 0.5 * SLAB_LAYERS * scene.dx, scene.dx, N_COLUMNS)
    sim = Simulation(scene, t_end=t_end, diagnostics_interval=period / 10, progress_interval_s=0)
    sim.add_callback(rec_cb, period / SAMPLES_PER_PERIOD)
    t0 = time.perf_counter()
    rec = sim.run()
    wall = time.perf_counter() - t0
    summary = scene.summary()
    nu = summary["artificial_viscosity_m2_s"]
    out = {"status": rec["status"], "error": rec.get("error"), "wall_time_s": wall, "steps": int(sim.step),
           "t_end_s": t_end, "n_particles": int(sim.fluid.n), "dx_m": scene.dx, "h_m": scene.h,
           "c0_m_s": scene.eos.c0, "pair_interactions": rec.get("pair_interactions"),
           "linear_period_s": period, "artificial_viscosity_m2_s": nu,
           "viscous_decay_rate_bulk_1_s": viscous_decay_rate(nu, k)}
    if rec["status"] != "completed":
        return out, rec_cb, sim
    t, s = rec_cb.series()
    fit = fit_damped_cosine(t, s, omega)
    out["end_wall_fit"] = fit
    out["period_s"] = fit["period_s"]
    out["decay_rate_1_s"] = fit["decay_rate_1_s"]
    out["decay_per_period"] = fit["decay_rate_1_s"] * fit["period_s"]  # gamma T: the log decrement
    out["period_over_linear"] = fit["period_s"] / period
    out["amplitude_over_a"] = fit["amplitude_m"] / case.get("amplitude", AMPLITUDE)
    tm, am = rec_cb.modal_series(k)
    out["modal_fit"] = fit_damped_cosine(tm, am, omega)
    bands = [b for b in sim.boundaries if b.name == "multi_resolution"]
    if bands:
        mr = bands[0].record(sim)
        out["interface_z_m"] = mr["interface_z"]
        out["band_depth_m"] = mr["band_depth"]
        out["coarse_spacing_m"] = mr["coarse_spacing"]
        out["particles_per_band"] = mr["particles_per_band"]
        out["pair_evaluations_run_total"] = mr["pair_evaluations_run_total"]
        out["pair_evaluations_mean_per_rhs_evaluation"] = mr["pair_evaluations_mean_per_rhs_evaluation"]
        out["n_coarse_near_surface_max"] = int(max(r["n_coarse_near_surface"] for r in sim.history))
    return out, rec_cb, sim


def period_difference(num, den):
    """T_num / T_den - 1 of two rows' metrics and its standard error (the two fits' errors in quadrature)."""
    ratio = num["period_s"] / den["period_s"]
    err = ratio * math.hypot(num["end_wall_fit"]["period_s_stderr"] / num["period_s"],
                             den["end_wall_fit"]["period_s_stderr"] / den["period_s"])
    return ratio - 1.0, err


def compare(num, den):
    """The comparison entry of two rows' metrics (the period difference against :data:`TARGET`)."""
    diff, err = period_difference(num, den)
    return {"period_rel_diff": diff, "period_rel_diff_stderr": err, "within_target": bool(abs(diff) <= TARGET),
            "modal_period_rel_diff": num["modal_fit"]["period_s"] / den["modal_fit"]["period_s"] - 1.0,
            "decay_rate_ratio": num["decay_rate_1_s"] / den["decay_rate_1_s"],
            "wall_time_ratio": num["wall_time_s"] / den["wall_time_s"],
            "pair_interactions_ratio": num["pair_interactions"] / den["pair_interactions"]}


def main(argv=None):
    from shipwave.analysis.standing_wave import linear_period, wavenumber

    args = parse_args(__doc__, "results/validation/multi_resolution/standing_wave", argv,
                      extra=lambda ap: ap.add_argument("--periods", type=float, default=N_PERIODS,
                                                       help="run length in linear periods (of the rows that give none)"))
    metrics = Metrics(args, __file__, scene=str(SCENE.relative_to(ROOT)), names=ROWS, length_m=LENGTH, depth_m=DEPTH,
                      amplitude_m=AMPLITUDE, kH=wavenumber(LENGTH) * DEPTH,
                      linear_period_s=linear_period(LENGTH, DEPTH), slab_layers=SLAB_LAYERS, band_layers=BAND_LAYERS,
                      ratio=RATIO, periods=args.periods, target_period_rel_diff=TARGET)
    for name, case in metrics.selected(ROWS):
        row, rec_cb, _ = run_case(case, args.periods)
        row["case"] = case
        row["date"] = datetime.date.today().isoformat()
        np.savez_compressed(metrics.out / f"elevation_{list(ROWS).index(name)}.npz",
                            t=np.array([r["t"] for r in rec_cb.rows]),
                            eta_lo=np.array([r["eta_lo"] for r in rec_cb.rows]),
                            eta_hi=np.array([r["eta_hi"] for r in rec_cb.rows]),
                            eta_columns=np.array([r["eta_columns"] for r in rec_cb.rows]),
                            columns_x=rec_cb.columns_x)
        scalars = {k: v for k, v in row.items() if not isinstance(v, (dict, list))}
        metrics.add(name, row, f"{name} {json.dumps(scalars)}")
    rows = metrics.doc["rows"]
    metrics.doc["comparisons"] = comparisons = {}
    for label, (num, den) in COMPARISONS.items():
        if "period_s" in rows.get(num, {}) and "period_s" in rows.get(den, {}):
            comparisons[label] = compare(rows[num], rows[den])
            print(f"{label}:", json.dumps(comparisons[label]), flush=True)
    metrics.write()
    return 0


if __name__ == "__main__":
    sys.exit(main())
