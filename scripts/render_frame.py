#!/usr/bin/python3
"""Draws one frame of a dilatant frame file: particles projected on the x-z plane,
free particles coloured by a velocity component, wall (kinematic) particles grey.

Needs Debian's h5py and matplotlib: run it with /usr/bin/python3.
  /usr/bin/python3 scripts/render_frame.py RUN/frames.h5 out.png [--step N] [--color vx|vz|speed]
"""
import argparse
import sys

try:
    import h5py
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:  # the python3 first on PATH may lack Debian's packages
    sys.exit(f"render_frame.py: {e}; run it with /usr/bin/python3 (python3-h5py, python3-matplotlib)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frames")
    ap.add_argument("png")
    ap.add_argument("--step", type=int, help="frame step (default: the last frame)")
    ap.add_argument("--color", default="vx", choices=["vx", "vz", "speed"])
    ap.add_argument("--title", default="")
    ap.add_argument("--width", type=float, default=4.0, help="figure width in inches")
    a = ap.parse_args()

    with h5py.File(a.frames, "r") as f:
        names = sorted(k for k in f["frames"] if "time" in f["frames"][k].attrs)
        name = names[-1] if a.step is None else f"{a.step:010d}"
        g = f["frames"][name]
        x = g["position"][()]
        v = g["velocity"][()]
        r = g["radius"][()]
        group = g["group"][()]
        t = g.attrs["time"]
        scenario = f.attrs["scenario"]
        lo, hi = f["domain"].attrs["lo"], f["domain"].attrs["hi"]

    value = {"vx": v[:, 0], "vz": v[:, 2], "speed": np.linalg.norm(v, axis=1)}[a.color]
    free = group == 0
    xz = x[:, [0, 2]] * 1e3
    extent = (hi - lo) * 1e3
    height = a.width * min(3.0, max(0.6, extent[2] / extent[0]))
    fig, ax = plt.subplots(figsize=(a.width, height), dpi=100)
    ax.set_xlim(lo[0] * 1e3, hi[0] * 1e3)
    ax.set_ylim(xz[:, 1].min() - 1, xz[:, 1].max() + 1)
    ax.set_aspect("equal")
    fig.tight_layout()
    fig.canvas.draw()
    # Marker areas in points^2 from the diameters: points per mm of the drawn axes.
    ppm = ax.get_window_extent().width * 72 / fig.dpi / extent[0]
    area = (2 * r * 1e3 * ppm) ** 2
    ax.scatter(xz[~free, 0], xz[~free, 1], s=area[~free], c="0.6", lw=0, rasterized=True)
    sc = ax.scatter(xz[free, 0], xz[free, 1], s=area[free], c=value[free], cmap="viridis", lw=0, rasterized=True)
    fig.colorbar(sc, ax=ax, label=f"{a.color} [m/s]", shrink=0.8)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("z [mm]")
    ax.set_title(a.title or f"{scenario}, t = {t:.3f} s", fontsize=9)
    fig.savefig(a.png, dpi=90, bbox_inches="tight")


if __name__ == "__main__":
    main()
