#!/usr/bin/python3
"""Sensitivity of the fitted constants to choices the study leaves open, from the
shear cells' profiles.csv (dilatant-analyze output): the convention of |gdot| (I),
the definition of mu, the I range of the fits and the probe range (positions near
the walls). Refits with numpy only: ordinary least squares for phi(I) (as Matlab's
polyfit) and, for mu(I), the exact least squares over mu_s, mu_2 for each I_0 on a
fine log grid (the model is linear in mu_s, mu_2 at fixed I_0).

The default row reproduces dilatant-analyze's own fit (fits.json) as a check.
usage: sensitivity.py ANALYSIS_DIR/shear/profiles.csv
"""

import csv
import math
import sys

import numpy as np


def load(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.append(r)

    def col(k):
        return np.array([float(r[k]) if r.get(k) not in (None, "") else np.nan for r in rows])

    d = {k: col(k) for k in ("phi", "I", "mu", "P", "tau", "sigma_xz", "sigma_zz", "position", "gdot")}
    d["series"] = np.array([r["series"] for r in rows])
    return d


def fit_line(I, phi):
    ok = np.isfinite(I) & np.isfinite(phi)
    if ok.sum() < 3:
        return float("nan"), float("nan")
    slope, icpt = np.polyfit(I[ok], phi[ok], 1)
    return float(icpt), float(-slope)


def fit_mu(I, mu):
    ok = np.isfinite(I) & np.isfinite(mu) & (I > 0)
    I, mu = I[ok], mu[ok]
    if len(I) < 4:
        return (float("nan"),) * 3
    best = None
    for I0 in np.exp(np.linspace(math.log(1e-3), math.log(1e3), 3000)):
        g = 1.0 / (I0 / I + 1.0)
        M = np.stack([1 - g, g], axis=1)  # mu = mu_s (1-g) + mu_2 g
        coef, *_ = np.linalg.lstsq(M, mu, rcond=None)
        r = float(np.sum((M @ coef - mu) ** 2))
        if best is None or r < best[0]:
            best = (r, coef[0], coef[1], I0)
    return float(best[1]), float(best[3]), float(best[2])


def variants(d):
    npos = np.nanmax(d["position"]) + 1
    inner = (d["position"] >= 3) & (d["position"] < npos - 3)
    allpos = np.ones_like(inner, dtype=bool)
    mu_xz = np.abs(d["sigma_xz"]) / d["P"]
    mu_xz_zz = np.abs(d["sigma_xz"]) / d["sigma_zz"]
    r2 = math.sqrt(2)
    return [
        ("default (dilatant-analyze conventions)", d["I"], d["mu"], allpos),
        ("I with gdot = sqrt(gdot_ab gdot_ab) (x sqrt 2)", d["I"] * r2, d["mu"], allpos),
        ("I with gdot = sqrt(D_ab D_ab) (/ sqrt 2)", d["I"] / r2, d["mu"], allpos),
        ("mu = abs(sigma_xz) / P", d["I"], mu_xz, allpos),
        ("mu = abs(sigma_xz) / sigma_zz", d["I"], mu_xz_zz, allpos),
        ("only I <= 0.3", d["I"], d["mu"], d["I"] <= 0.3),
        ("only I >= 0.01", d["I"], d["mu"], d["I"] >= 0.01),
        ("inner 24 of 30 positions (3 more from each wall)", d["I"], d["mu"], inner),
    ]


def table(path):
    try:
        d = load(path)
    except OSError:
        return []
    lines = ["| variant | points | phi_c | A | mu_s | I_0 | mu_2 |", "|---|---|---|---|---|---|---|"]
    for name, I, mu, sel in variants(d):
        pc, A = fit_line(I[sel], d["phi"][sel])
        ms, I0, m2 = fit_mu(I[sel], mu[sel])
        lines.append("| %s | %d | %.4f | %.4f | %.4f | %.3g | %.3g |" % (
            name, int((sel & np.isfinite(I)).sum()), pc, A, ms, I0, m2))
    return lines


if __name__ == "__main__":
    print("\n".join(table(sys.argv[1])))
