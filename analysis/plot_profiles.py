#!/usr/bin/python3
"""Figures of a dilatant-analyze output directory, in the style of the study (Figs. 2-4).

    /usr/bin/python3 plot_profiles.py OUT_DIR

Reads OUT_DIR/profiles.csv and OUT_DIR/fits.json (all numbers come from the C++ stage;
this script only draws) and writes OUT_DIR/phi_I.png and OUT_DIR/mu_I.png, each with a
linear and a semi-log panel. Markers are filled where mu < mu_s, open elsewhere; the
fitted phi(I) line and mu(I) curve are drawn solid, reference ones (--reference-fits)
dashed. A fit's status (fits.json) is in the titles and the legend: ok fits solid,
poorly constrained ones dotted, failed ones not drawn; fit curves span the fitted
points' range of I only. Needs matplotlib and numpy (Debian: python3-matplotlib, python3-numpy).
"""
import csv
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    import numpy as np
except ImportError as error:  # say what is missing instead of a traceback
    sys.exit(f"plot_profiles.py: {error}; use Debian's /usr/bin/python3 with python3-matplotlib")

MARKERS = ["o", "s", "^", "D", "v", "<", ">", "p", "h", "*"]


def read_profiles(path):
    series = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            def value(key):
                text = row[key]
                return float(text) if text else math.nan

            s = series.setdefault(row["series"], {"I": [], "phi": [], "mu": [], "I_se": [], "phi_se": [],
                                                  "mu_se": [], "below": []})
            for key in ("I", "phi", "mu", "I_se", "phi_se", "mu_se"):
                s[key].append(value(key))
            s["below"].append(row["below_mu_s"] == "1")
    return {name: {k: np.array(v) for k, v in s.items()} for name, s in series.items()}


def draw_points(ax, profiles, quantity):
    for k, (name, s) in enumerate(profiles.items()):
        marker = MARKERS[k % len(MARKERS)]
        colour = f"C{k % 10}"
        ok = np.isfinite(s["I"]) & np.isfinite(s[quantity]) & (s["I"] > 0)
        labelled = False  # the series' name on its first drawn markers, filled or open
        for below, face in ((False, "none"), (True, colour)):
            sel = ok & (s["below"] == below)
            if not sel.any():
                continue
            # Standard errors as thin bars behind the markers.
            ax.errorbar(s["I"][sel], s[quantity][sel], xerr=np.nan_to_num(s["I_se"][sel]),
                        yerr=np.nan_to_num(s[quantity + "_se"][sel]), fmt="none", ecolor=colour,
                        elinewidth=0.5, alpha=0.6, zorder=1)
            # The series' first drawn group carries its name, so a series whose markers
            # are all filled (all below mu_s) is still in the legend.
            ax.plot(s["I"][sel], s[quantity][sel], marker, mfc=face, mec=colour, ms=5, zorder=2,
                    label=None if labelled else name)
            labelled = True


def curve_range(fit):
    """The fit's curve over the I range of the points it was fitted to, not beyond."""
    lo, hi = fit.get("data_I_range", [None, None])
    if lo is None or hi is None or not (0 < lo <= hi):
        return None
    return np.geomspace(lo, hi, 200) if hi > lo else np.array([lo])


def reference_range(profiles, padding=1.25):
    """I values spanning the data, widened by `padding` each way (the reference lines)."""
    values = np.concatenate([s["I"][np.isfinite(s["I"]) & (s["I"] > 0)] for s in profiles.values()])
    if values.size == 0:
        return np.array([1e-3, 1.0])
    return np.geomspace(values.min() / padding, values.max() * padding, 200)


# Line style per fit status: a poorly constrained fit dotted, a failed one not drawn.
STYLE = {"ok": "k-", "poorly_constrained": "k:"}


def fit_status(fit):
    return fit.get("status", "failed")


def draw_fit(ax, fit, curve, label):
    """Draws a fit's curve in the style of its status, or only names it when it failed."""
    status = fit_status(fit)
    I = curve_range(fit)
    if status in STYLE and I is not None:
        ax.plot(I, curve(I), STYLE[status], lw=1, label=f"fit ({status.replace('_', ' ')}): {label}")
    else:
        # An empty handle so the legend still says the fit failed.
        ax.plot([], [], " ", label=f"fit {status}: no curve")


def draw_panel(ax, profiles, fits, quantity):
    """One panel: the points, the fit (by its status, over its points' I range), the reference lines a little wider."""
    I = reference_range(profiles)
    ref = fits["classification"]
    draw_points(ax, profiles, quantity)
    if quantity == "phi":
        p = fits["phi_I"]
        draw_fit(ax, p, lambda x: p["phi_c"] - p["A"] * x,
                 f"$\\phi_c$={p['phi_c']:.3f}, A={p['A']:.3f}" if fit_status(p) != "failed" else "")
        if ref["source"] != "fit":
            ax.plot(I, ref["ref_phi_c"] - ref["ref_A"] * I, "k--", lw=1, label="reference")
        ax.set_ylabel(r"$\phi$")
    else:
        m = fits["mu_I"]
        draw_fit(ax, m, lambda x: m["mu_s"] + (m["mu_2"] - m["mu_s"]) / (m["I_0"] / x + 1),
                 f"$\\mu_s$={m['mu_s']:.3f}, $I_0$={m['I_0']:.3g}, $\\mu_2$={m['mu_2']:.3f}"
                 if fit_status(m) != "failed" else "")
        if ref["source"] != "fit":
            ax.plot(I, ref["ref_mu_s"] + (ref["ref_mu_2"] - ref["ref_mu_s"]) / (ref["ref_I_0"] / I + 1), "k--",
                    lw=1, label="reference")
        ax.set_ylabel(r"$\mu$")


def figure(profiles, fits, quantity, out_path):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, log in zip(axes, (False, True)):
        draw_panel(ax, profiles, fits, quantity)
        ax.set_xlabel(r"$I$")
        if log:
            ax.set_xscale("log")
            # Plain numbers at 1, 2 and 5 per decade: matplotlib's default labels every
            # minor tick in 10^x notation, which overlap over less than a decade.
            plain = matplotlib.ticker.FormatStrFormatter("%g")
            ax.xaxis.set_major_formatter(plain)
            ax.xaxis.set_minor_locator(matplotlib.ticker.LogLocator(base=10, subs=(2.0, 5.0)))
            ax.xaxis.set_minor_formatter(plain)
        key = "phi_I" if quantity == "phi" else "mu_I"
        ax.set_title(f"{'semi-log' if log else 'linear'}; fit {fit_status(fits[key]).replace('_', ' ')}", fontsize=9)
    axes[0].legend(fontsize=7, frameon=False)
    fig.text(0.5, 0.005, r"filled markers: $\mu < \mu_s$", ha="center", fontsize=8)
    fig.tight_layout()
    fig.savefig(out_path, dpi=150)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    profiles = read_profiles(os.path.join(out, "profiles.csv"))
    with open(os.path.join(out, "fits.json")) as f:
        fits = json.load(f)
    figure(profiles, fits, "phi", os.path.join(out, "phi_I.png"))
    figure(profiles, fits, "mu", os.path.join(out, "mu_I.png"))
    print(f"wrote {os.path.join(out, 'phi_I.png')}, {os.path.join(out, 'mu_I.png')}")


if __name__ == "__main__":
    main()
