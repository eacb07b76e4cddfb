#!/usr/bin/env python3
"""The main job's result in a few lines: per wall speed, the layer-averaged phi, mu and
I of the coarse-grained profile (mean over the probe positions) against the study's
lines at that I, and the wall friction and bed height over the two halves of the
averaging window (the run's second half) from series.csv, which show whether it was steady.
Usage: main_summary.py OUT_DIR STUDY_CONSTANTS.json DURATION SPEED..."""
import csv
import json
import math
import sys


def mean(values):
    values = [v for v in values if not math.isnan(v)]
    return sum(values) / len(values) if values else float("nan")


def number(text):
    return float(text) if text not in ("", "nan") else float("nan")


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    out, constants, duration, speeds = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4:]
    with open(constants) as f:
        c = json.load(f)
    with open(out + "/analysis/profiles.csv") as f:
        rows = list(csv.DictReader(f))
    series = []
    for row in rows:
        if row["series"] not in series:
            series.append(row["series"])
    print("layer averages over %g-%g ms (mean of the profile's positions) against the study's lines:" %
          (500 * duration, 1000 * duration))
    for name, speed in zip(series, speeds):
        mine = [r for r in rows if r["series"] == name]
        I, phi, mu = (mean([number(r[k]) for r in mine]) for k in ("I", "phi", "mu"))
        phi_study = c["phi_c"] - c["A"] * I
        mu_study = c["mu_s"] + (c["mu_2"] - c["mu_s"]) / (1 + c["I_0"] / I)
        print("  %-11s I = %.3f  phi = %.4f (study %.4f)  mu = %.3f (study %.3f)" %
              (name, I, phi, phi_study, mu, mu_study))
        with open("%s/shear_V%s/series.csv" % (out, speed)) as f:
            s = list(csv.DictReader(f))
        halves = []
        cuts = [duration * f for f in (0.5, 0.75, 1.0)]
        for lo, hi in ((cuts[0], cuts[1]), (cuts[1], cuts[2] + 1e-9)):
            part = [r for r in s if lo < float(r["time"]) <= hi]
            friction = mean([float(r["top_shear_stress"]) / float(r["top_pressure"]) for r in part])
            height = mean([float(r["height"]) for r in part])
            halves.append("tau_w/P_w %.3f, height %.3f mm" % (friction, height * 1e3))
        print("  %-11s steady? %g-%g ms: %s; %g-%g ms: %s" %
              ("", 1e3 * cuts[0], 1e3 * cuts[1], halves[0], 1e3 * cuts[1], 1e3 * cuts[2], halves[1]))


if __name__ == "__main__":
    main()
