#!/usr/bin/python3
"""plot_profiles.py: every series is in the legend (also one whose markers are all
filled), and the fit curve spans the data's I range only. Exit 77 (ctest: skipped)
without matplotlib.

    python3 plot_profiles_test.py PATH/TO/plot_profiles.py
"""
import importlib.util
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as error:
    print(f"skipped: {error}")
    sys.exit(77)

spec = importlib.util.spec_from_file_location("plot_profiles", sys.argv[1])
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)


def series(I, below):
    I = np.array(I)
    return {"I": I, "phi": 0.6 - 0.1 * I, "mu": 0.4 + 0.1 * I, "I_se": 0 * I, "phi_se": 0 * I, "mu_se": 0 * I,
            "below": np.array(below)}


profiles = {
    "open": series([0.02, 0.05], [False, False]),
    "filled": series([0.01, 0.03], [True, True]),  # every marker filled: was left out of the legend
    "mixed": series([0.04, 0.08], [True, False]),
}
fits = {
    "phi_I": {"status": "ok", "phi_c": 0.6, "A": 0.1, "data_I_range": [0.01, 0.08]},
    "mu_I": {"status": "ok", "mu_s": 0.38, "mu_2": 0.9, "I_0": 0.3, "data_I_range": [0.01, 0.08]},
    "classification": {"source": "reference", "ref_phi_c": 0.59, "ref_A": 0.12, "ref_mu_s": 0.37,
                       "ref_mu_2": 1.0, "ref_I_0": 0.7},
}
for quantity in ("phi", "mu"):
    fig, ax = plt.subplots()
    plot.draw_panel(ax, profiles, fits, quantity)
    _, labels = ax.get_legend_handles_labels()
    for name in profiles:
        assert labels.count(name) == 1, (quantity, name, labels)
    fit = [line for line in ax.lines if line.get_label().startswith("fit")]
    assert len(fit) == 1, [line.get_label() for line in ax.lines]
    x = fit[0].get_xdata()
    # Data span I = 0.01 .. 0.08; a relative 1e-12 allows geomspace's rounding.
    assert abs(x.min() - 0.01) <= 1e-12 and abs(x.max() - 0.08) <= 1e-12 * 0.08, (x.min(), x.max())
    plt.close(fig)
print("plot_profiles: legends and fit ranges ok")
