#!/usr/bin/python3
"""plot_profiles.py shows each fit's status: ok solid, poorly constrained dotted, failed
not drawn but named in the legend; curves span the fitted points' I range; the titles
say the status. Exit 0 on success, 77 (skipped) without matplotlib."""
import importlib.util
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError:
    sys.exit(77)

script = sys.argv[1]
spec = importlib.util.spec_from_file_location("plot_profiles", script)
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)


def fit(status, lo=0.01, hi=0.1):
    return {"status": status, "status_reason": "", "data_I_range": [lo, hi], "mu_s": 0.38, "mu_2": 1.1,
            "I_0": 0.3, "phi_c": 0.59, "A": 0.16}


def drawn(status):
    fig, ax = plt.subplots()
    plot.draw_fit(ax, fit(status), lambda x: 0.59 - 0.16 * x, "label")
    lines = ax.get_lines()
    plt.close(fig)
    assert len(lines) == 1, (status, lines)
    return lines[0]


ok = drawn("ok")
assert ok.get_linestyle() == "-" and "(ok)" in ok.get_label(), ok.get_label()
x = ok.get_xdata()
assert abs(x.min() - 0.01) < 1e-12 and abs(x.max() - 0.1) < 1e-12, (x.min(), x.max())  # not beyond the data
poor = drawn("poorly_constrained")
assert poor.get_linestyle() == ":" and "poorly constrained" in poor.get_label(), poor.get_label()
failed = drawn("failed")
assert len(failed.get_xdata()) == 0 and "failed" in failed.get_label(), failed.get_label()

# The whole figure: a failed mu(I) fit with null constants draws, and says so in the titles.
out = sys.argv[2]
os.makedirs(out, exist_ok=True)
with open(os.path.join(out, "profiles.csv"), "w") as f:
    f.write("series,source,position,I,I_se,phi,phi_se,mu,mu_se,below_mu_s\n")
    for k in range(5):
        f.write(f"a,a.h5,{k},{0.01 * (k + 1)},0.001,{0.59 - 0.016 * (k + 1)},0.001,{0.4 + 0.01 * k},0.01,1\n")
fits = {"phi_I": fit("ok"), "mu_I": dict(fit("failed"), mu_s=None, mu_2=None, I_0=None),
        "classification": {"source": "fit"}}
profiles = plot.read_profiles(os.path.join(out, "profiles.csv"))
titles = []
real_close = plt.close
plt.close = lambda fig: titles.extend(ax.get_title() for ax in fig.axes) or real_close(fig)
plot.figure(profiles, fits, "mu", os.path.join(out, "mu_I.png"))
plot.figure(profiles, fits, "phi", os.path.join(out, "phi_I.png"))
plt.close = real_close
assert titles == ["linear; fit failed", "semi-log; fit failed", "linear; fit ok", "semi-log; fit ok"], titles
print("plot status: ok")
