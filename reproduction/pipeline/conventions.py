"""The phi(I) and mu(I) fits of the shear cells under each candidate convention the study
leaves open (issue 13: settle A), from the stored per-frame profiles after each run's
t_steady:

  averaging   fields averaged over frames, then phi, I, mu per position (dilatant-analyze's
              default); phi, I, mu per frame and position, then averaged over frames (the
              study's "the values at each position were subsequently averaged over 200
              time steps"); or every frame's positions fitted as points
  d in I      the local coarse-grained mean diameter (number-weighted, the default); the
              local volume-weighted one (d_volume: over the runs whose frames stored it,
              those begun after it was added); the nominal d_m of the run's configuration;
              the size distribution's volume-weighted mean, E[d^4] / E[d^3] (diameters
              uniform by number in [min, max] d_m: 1.039 d_m for 0.8-1.2)
  fit range   all points, or only I >= 0.01, I <= 0.3, 0.01 <= I <= 0.3

Ordinary least squares for phi(I) (as Matlab's polyfit), mu(I) as profile_fits.fit_mu."""

import math
import os
import tomllib

import numpy as np

from . import profile_fits

STUDY = dict(phi_c=0.592, A=0.127, mu_s=0.374)


def volume_weighted_mean(lo, hi):
    """E[d^4] / E[d^3] for d uniform (by number) in [lo, hi]."""
    return 4.0 / 5.0 * (hi ** 5 - lo ** 5) / (hi ** 4 - lo ** 4)


def _run_data(results, name):
    """(frames[frame, position, field], d_volume[frame, position] (NaN where not stored),
    the run's nominal d_m, the size distribution's volume-weighted mean, the density)."""
    _, both = profile_fits.load_run(results, name, profile_fits.FIELDS + ("d_volume",))
    a, dv = both[..., :-1], both[..., -1]
    with open(os.path.join(results, name, "config.toml"), "rb") as f:
        cfg = tomllib.load(f)
    p = cfg["particles"]
    dm = p["mean_diameter"]
    return a, dv, dm, volume_weighted_mean(p["diameter_min_ratio"] * dm, p["diameter_max_ratio"] * dm), \
        cfg["material"]["density"]


def _with_d(frames, d):
    """The frames with their d field replaced by d (broadcast over frames and positions)."""
    out = frames.copy()
    out[..., profile_fits.FIELDS.index("d")] = d
    return out


def _points(frames, density, averaging):
    """(phi, I, mu) points of one run under an averaging protocol."""
    if averaging == "fields":
        return profile_fits.derive(np.nanmean(frames, axis=0), density, True)
    per_frame = [profile_fits.derive(f, density, True) for f in frames]
    stacked = [np.array([p[q] for p in per_frame]) for q in range(3)]  # [frame, position] each
    if averaging == "per_frame":
        return tuple(np.nanmean(s, axis=0) for s in stacked)
    return tuple(s.ravel() for s in stacked)  # every frame's points


AVERAGING = [("fields", "fields averaged over frames, then phi, I, mu (default)"),
             ("per_frame", "phi, I, mu per frame, then averaged over frames"),
             ("points", "every frame's points fitted")]
DIAMETER = [("local", "local mean d (number-weighted, default)"), ("volume", "local volume-weighted d"),
            ("nominal", "nominal d_m"), ("distribution", "E[d^4]/E[d^3] of the size distribution")]
RANGES = [("all", "all", lambda I: np.isfinite(I)), ("I>=0.01", "I >= 0.01", lambda I: I >= 0.01),
          ("I<=0.3", "I <= 0.3", lambda I: I <= 0.3), ("0.01-0.3", "0.01 <= I <= 0.3", lambda I: (I >= 0.01) & (I <= 0.3))]


def table_rows(names, results):
    """One dict per convention: averaging, diameter, fit range, points and the fits;
    a diameter convention whose field some run did not store is left out."""
    every = [r for r in (_run_data(results, n) for n in names) if len(r[0])]
    out = []
    for dkey, dlabel in DIAMETER:
        runs = [r for r in every if not np.isnan(r[1]).any()] if dkey == "volume" else every
        if not runs:
            continue
        for akey, alabel in AVERAGING:
            pts = []
            for frames, dv, dm, dvol, rho in runs:
                d = {"local": None, "volume": dv, "nominal": dm, "distribution": dvol}[dkey]
                pts.append(_points(frames if d is None else _with_d(frames, d), rho, akey))
            phi, I, mu = (np.concatenate([p[q] for p in pts]) for q in range(3))
            for rkey, rlabel, sel in RANGES:
                if rkey != "all" and not (akey == "fields" and dkey == "local"):
                    continue  # the fit ranges with the default averaging and d only
                ok = np.isfinite(I) & np.isfinite(phi) & sel(np.nan_to_num(I, nan=-1.0))
                fit = profile_fits.fit_points(I[ok], phi[ok], mu[ok])
                out.append(dict(averaging=alabel, diameter=dlabel, fit_range=rlabel, points=int(ok.sum()),
                                runs=len(runs), **fit))
    return out


def markdown(rows):
    if not rows:
        return []
    lines = ["| averaging | d in I | fit range | runs | points | phi_c | A | A / study | mu_s | I_0 | mu_2 |",
             "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]

    def g(r, k, fmt):
        v = r.get(k)
        return fmt % v if v is not None and math.isfinite(v) else "-"

    for r in rows:
        ratio = r["A"] / STUDY["A"] if r.get("A") is not None else None
        lines.append("| %s | %s | %s | %d | %d | %s | %s | %s | %s | %s | %s |" % (
            r["averaging"], r["diameter"], r["fit_range"], r["runs"], r["points"], g(r, "phi_c", "%.4f"), g(r, "A", "%.4f"),
            "%.2f" % ratio if ratio is not None and math.isfinite(ratio) else "-", g(r, "mu_s", "%.4f"),
            g(r, "I_0", "%.3g"), g(r, "mu_2", "%.3g")))
    return lines


def distribution_rows(pairs, results):
    """The twin shear cells (by-number name, by-mass name): per run its mean phi and I
    over positions, and per distribution the phi(I) and mu(I) fit of its runs pooled."""
    rows = []
    for label, names in (("by number", [a for a, _ in pairs]), ("by mass", [b for _, b in pairs])):
        data = [r for r in (_run_data(results, n) for n in names) if len(r[0])]
        if len(data) < len(names):
            continue  # a run without recorded frames yet
        pts = [_points(frames, rho, "fields") for frames, _, _, _, rho in data]
        phi, I, mu = (np.concatenate([p[q] for p in pts]) for q in range(3))
        fit = profile_fits.fit_points(I, phi, mu)
        per_run = ", ".join("%s: phi %.4f at I %.3g" % (n, float(np.nanmean(p[0])), float(np.nanmean(p[1])))
                            for n, p in zip(names, pts))
        rows.append(dict(distribution=label, runs=per_run, **fit))
    return rows


def distribution_markdown(rows):
    if not rows:
        return []
    lines = ["| diameters uniform | runs (mean over positions) | phi_c | A | mu_s |", "|---|---|---:|---:|---:|"]
    for r in rows:
        lines.append("| %s | %s | %.4f | %.4f | %.4f |" % (r["distribution"], r["runs"], r.get("phi_c", math.nan),
                                                           r.get("A", math.nan), r.get("mu_s", math.nan)))
    return lines
