"""Steady-state tests on a run's series.csv, autocorrelation times, block bootstrap."""

import gzip
import math

import numpy as np


def read_series(path):
    """series.csv (or .csv.gz) -> dict of numpy columns (empty dict if unreadable)."""
    try:
        with (gzip.open(path, "rt") if path.endswith(".gz") else open(path)) as f:
            header = f.readline().strip().split(",")
            rows = [l.strip().split(",") for l in f if l.strip()]
    except OSError:
        return {}
    rows = [r for r in rows if len(r) == len(header)]
    if not rows:
        return {}
    a = np.array(rows, dtype=float)
    s = {h: a[:, k] for k, h in enumerate(header)}
    if "top_shear_stress" in s and "top_pressure" in s:
        with np.errstate(divide="ignore", invalid="ignore"):
            s["wall_mu"] = s["top_shear_stress"] / s["top_pressure"]
    if "top_shear_stress" in s and "bottom_shear_stress" in s:
        s["wall_shear"] = s["top_shear_stress"] + s["bottom_shear_stress"]
    slabs = sorted((c for c in s if c.startswith("phi_slab_")), key=lambda c: int(c.rsplit("_", 1)[1]))
    if slabs:
        s["mean_phi"] = np.mean([s[c] for c in slabs], axis=0)
    return s


def autocorr_time(x, dt):
    """Integrated autocorrelation time of a series [s] (summed up to the first zero)."""
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    n = len(x)
    if n < 8:
        return float("nan")
    x = x - x.mean()
    var = x.var()
    if var <= 0:
        return 0.0
    f = np.fft.rfft(x, 2 * n)
    ac = np.fft.irfft(f * np.conj(f))[:n] / (var * np.arange(n, 0, -1))
    tau = 0.5
    for k in range(1, n // 2):
        if ac[k] <= 0:
            break
        tau += ac[k]
    return float(tau * dt)


def block_length(tau, dt, factor=10.0):
    """Samples per block: at least `factor` integrated correlation times, at least 1. Blocks
    of L samples underestimate the variance of the mean by about tau/L (an AR(1) series
    with rho = 0.9: by 33 % at 3 tau, 10 % at 10 tau; tests/reproduction/workflow_test.py)."""
    if not math.isfinite(tau):
        return None
    return max(1, int(math.ceil(factor * tau / dt)))


def block_bootstrap_se(x, block, replicates=500, seed=1, min_blocks=8):
    """Standard error of the mean of x by the bootstrap of non-overlapping blocks of
    `block` samples (inf when fewer than min_blocks blocks: not enough to say)."""
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if block is None:
        return float("inf")
    nb = len(x) // block
    if nb < min_blocks:
        return float("inf")
    means = x[len(x) - nb * block:].reshape(nb, block).mean(axis=1)
    rng = np.random.default_rng(seed)
    draws = rng.integers(0, nb, size=(replicates, nb))
    return float(means[draws].mean(axis=1).std(ddof=1))


def expand_checks(checks, series):
    """Prefix checks ("phi_slab_") become one check per slab column, with the prefix's
    scale (the largest |mean| of its columns) for kind "scale"."""
    out = []
    for check in checks:
        col, kind, tol = check[:3]
        strict = len(check) > 3 and check[3] == "strict"
        if not col.endswith("_"):
            out.append((col, kind, tol, strict, None))
            continue
        cols = sorted((c for c in series if c.startswith(col)), key=lambda c: int(c.rsplit("_", 1)[1]))
        scale = max([abs(float(np.nanmean(series[c]))) for c in cols] or [0.0])
        out += [(c, kind, tol, strict, scale) for c in cols]
    return out


def drift_test(tv, v, kind, tol, strict, scale):
    """One column over its window: the change across the window of a fitted line, against
    the tolerance or (not strict) 3 standard errors of that change (noise)."""
    m = float(v.mean())
    tc = tv - tv.mean()
    slope = float(np.dot(tc, v - m) / np.dot(tc, tc))
    span = float(tv[-1] - tv[0])
    drift = abs(slope) * span
    limit = tol * abs(m) if kind == "rel" else tol * scale if kind == "scale" else tol
    resid = v - m - slope * tc
    dt = float(tv[1] - tv[0])
    tau = autocorr_time(resid, dt)
    # The slope's standard error from the detrended residuals, inflated by their
    # integrated autocorrelation time: quasi-static cells fluctuate by more than the
    # tolerance over a fraction of a strain unit without any trend.
    inflate = max(1.0, 2 * tau / dt) if math.isfinite(tau) else float(len(v))
    se_slope = math.sqrt(float(resid.var()) * inflate / float(np.dot(tc, tc)))
    noise = 3.0 * se_slope * span
    good = drift <= (limit if strict else max(limit, noise))
    half = len(v) // 2
    return dict(mean=m, first=float(v[:half].mean()), second=float(v[half:].mean()), drift=drift, slope=slope,
                limit=limit, noise_limit=noise, autocorr_time=tau, std=float(v.std()), ok=bool(good))


def stationarity(series, checks, window, t_end=None):
    """Test the last `window` seconds of the series (up to t_end) column by column.
    Returns (ok, details) with details[column] = drift_test()'s dict."""
    if not series:
        return False, {}
    t = series["time"]
    if t_end is None:
        t_end = t[-1]
    sel = (t > t_end - window - 1e-12) & (t <= t_end + 1e-12)
    tt = t[sel]
    if len(tt) < 4 or tt[-1] - tt[0] < 0.9 * window - 2e-3:
        return False, {}
    window_series = {c: series[c][sel] for c in series}
    details, ok = {}, True
    for col, kind, tol, strict, scale in expand_checks(checks, window_series):
        if col not in series:
            continue
        v = window_series[col]
        finite = np.isfinite(v)
        if finite.sum() < 4:
            continue
        details[col] = drift_test(tt[finite], v[finite], kind, tol, strict, scale)
        ok = ok and details[col]["ok"]
    return ok, details


def failing(details):
    return [c for c, d in details.items() if not d["ok"]]
