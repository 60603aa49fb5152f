r"""Error metrics of a simulated series :math:`s(t)` against a reference :math:`e(t)`.

Both series are first linearly interpolated onto common sample points: the
overlap of their ranges, uniformly spaced at the *coarser* of the two median
steps (no resolution is invented).  On those N points, with :math:`d = s - e`:

* RMS :math:`=\sqrt{\overline{d^2}}`; normalised RMS = RMS / (max e - min e);
* max error :math:`=\max|d|` (and where it occurs);
* correlation: Pearson's r of s and e;
* phase lag :math:`\tau`: the shift maximising the normalised cross-correlation
  (Pearson r of the overlapping parts) over :math:`|\tau|\le` ``max_lag`` (default a quarter of the
  overlap), refined by a parabola through the peak; :math:`\tau>0` means the
  simulation is late (:math:`s(t)\approx e(t-\tau)`).  The same holds with x
  in place of t for wave cuts (a spatial shift, m).
"""
import math

import numpy as np


def _median_step(t):
    d = np.diff(np.asarray(t, dtype=float))
    d = d[d > 0]
    return float(np.median(d)) if d.size else math.inf


def common_grid(t_sim, t_ref, step=None):
    """Uniform sample points on the overlap of two ranges at the coarser median step (or ``step``)."""
    lo = max(float(np.min(t_sim)), float(np.min(t_ref)))
    hi = min(float(np.max(t_sim)), float(np.max(t_ref)))
    if not hi > lo:
        raise ValueError(f"the simulated range [{np.min(t_sim):g}, {np.max(t_sim):g}] and the reference range "
                         f"[{np.min(t_ref):g}, {np.max(t_ref):g}] do not overlap")
    dt = step or max(_median_step(t_sim), _median_step(t_ref))
    n = max(2, int(math.floor((hi - lo) / dt + 1e-9)) + 1)
    return lo + dt * np.arange(n)


def _clean(t, v):
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    ok = np.isfinite(t) & np.isfinite(v)
    t, v = t[ok], v[ok]
    order = np.argsort(t, kind="stable")
    return t[order], v[order]


def phase_lag(s, e, step, max_lag=None):
    """Lag (in the units of ``step``) maximising the normalised cross-correlation of s and e; None if either is constant."""
    s = np.asarray(s, float) - np.mean(s)
    e = np.asarray(e, float) - np.mean(e)
    n = s.size
    kmax = int(max_lag / step) if max_lag is not None else n // 4
    kmax = max(1, min(kmax, n - 2))
    lags = np.arange(-kmax, kmax + 1)
    cc = np.empty(lags.size)
    for i, k in enumerate(lags):  # Pearson r of the overlapping parts: no bias from the shrinking overlap
        if k >= 0:
            a, b = s[k:], e[:n - k]
        else:
            a, b = s[:n + k], e[-k:]
        a, b = a - a.mean(), b - b.mean()
        den = math.sqrt(float(np.dot(a, a)) * float(np.dot(b, b)))
        cc[i] = np.dot(a, b) / den if den > 0 else -np.inf
    i = int(np.argmax(cc))
    if not np.isfinite(cc[i]):
        return None  # a constant series has no phase
    frac = 0.0
    if 0 < i < lags.size - 1:
        y0, y1, y2 = cc[i - 1], cc[i], cc[i + 1]
        den = y0 - 2 * y1 + y2
        frac = 0.5 * (y0 - y2) / den if den != 0 else 0.0
    return float((lags[i] + frac) * step)


def series_metrics(t_sim, v_sim, t_ref, v_ref, step=None, max_lag=None):
    """Metrics of (t_sim, v_sim) against (t_ref, v_ref); see the module docstring.  Returns a dict."""
    ts, vs = _clean(t_sim, v_sim)
    te, ve = _clean(t_ref, v_ref)
    if ts.size < 2 or te.size < 2:
        raise ValueError("need at least two finite samples in each series")
    t = common_grid(ts, te, step)
    s = np.interp(t, ts, vs)
    e = np.interp(t, te, ve)
    d = s - e
    rng = float(e.max() - e.min())
    rms = float(np.sqrt(np.mean(d**2)))
    with np.errstate(invalid="ignore", divide="ignore"):
        r = float(np.corrcoef(s, e)[0, 1]) if s.std() > 0 and e.std() > 0 else None
    k = int(np.argmax(np.abs(d)))
    dt = float(t[1] - t[0])
    return {
        "n_samples": int(t.size), "range": [float(t[0]), float(t[-1])], "step": dt,
        "rms": rms, "nrms": rms / rng if rng > 0 else None, "max_error": float(abs(d[k])),
        "max_error_at": float(t[k]), "correlation": r,
        "phase_lag": phase_lag(s, e, dt, max_lag) if t.size >= 4 and r is not None else None,
        "reference_range": rng, "bias": float(np.mean(d)),
    }


def arrival(t, v, threshold):
    """First time the series exceeds ``threshold`` (None if never)."""
    t, v = _clean(t, v)
    idx = np.nonzero(v > threshold)[0]
    return float(t[idx[0]]) if idx.size else None
