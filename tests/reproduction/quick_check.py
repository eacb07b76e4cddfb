#!/usr/bin/python3
"""After the quick profile's real run (ctest reproduction_quick): every run finished with
its compact results stored and no checkpoint left, no frame file among the stored
results, and the fits from the stored per-frame profiles agree with dilatant-analyze's
over the frames.

  quick_check.py WORK RESULTS
  quick_check.py --fresh WORK RESULTS   after a second invocation on a copy of the stored
                                        results and an empty work directory (a fresh
                                        clone): no simulation rerun, the analysis from
                                        the stored profiles, the report written"""

import glob
import json
import os
import sys

fresh = sys.argv[1] == "--fresh"
work, results = sys.argv[2:4] if fresh else sys.argv[1:3]
failures = []
if fresh:
    with open(os.path.join(work, "analysis", "shear", "fits.json")) as f:
        source = json.load(f).get("source", "")
    if "stored" not in source:
        failures.append("the fresh clone's shear analysis is not from the stored profiles")
    if os.path.isdir(os.path.join(work, "runs")):
        failures.append("the fresh clone ran simulations again")
    if not os.path.exists(os.path.join(work, "report.md")):
        failures.append("no report.md on the fresh clone")
    print("FAILED: " + "; ".join(failures) if failures else "fresh clone: report from the stored results")
    sys.exit(1 if failures else 0)
runs = sorted(os.path.basename(os.path.dirname(p)) for p in glob.glob(os.path.join(results, "*", "state.json")))
if len(runs) != 11:
    failures.append("%d runs stored, expected the quick profile's 11" % len(runs))
for r in runs:
    d = os.path.join(results, r)
    for f in ("done.json", "series.csv.gz", "frame_profiles.csv.gz", "config.toml"):
        if not os.path.exists(os.path.join(d, f)):
            failures.append("%s: no %s" % (r, f))
    if os.path.exists(os.path.join(d, "checkpoint.tar.xz")):
        failures.append("%s: finished but its checkpoint is still stored" % r)
stored = [os.path.join(dp, f) for dp, _, fs in os.walk(results) for f in fs]
if any(f.endswith(".h5") for f in stored):
    failures.append("a frame file among the stored results")
size = sum(os.path.getsize(f) for f in stored)
if size > 2e6:  # ~1.2 MB measured: 11 runs x (10 frames of profiles + series)
    failures.append("stored results %.1f MB, more than 2 MB" % (size / 1e6))
with open(os.path.join(work, "analysis", "shear", "fits.json")) as f:
    cpp = json.load(f)
with open(os.path.join(results, "fits", "shear.json")) as f:
    py = json.load(f)["fits"]
# The stored profiles average the same frames; |gdot| from the two shear components
# instead of the full tensor and the fields rounded to 17 digits in the CSV: measured
# 0.0002 in phi_c and 0.001 in A on the quick cells, allowed 10x.
for key, group, tol in (("phi_c", "phi_I", 0.002), ("A", "phi_I", 0.01)):
    a, b = cpp[group][key], py[key]["value"]
    if not abs(a - b) <= tol:
        failures.append("%s: %.5f from the frames, %.5f from the stored profiles" % (key, a, b))
if not os.path.exists(os.path.join(work, "report.md")):
    failures.append("no report.md")
else:
    # The non-local branch table: a row for each finished geometry (the chute, the
    # gravity cells, the hopper), each with a highest phi.
    with open(os.path.join(work, "report.md")) as f:
        text = f.read()
    part = text.split("### The non-local branch of each geometry", 1)
    rows = [l for l in (part[1].split("\n### ")[0].splitlines() if len(part) == 2 else [])
            if l.startswith("| ") and not l.startswith("| run ")]
    names = {l.split("|")[1].strip() for l in rows}
    expected = {"chute", "gravity_hooke", "gravity_hooke_linear", "gravity_hertz", "hopper"}
    if names != expected:
        failures.append("report.md: non-local branch rows for %s, expected %s" % (sorted(names), sorted(expected)))
if failures:
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
print("quick campaign: %d runs stored (%.2f MB), fits from stored profiles agree" % (len(runs), size / 1e6))
