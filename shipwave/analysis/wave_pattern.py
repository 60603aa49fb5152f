r"""Geometry of a steady ship-wave pattern :math:`\eta(x, y)`: Kelvin angle, transverse wavelength,
map correlation and upstream noise -- applied alike to the SPH time-mean map and to the thin-ship
(Michell/Kelvin) map (Kelvin's deep-water pattern, e.g. Newman 1977; the steady region derived below).

Frame: the ship frame, bow at ``x_bow`` (0), x downstream, y transverse, metres.

**Steady region** (this project's derivation).  After a start the steady pattern fills only
:math:`x_{bow} < x < x_{bow} + U (t - t_{ramp}/2)/2` (transverse-wave energy travels at
:math:`U - c_g = U/2` in the ship frame; a ramped start delays it by half the ramp):
:func:`steady_region_limit`, with t the *start* of the time-mean window.

**Kelvin angle** (:func:`kelvin_angle`).  On each longitudinal cut :math:`y_k` of the window
(|y| in ``y_window``, both sides), one x marks the leading edge of the diverging waves:

* ``method="front"`` (default): the caustic.  The envelope :math:`A(x)` of the cut (modulus of
  the analytic signal, Hilbert transform by FFT of the even extension of the cut minus its median,
  then a running mean over half the cut's dominant wavelength so that noise makes no lobes) rises
  from the quiet outer region to the first significant lobe :math:`A_1` (the first local
  maximum above half the cut's largest envelope).  Near the cusp line the field is an Airy
  function of the distance to it, :math:`A \propto |\mathrm{Ai}(-s)|`, whose first lobe
  (:math:`s = 1.019`) lies *inside* the wedge; the cusp line itself (:math:`s = 0`) is where
  :math:`A = \mathrm{Ai}(0)/\max\mathrm{Ai}\;A_1 = 0.6628\,A_1` on the outer flank
  (``AIRY_CAUSTIC_FRACTION``).  The crossing is interpolated linearly between samples.
* ``method="crest"``: the x of the first crest (local maximum of :math:`\eta`, refined by a
  parabola) above half the cut's largest :math:`|\eta|`.  Along the cusp line the first crest jumps
  from one diverging crest to the next (a staircase), so this line depends on the window.

The points of the two sides at one |y| are averaged.  Sorted by |y|, they are split into runs
wherever x jumps by more than :math:`4|\Delta y| + 3\Delta x` between neighbouring cuts (the
leading wave of the next cut is another wave: near the hull the first diverging crest fades and
the next takes over); the outermost run holding at least a third of the points (furthest from the
hull, nearest the far field) is fitted (``method="front"`` only: the first-crest line is a
staircase of crests by nature and is fitted whole).  A straight line :math:`x = a + b|y|` is fitted by least
squares through its points, once more after dropping points whose residual exceeds 3 scaled MADs;
the angle is
:math:`\alpha = \arctan(1/b)` (from the fitted apex at x = a on the track).  Its uncertainty
combines the standard error of the slope, :math:`\sigma_\alpha = \sigma_b/(1+b^2)`, with half the
difference between the angles fitted on the inner and outer halves of the cuts (the curvature
of the line: the Airy width grows like :math:`r^{1/3}`, so the amplitude-maximum ray converges
only slowly towards 19.47°).  Also returned: the median ray angle :math:`\arctan(|y_k|/(x_k - x_{bow}))`
from the bow.  On a Kelvin source's field the front line gives 18.9-19.2° in a window 0.5-3
transverse wavelengths from the source (tests/unit/analysis).

**Transverse wavelength** (:func:`transverse_wavelength`), on the track: the cut nearest the
centre plane with at least 90 % finite samples in the x window (the two cuts at :math:`\pm y`
averaged).  Primary: a least-squares sine fit :math:`\eta = a\cos kx + b\sin kx + c` by
variable projection (linear in a, b, c; k by a scan over 0.25-4 times the FFT peak then
golden-section refinement), :math:`\lambda_T = 2\pi/k`, uncertainty from the Gauss-Newton
covariance.  A constant amplitude is deliberate: letting the cos and sin amplitudes vary
linearly in x lets a phase drift stand in for k (+4 % on a Kelvin source's track), while a
constant-amplitude fit to a decaying :math:`x^{-1/2}` wave is within 0.25 %.  Check:
twice the mean spacing of the zero crossings (linear interpolation) when there are at least three.
Theory: :math:`\lambda_T = 2\pi Fn^2 L`.

**Map comparison** (:func:`map_difference`): the reference bilinearly interpolated onto the
simulated grid (NaN where any of the four neighbours is NaN), then on the points where both are
finite: Pearson r, RMS of the difference, normalised by the range and by the RMS of the reference.

**Upstream noise** (:func:`upstream_noise`): RMS and max :math:`|\eta|` over
:math:`x \le x_{bow} - \text{margin}` relative to the max :math:`|\eta|` near the bow
(:math:`x_{bow} \le x \le x_{bow} + L/4`): no wave upstream of the bow beyond noise.
"""
from __future__ import annotations

import math

import numpy as np

from ._common import AnalysisError, open_netcdf

#: arcsin(1/3), the deep-water Kelvin half-angle [deg]
KELVIN_ANGLE_DEG = math.degrees(math.asin(1.0 / 3.0))
#: Ai(0) / max_s Ai(-s) = 0.355028 / 0.535657 (the maximum at s = 1.01879)
AIRY_CAUSTIC_FRACTION = 0.355028053887817 / 0.535656656015700
#: the first significant lobe / crest is the first above this fraction of the cut's maximum
SIGNIFICANT_FRACTION = 0.5


def steady_region_limit(time, speed, ramp_time=0.0, x_bow=0.0):
    """Downstream end of the region the steady pattern has filled ``time`` after a start:
    ``x_bow + speed (time - ramp_time/2)/2`` [m] (derived in the module docstring); ``x_bow`` before that."""
    return float(x_bow + 0.5 * speed * max(float(time) - 0.5 * float(ramp_time), 0.0))


# ---------------------------------------------------------------------------------------------
# one longitudinal cut


def envelope(c):
    """|analytic signal| of a cut (Hilbert transform by FFT of its even extension, median removed)."""
    c = np.asarray(c, float) - np.median(c)
    n = c.size
    ext = np.concatenate([c, c[::-1]])  # continuous when wrapped: no jump at the window ends
    spec = np.fft.fft(ext)
    h = np.zeros(ext.size)
    h[0] = 1.0
    h[1:n] = 2.0
    h[n] = 1.0
    return np.abs(np.fft.ifft(spec * h))[:n]


def _local_maxima(v):
    return np.nonzero((v[1:-1] >= v[:-2]) & (v[1:-1] > v[2:]))[0] + 1


def leading_front(x, c, fraction=AIRY_CAUSTIC_FRACTION):
    """x where the envelope first rises to ``fraction`` of its first significant lobe (None if the
    front is not inside the cut: no lobe, or no quiet sample before it)."""
    env = _smooth(envelope(c), 0.5 * _dominant_wavelength(x, c) / float(np.median(np.diff(x))))
    peaks = _local_maxima(env)
    peaks = peaks[env[peaks] >= SIGNIFICANT_FRACTION * env.max()]
    if not peaks.size:
        return None
    ip = peaks[0]
    level = fraction * env[ip]
    below = np.nonzero(env[:ip] < level)[0]
    if not below.size:
        return None
    i = below[-1]
    return float(x[i] + (level - env[i]) / (env[i + 1] - env[i]) * (x[i + 1] - x[i]))


def _dominant_wavelength(x, c):
    """2 pi / the wavenumber of the peak of the (Hann-windowed, zero-padded) spectrum of a cut."""
    n = c.size
    spec = np.abs(np.fft.rfft((c - np.mean(c)) * np.hanning(n), 4 * n))
    f = np.fft.rfftfreq(4 * n, float(np.median(np.diff(x))))
    return 1.0 / f[1 + int(np.argmax(spec[1:]))]


def _smooth(v, width):
    """Running mean over ``width`` samples (odd, at least 1; ends reflected)."""
    n = max(1, int(round(width)) | 1)
    if n == 1 or v.size < n:
        return v
    pad = np.pad(v, n // 2, mode="reflect")
    return np.convolve(pad, np.ones(n) / n, mode="valid")


def first_crest(x, c, fraction=SIGNIFICANT_FRACTION):
    """x of the first crest (interior local maximum, parabola-refined) above ``fraction`` of max |c|."""
    c = np.asarray(c, float)
    idx = _local_maxima(c)
    idx = idx[c[idx] >= fraction * np.abs(c).max()]
    if not idx.size:
        return None
    i = idx[0]
    y0, y1, y2 = c[i - 1], c[i], c[i + 1]
    den = y0 - 2.0 * y1 + y2
    frac = 0.5 * (y0 - y2) / den if den != 0 else 0.0
    return float(x[i] + frac * (x[i + 1] - x[i]))


# ---------------------------------------------------------------------------------------------
# Kelvin angle


def _line_fit(yy, xx):
    """OLS x = a + b y: (a, b, stderr_b)."""
    A = np.column_stack([np.ones_like(yy), yy])
    coef, *_ = np.linalg.lstsq(A, xx, rcond=None)
    res = xx - A @ coef
    dof = max(yy.size - 2, 1)
    s2 = float(res @ res) / dof
    cov = s2 * np.linalg.inv(A.T @ A)
    return float(coef[0]), float(coef[1]), float(math.sqrt(max(cov[1, 1], 0.0)))


def _angle(b):
    return math.degrees(math.atan2(1.0, b))


def kelvin_angle(x, y, eta, x_window, y_window, x_bow=0.0, method="front", min_cuts=4):
    """Kelvin angle of the diverging waves in a window (module docstring).

    Parameters
    ----------
    x : (nx,) [m];  y : (ny,) [m];  eta : (ny, nx) [m] (NaN allowed: dry / hull footprint)
    x_window : (x0, x1) [m] -- the part of each cut searched (inside the steady region)
    y_window : (y0, y1) [m] -- range of |y| of the cuts used (both sides of the centre plane)
    method : "front" (caustic, default) or "crest" (first significant crest)

    Returns
    -------
    dict: angle_deg, angle_uncertainty_deg, angle_stderr_deg, angle_curvature_deg, apex_x_m,
    slope_dx_dy, ray_angle_from_bow_deg, n_cuts, n_rejected, points_y_m, points_x_m, method, windows.
    """
    if method not in ("front", "crest"):
        raise ValueError(f"method {method!r}: use 'front' or 'crest'")
    x, y, eta = np.asarray(x, float), np.asarray(y, float), np.asarray(eta, float)
    xsel = (x >= x_window[0]) & (x <= x_window[1])
    pick = leading_front if method == "front" else first_crest
    pts = []
    for j in np.nonzero((np.abs(y) >= y_window[0]) & (np.abs(y) <= y_window[1]))[0]:
        run = _longest_finite_run(eta[j, xsel])
        if run.stop - run.start < 8:
            continue
        xs, cs = x[xsel][run], eta[j, xsel][run]
        if np.ptp(cs) == 0:
            continue
        xf = pick(xs, cs)
        if xf is not None:
            pts.append((round(abs(float(y[j])), 9), xf))  # rounded: the +-y rows of a grid differ by round-off
    base = {"method": method, "x_window_m": [float(v) for v in x_window], "y_window_m": [float(v) for v in y_window]}
    if len(pts) < min_cuts:
        raise AnalysisError(f"Kelvin angle ({method}): a leading wave was found on {len(pts)} cuts of the window "
                            f"x {x_window[0]:g}..{x_window[1]:g} m, |y| {y_window[0]:g}..{y_window[1]:g} m (need "
                            f"{min_cuts}). Fix: widen --x-window/--y-window so that the diverging bow wave crosses the "
                            "cuts inside the steady region.")
    p = np.asarray(pts)
    yu = np.unique(p[:, 0])
    p = np.array([(v, p[p[:, 0] == v, 1].mean()) for v in yu])  # the two sides of one |y| averaged
    if method == "front":
        segments = _segments(p[:, 0], p[:, 1], 4.0, 3.0 * float(np.median(np.diff(x))))
        seg = _choose_segment(segments, min_cuts)
    else:  # the first-crest line is a staircase of crests by nature: fitted whole
        segments = [slice(0, p.shape[0])]
        seg = segments[0]
    yy, xx = p[seg, 0], p[seg, 1]
    if yy.size < min_cuts:
        raise AnalysisError(f"Kelvin angle ({method}): the leading wave forms no continuous line over {min_cuts} "
                            f"cuts of the window x {x_window[0]:g}..{x_window[1]:g} m, |y| {y_window[0]:g}.."
                            f"{y_window[1]:g} m (segments of {', '.join(str(s.stop - s.start) for s in segments)} "
                            "cuts). Fix: widen --y-window or --x-window.")
    a, b, _ = _line_fit(yy, xx)
    res = xx - (a + b * yy)
    mad = 1.4826 * float(np.median(np.abs(res - np.median(res))))
    keep = np.abs(res) <= 3.0 * mad if mad > 0 else np.ones(yy.size, bool)
    if keep.sum() >= min_cuts and np.unique(yy[keep]).size >= 2:
        yy, xx = yy[keep], xx[keep]
    a, b, sb = _line_fit(yy, xx)
    angle = _angle(b)
    stderr = math.degrees(sb / (1.0 + b * b))
    curv = 0.0
    order = np.argsort(yy)
    half = yy.size // 2
    if half >= 3 and yy.size - half >= 3:
        lo, hi = order[:half], order[half:]
        if np.ptp(yy[lo]) > 0 and np.ptp(yy[hi]) > 0:
            curv = 0.5 * abs(_angle(_line_fit(yy[lo], xx[lo])[1]) - _angle(_line_fit(yy[hi], xx[hi])[1]))
    with np.errstate(divide="ignore", invalid="ignore"):
        rays = np.degrees(np.arctan2(yy, xx - x_bow))
    return {**base, "angle_deg": angle, "angle_uncertainty_deg": math.hypot(stderr, curv), "angle_stderr_deg": stderr,
            "angle_curvature_deg": curv, "apex_x_m": a, "slope_dx_dy": b,
            "ray_angle_from_bow_deg": float(np.median(rays)), "n_cuts": int(yy.size),
            "n_rejected": int(seg.stop - seg.start - yy.size), "n_cuts_found": int(p.shape[0]),
            "segments_y_m": [[float(p[s.start, 0]), float(p[s.stop - 1, 0])] for s in segments],
            "points_y_m": yy.tolist(), "points_x_m": xx.tolist()}


def _segments(yy, xx, max_slope, tol):
    """Runs of points (sorted by y) along which x moves by at most max_slope |dy| + tol between
    neighbours: a jump means the leading wave of one cut is another wave than on the last."""
    cut = np.nonzero(np.abs(np.diff(xx)) > max_slope * np.abs(np.diff(yy)) + tol)[0] + 1
    edges = np.concatenate([[0], cut, [yy.size]])
    return [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:])]


def _choose_segment(segments, min_cuts):
    """The outermost run (furthest from the hull, nearest to the far field) holding at least a third of
    the points and ``min_cuts``; else the longest run."""
    total = sum(s.stop - s.start for s in segments)
    for s in reversed(segments):
        if s.stop - s.start >= max(min_cuts, total / 3.0):
            return s
    return max(segments, key=lambda s: s.stop - s.start)


def _longest_finite_run(c):
    """slice of the longest run of finite samples (a cut crossing a dry patch or the hull's footprint)."""
    ok = np.concatenate([[False], np.isfinite(c), [False]])
    edges = np.nonzero(np.diff(ok.astype(int)))[0]
    if not edges.size:
        return slice(0, 0)
    starts, stops = edges[::2], edges[1::2]
    k = int(np.argmax(stops - starts))
    return slice(int(starts[k]), int(stops[k]))


# ---------------------------------------------------------------------------------------------
# transverse wavelength


def zero_crossing_wavelength(x, c):
    """Twice the mean spacing of the zero crossings of c - mean(c) (None with fewer than three)."""
    c = np.asarray(c, float) - np.mean(c)
    s = np.nonzero(np.signbit(c[:-1]) != np.signbit(c[1:]))[0]
    s = s[c[s] != c[s + 1]]
    if s.size < 3:
        return None
    z = x[s] - c[s] * (x[s + 1] - x[s]) / (c[s + 1] - c[s])
    return float(2.0 * (z[-1] - z[0]) / (z.size - 1))


def _sine_basis(x, k):
    return np.column_stack([np.cos(k * x), np.sin(k * x), np.ones_like(x)])


def _rss(x, c, k):
    A = _sine_basis(x, k)
    coef, *_ = np.linalg.lstsq(A, c, rcond=None)
    r = c - A @ coef
    return float(r @ r), coef


def sine_fit_wavelength(x, c):
    """(lambda, stderr, coefficients) of the varying-amplitude sine fit (module docstring)."""
    x, c = np.asarray(x, float), np.asarray(c, float)
    n = x.size
    dx = float(np.median(np.diff(x)))
    span = float(x[-1] - x[0])
    spec = np.abs(np.fft.rfft((c - c.mean()) * np.hanning(n), 8 * n))
    kf = 2.0 * np.pi * np.fft.rfftfreq(8 * n, dx)
    k_peak = kf[1 + int(np.argmax(spec[1:]))]
    k_lo = max(0.25 * k_peak, 2.0 * np.pi / (4.0 * span))
    k_hi = min(4.0 * k_peak, np.pi / dx)
    ks = np.linspace(k_lo, k_hi, 400)
    rss = np.array([_rss(x, c, k)[0] for k in ks])
    i = int(np.argmin(rss))
    a, b = ks[max(i - 1, 0)], ks[min(i + 1, ks.size - 1)]
    g = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(60):  # golden section on the bracket around the scan minimum
        m1, m2 = b - g * (b - a), a + g * (b - a)
        if _rss(x, c, m1)[0] < _rss(x, c, m2)[0]:
            b = m2
        else:
            a = m1
    k = 0.5 * (a + b)
    rss_k, coef = _rss(x, c, k)
    # Gauss-Newton covariance of (coef, k): Jacobian of the model at the optimum
    A = _sine_basis(x, k)
    dmdk = -coef[0] * x * np.sin(k * x) + coef[1] * x * np.cos(k * x)
    J = np.column_stack([A, dmdk])
    dof = max(n - J.shape[1], 1)
    try:
        cov = rss_k / dof * np.linalg.inv(J.T @ J)
        sk = math.sqrt(max(cov[-1, -1], 0.0))
    except np.linalg.LinAlgError:
        sk = math.inf
    lam = 2.0 * np.pi / k
    return float(lam), float(lam * sk / k), coef


def track_cut(x, y, eta, x_window, min_finite=0.9):
    """(y_cut, x, eta) of the cut nearest the centre plane with >= ``min_finite`` finite samples in
    the x window (the cuts at +-y averaged when both exist)."""
    x, y, eta = np.asarray(x, float), np.asarray(y, float), np.asarray(eta, float)
    xsel = (x >= x_window[0]) & (x <= x_window[1])
    if xsel.sum() < 8:
        raise AnalysisError(f"transverse wavelength: fewer than 8 grid points in the x window {x_window[0]:g}.."
                            f"{x_window[1]:g} m. Fix: widen --x-window (the steady region may be too short).")
    for ay in np.unique(np.round(np.abs(y), 12)):
        rows = np.nonzero(np.isclose(np.abs(y), ay, rtol=0, atol=1e-9 + 1e-6 * np.ptp(y)))[0]
        cuts = eta[np.ix_(rows, np.nonzero(xsel)[0])]
        good = [r for r in cuts if np.isfinite(r).mean() >= min_finite]
        if good:
            c = np.nanmean(np.stack(good), axis=0) if len(good) > 1 else good[0]
            ok = np.isfinite(c)
            return float(ay), x[xsel][ok], c[ok]
    raise AnalysisError(f"transverse wavelength: no cut has {min_finite:.0%} finite samples in x {x_window[0]:g}.."
                        f"{x_window[1]:g} m. Fix: check the map (NaN = dry) or widen --x-window.")


def transverse_wavelength(x, y, eta, x_window, fn=None, length=None):
    """lambda_T on the track (module docstring); against 2 pi Fn^2 L when fn and length are given."""
    y_cut, xs, cs = track_cut(x, y, eta, x_window)
    lam, slam, _ = sine_fit_wavelength(xs, cs)
    out = {"y_cut_m": y_cut, "x_range_m": [float(xs[0]), float(xs[-1])], "n_samples": int(xs.size),
           "wavelength_m": lam, "wavelength_stderr_m": slam, "zero_crossing_wavelength_m": zero_crossing_wavelength(xs, cs),
           "wavelengths_in_window": float((xs[-1] - xs[0]) / lam)}
    if fn is not None and length is not None:
        theory = 2.0 * math.pi * fn**2 * length
        out.update(theory_m=theory, relative_error=lam / theory - 1.0,
                   zero_crossing_relative_error=(None if out["zero_crossing_wavelength_m"] is None
                                                 else out["zero_crossing_wavelength_m"] / theory - 1.0))
    return out


# ---------------------------------------------------------------------------------------------
# maps


def interpolate_grid(x, y, f, xt, yt):
    """Bilinear interpolation of f(y, x) (increasing x, y) onto the grid (yt, xt); NaN outside or where
    any of the four neighbours is NaN."""
    xt, yt = np.asarray(xt, float), np.asarray(yt, float)
    px, py = np.meshgrid(xt, yt)
    return interpolate_points(x, y, f, px.ravel(), py.ravel()).reshape(px.shape)


def interpolate_points(x, y, f, px, py):
    """Bilinear interpolation of f(y, x) on a regular grid at the points (px, py); NaN outside the grid or
    where a neighbour is NaN."""
    x, y, f = np.asarray(x, float), np.asarray(y, float), np.asarray(f, float)
    px, py = np.asarray(px, float), np.asarray(py, float)
    ix = np.interp(px, x, np.arange(x.size), left=np.nan, right=np.nan)
    iy = np.interp(py, y, np.arange(y.size), left=np.nan, right=np.nan)
    out = np.full(px.shape, np.nan)
    ok = np.isfinite(ix) & np.isfinite(iy)
    i0 = np.minimum(np.floor(ix[ok]).astype(int), max(x.size - 2, 0))
    j0 = np.minimum(np.floor(iy[ok]).astype(int), max(y.size - 2, 0))
    fx, fy = ix[ok] - i0, iy[ok] - j0
    i1, j1 = np.minimum(i0 + 1, x.size - 1), np.minimum(j0 + 1, y.size - 1)
    out[ok] = ((1 - fx) * (1 - fy) * f[j0, i0] + fx * (1 - fy) * f[j0, i1]
               + (1 - fx) * fy * f[j1, i0] + fx * fy * f[j1, i1])
    return out


def map_difference(x, y, eta, x_ref, y_ref, eta_ref, x_window=None, y_window=None):
    """Correlation and RMS difference of ``eta`` and the reference on the simulated grid (module docstring);
    ``x_window`` limits x, ``y_window`` the range of |y|."""
    x, y, eta = np.asarray(x, float), np.asarray(y, float), np.asarray(eta, float)
    ref = interpolate_grid(x_ref, y_ref, eta_ref, x, y)
    sel = np.ones(eta.shape, bool)
    if x_window is not None:
        sel &= ((x >= x_window[0]) & (x <= x_window[1]))[None, :]
    if y_window is not None:
        sel &= ((np.abs(y) >= y_window[0]) & (np.abs(y) <= y_window[1]))[:, None]
    ok = sel & np.isfinite(eta) & np.isfinite(ref)
    if ok.sum() < 3:
        raise AnalysisError("map comparison: fewer than three grid points where both maps are finite. Fix: the "
                            "two maps must share the ship frame (bow at x = 0, metres) and overlap in the window.")
    s, r = eta[ok], ref[ok]
    d = s - r
    rms = float(np.sqrt(np.mean(d**2)))
    rms_ref = float(np.sqrt(np.mean(r**2)))
    rng = float(np.ptp(r))
    corr = float(np.corrcoef(s, r)[0, 1]) if s.std() > 0 and r.std() > 0 else None
    return {"n_points": int(ok.sum()), "correlation": corr, "rms_difference_m": rms,
            "nrms_range": rms / rng if rng > 0 else None, "nrms_rms": rms / rms_ref if rms_ref > 0 else None,
            "bias_m": float(d.mean()), "rms_sim_m": float(np.sqrt(np.mean(s**2))), "rms_reference_m": rms_ref}


def upstream_noise(x, y, eta, x_bow=0.0, length=1.0, margin=None, bow_extent=None):
    """RMS and max |eta| upstream (x <= x_bow - margin) relative to max |eta| near the bow
    (x_bow <= x <= x_bow + bow_extent); margin and bow_extent default to 0.1 L and L/4."""
    x, eta = np.asarray(x, float), np.asarray(eta, float)
    margin = 0.1 * length if margin is None else margin
    bow_extent = 0.25 * length if bow_extent is None else bow_extent
    up = eta[:, x <= x_bow - margin]
    up = up[np.isfinite(up)]
    bow = eta[:, (x >= x_bow) & (x <= x_bow + bow_extent)]
    bow = bow[np.isfinite(bow)]
    if not up.size or not bow.size:
        where = f"upstream of x = {x_bow - margin:g} m" if not up.size else f"in x {x_bow:g}..{x_bow + bow_extent:g} m"
        raise AnalysisError(f"upstream noise: the map has no finite point {where}. Fix: extract the map from ahead "
                            "of the bow (the ship frame has the bow at x = 0) or set --upstream-margin smaller.")
    bmax = float(np.abs(bow).max())
    rms, mx = float(np.sqrt(np.mean(up**2))), float(np.abs(up).max())
    return {"x_upstream_max_m": float(x_bow - margin), "n_points": int(up.size), "rms_m": rms, "max_abs_m": mx,
            "bow_max_abs_m": bmax, "rms_ratio": rms / bmax if bmax > 0 else None,
            "max_ratio": mx / bmax if bmax > 0 else None}


def read_map(path, option="--sim"):
    """``{"x", "y", "eta" (ny, nx), "attrs", "time_bounds" (t0, t1) or None, "waterline"}`` of an
    elevation map (``eta(time, y, x)`` with one record, or ``eta(y, x)``), coordinates increasing.
    ``waterline`` = (x_hull, y_hull) when the file carries the hull's waterline (thin-ship reference)."""
    ds = open_netcdf(path, option, "give eta_mean.nc / eta_mean_full.nc of shipwave extract or the file of "
                                   "shipwave reference.")
    with ds:
        if "eta" not in ds or not set(ds["eta"].dims) >= {"y", "x"} or ds["eta"].ndim not in (2, 3):
            raise AnalysisError(f"{option} {path}: no variable eta(time, y, x). Fix: give an elevation map of "
                                "shipwave extract (eta_mean.nc) or shipwave reference.")
        v = ds["eta"].transpose(..., "y", "x")
        eta = v.values.astype(float)
        if eta.ndim == 3:
            eta = eta[-1]
        x, y = ds["x"].values.astype(float), ds["y"].values.astype(float)
        tb = None
        if "time_bnds" in ds:
            tb = tuple(float(t) for t in np.ravel(ds["time_bnds"].values)[-2:])
        elif "time" in ds.coords and ds["time"].size:
            t = float(np.ravel(ds["time"].values)[-1])
            tb = (t, t)
        wl = None
        if "y_hull" in ds and "x_hull" in ds:
            wl = (ds["x_hull"].values.astype(float), ds["y_hull"].values.astype(float))
        attrs = dict(ds.attrs)
    ox, oy = np.argsort(x), np.argsort(y)
    x, y, eta = x[ox], y[oy], eta[np.ix_(oy, ox)]
    if x.size < 4 or y.size < 2 or not np.isfinite(eta).any():
        raise AnalysisError(f"{option} {path}: the map has {x.size} x {y.size} points and "
                            f"{int(np.isfinite(eta).sum())} finite values. Fix: give a non-empty elevation map.")
    return {"x": x, "y": y, "eta": eta, "attrs": attrs, "time_bounds": tb, "waterline": wl}
