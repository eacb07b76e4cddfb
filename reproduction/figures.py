#!/usr/bin/python3
"""Figures 2, 3, 4 of the study and the Hooke/Hertz comparison, from the campaign's
analysis outputs (profiles.csv, fits.json of dilatant-analyze). Only draws: every
number comes from dilatant-analyze. Small PNGs (< 150 KB each).

usage: figures.py --out CAMPAIGN_DIR --figdir DIR
"""

import argparse
import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PAPER = dict(phi_c=0.592, A=0.127, mu_s=0.374, I_0=0.767, mu_2=1.075)
DPI = 90


def read_profiles(path):
    if not os.path.exists(path):
        return {}
    out = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            out.setdefault(row["series"], []).append(row)

    def col(rows, k):
        return np.array([float(r[k]) if r.get(k) not in (None, "") else np.nan for r in rows])

    return {s: {k: col(rows, k) for k in ("z", "phi", "phi_se", "mu", "mu_se", "I", "I_se", "P", "gdot",
                                          "vx", "vz", "below_mu_s")} for s, rows in out.items()}


def load_fits(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def mu_model(I, mu_s, mu_2, I_0):
    # written as I / (I_0 + I): the same curve, and mu_s at I = 0 without a division by zero
    return mu_s + (mu_2 - mu_s) * I / (I_0 + I)


def label_of(name):
    if name.startswith("shear_P"):
        P = int(name[7:10])
        return "Pw=%d Pa, I*=%s" % (P, name.split("_I")[1])
    return {"gravity_hooke": "shear cell + gravity", "gravity_hertz": "shear cell + gravity (Hertz)",
            "gravity_hooke_linear": "shear cell + gravity (linear start)",
            "chute": "vertical chute", "hopper": "pseudo-2D hopper"}.get(name, name)


# fits.json's status per fit: ok solid, poorly constrained dotted, failed not drawn.
FIT_STYLE = {"ok": "k-", "poorly_constrained": "k:"}


def fit_style(fit):
    return FIT_STYLE.get(fit.get("status", "failed"))


def lines(ax, fits, kind, Imin, Imax, logx):
    I = np.logspace(math.log10(max(Imin, 1e-5)), math.log10(Imax), 200) if logx else np.linspace(0, Imax, 200)
    if kind == "phi":
        if fits and fit_style(fits["phi_I"]):
            f = fits["phi_I"]
            ax.plot(I, f["phi_c"] - f["A"] * I, fit_style(f), lw=1.2,
                    label="fit (%s): phi_c=%.3f, A=%.3f" % (f["status"].replace("_", " "), f["phi_c"], f["A"]))
        ax.plot(I, PAPER["phi_c"] - PAPER["A"] * I, "k--", lw=0.9, label="study: 0.592 - 0.127 I")
    else:
        if fits and fit_style(fits["mu_I"]):
            f = fits["mu_I"]
            ax.plot(I, mu_model(I, f["mu_s"], f["mu_2"], f["I_0"]), fit_style(f), lw=1.2,
                    label="fit (%s): mu_s=%.3f, I_0=%.2f, mu_2=%.2f" % (f["status"].replace("_", " "), f["mu_s"],
                                                                      f["I_0"], f["mu_2"]))
        ax.plot(I, mu_model(I, PAPER["mu_s"], PAPER["mu_2"], PAPER["I_0"]), "k--", lw=0.9, label="study")


def scatter(ax, data, names, key, filled_by_mu, cmap="viridis", markers=None):
    cols = plt.get_cmap(cmap)(np.linspace(0, 0.9, max(1, len(names))))
    for k, n in enumerate(names):
        d = data[n]
        m = markers[k % len(markers)] if markers else "o"
        ok = np.isfinite(d["I"]) & np.isfinite(d[key]) & (d["I"] > 0)
        below = (d["below_mu_s"] > 0.5) & ok if filled_by_mu else np.zeros_like(ok)
        above = ok & ~below
        ax.errorbar(d["I"][ok], d[key][ok], yerr=d[key + "_se"][ok], fmt="none", ecolor=cols[k], lw=0.5, alpha=0.6)
        ax.plot(d["I"][above], d[key][above], m, ms=4, mfc="none" if filled_by_mu else cols[k], mec=cols[k],
                label=label_of(n))
        if below.any():
            ax.plot(d["I"][below], d[key][below], m, ms=4, mfc=cols[k], mec=cols[k])


def two_panels(title):
    fig, axs = plt.subplots(1, 2, figsize=(9.0, 3.6), dpi=DPI)
    fig.suptitle(title, fontsize=9)
    for ax in axs:
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3, lw=0.5)
    axs[1].set_xscale("log")
    return fig, axs


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print("wrote %s (%.0f KB)" % (path, os.path.getsize(path) / 1024))


def imax_of(datas):
    v = [np.nanmax(d["I"]) for data in datas for d in data.values() if np.isfinite(d["I"]).any()]
    return max(v) * 1.1 if v else 1.0


def imin_of(datas):
    v = [np.nanmin(d["I"][d["I"] > 0]) for data in datas for d in data.values() if (d["I"] > 0).any()]
    return min(v) / 1.3 if v else 1e-3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--figdir", required=True)
    a = ap.parse_args()
    an = os.path.join(a.out, "analysis")
    os.makedirs(a.figdir, exist_ok=True)
    shear = read_profiles(os.path.join(an, "shear", "profiles.csv"))
    fits = load_fits(os.path.join(an, "shear", "fits.json"))
    other = read_profiles(os.path.join(an, "other", "profiles.csv"))
    hopper = read_profiles(os.path.join(an, "hopper", "profiles.csv"))
    hertz = read_profiles(os.path.join(an, "hertz", "profiles.csv"))
    others = dict(other)
    others.update(hopper)
    sn = sorted(shear, key=lambda n: (n[7:10], n))

    if shear:
        Imax = imax_of([shear])
        fig, ax = plt.subplots(figsize=(5.2, 3.8), dpi=DPI)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3, lw=0.5)
        p300 = [n for n in sn if n.startswith("shear_P300")]
        p100 = [n for n in sn if n.startswith("shear_P100")]
        scatter(ax, shear, p300, "phi", False, "Blues_r" if False else "winter", ["o"])
        scatter(ax, shear, p100, "phi", False, "autumn", ["s"])
        lines(ax, fits, "phi", 0, Imax, False)
        ax.set_xlabel("I", fontsize=8)
        ax.set_ylabel("phi", fontsize=8)
        ax.set_title("Fig. 2: shear cells (circles Pw=300 Pa, squares 100 Pa)", fontsize=8)
        ax.legend(fontsize=5, ncol=2)
        save(fig, os.path.join(a.figdir, "fig2_phi_I_shear.png"))

    # The campaign's "other" group holds gravity_hooke and the chute; the interim one
    # (campaign.py interim) whichever gravity cells have finished.
    on = [n for n in ("gravity_hooke", "gravity_hooke_linear", "chute", "hopper") if n in others]
    if on:
        fig, axs = two_panels("Fig. 3: phi(I) outside simple shear (filled: mu < mu_s of the shear-cell fit)")
        Imax, Imin = imax_of([others]), imin_of([others])
        for ax, logx in zip(axs, (False, True)):
            scatter(ax, others, on, "phi", True, "tab10", ["o", "^", "s", "v"])
            lines(ax, fits, "phi", Imin, Imax, logx)
            ax.set_xlabel("I", fontsize=8)
            ax.set_ylabel("phi", fontsize=8)
        axs[0].legend(fontsize=6)
        save(fig, os.path.join(a.figdir, "fig3_phi_I_other.png"))

    if shear or on:
        fig, axs = two_panels("Fig. 4: mu(I); shear cells (grey) and the other geometries (filled: mu < mu_s)")
        Imax, Imin = imax_of([shear, others]), imin_of([shear, others])
        for ax, logx in zip(axs, (False, True)):
            for n in sn:
                d = shear[n]
                ax.plot(d["I"], d["mu"], ".", color="0.55", ms=3)
            if sn:
                ax.plot([], [], ".", color="0.55", label="shear cells (%d runs)" % len(sn))
            scatter(ax, others, on, "mu", True, "tab10", ["o", "^", "s", "v"])
            lines(ax, fits, "mu", Imin, Imax, logx)
            ax.set_xlabel("I", fontsize=8)
            ax.set_ylabel("mu", fontsize=8)
        axs[0].legend(fontsize=6)
        save(fig, os.path.join(a.figdir, "fig4_mu_I.png"))

    def compare_profiles(profiles, runs, title, path):
        """phi, mu and I across the bed for two runs of one analysis group."""
        fig, axs = plt.subplots(1, 3, figsize=(9.0, 3.2), dpi=DPI)
        fig.suptitle(title, fontsize=9)
        for ax, key in zip(axs, ("phi", "mu", "I")):
            for (n, label), st in zip(runs, ("o-", "s--")):
                d = profiles[n]
                ax.errorbar(d["z"] * 1e3, d[key], yerr=d[key + "_se"], fmt=st, ms=3, lw=0.8, label=label)
            ax.set_xlabel("z [mm]", fontsize=8)
            ax.set_ylabel(key, fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3, lw=0.5)
        axs[2].set_yscale("log")
        axs[0].legend(fontsize=7)
        save(fig, path)

    if "gravity_hooke" in hertz and "gravity_hertz" in hertz:
        compare_profiles(hertz, (("gravity_hooke", "hooke"), ("gravity_hertz", "hertz")),
                         "Shear cell with gravity: Hooke vs Hertz profiles", os.path.join(a.figdir, "hooke_hertz.png"))
    start = read_profiles(os.path.join(an, "start", "profiles.csv"))
    if "gravity_hooke" in start and "gravity_hooke_linear" in start:
        compare_profiles(start, (("gravity_hooke", "from rest"), ("gravity_hooke_linear", "from the linear profile")),
                         "Shear cell with gravity: the two starts after the same spin-up rule",
                         os.path.join(a.figdir, "gravity_start.png"))

if __name__ == "__main__":
    main()
