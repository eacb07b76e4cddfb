"""Where a geometry's phi leaves the local line phi = phi_c - A I of the shear cells, and
the highest phi it reaches (issue 13: the non-local branch, which the study places below
I ~ 0.1 and which approaches phi ~ 0.64), with block-bootstrap errors.

The line is the shear cells' pooled fit (the default conventions, profile_fits). At
each probe position of the geometry, from its time-averaged fields, the deviation
phi - (phi_c - A I). The departure is the largest I below LOCAL_TOP at which phi lies
more than ABOVE over the line: below it the positions are on the branch. Positions at
I >= LOCAL_TOP are left out of the search (near a moving wall phi rises over the line
again at I ~ 0.5-1, a different effect). The errors resample, in each replicate, every
shear cell's and the geometry's frames in circular blocks of ten correlation times
(profile_fits.resample), refit the line and find the departure and the highest phi again:
the line's uncertainty is in them."""

import math

import numpy as np

from . import profile_fits, store

# phi over the line by more than this: several times the scatter of the shear cells'
# own points about it (0.002-0.003 rms in the study profile's cells).
ABOVE = 0.005
# The departure is searched below this I: the top of the study's fitted range.
LOCAL_TOP = 0.3


def branch(I, phi, line, above=ABOVE, local_top=LOCAL_TOP):
    """The departure I (NaN when no position is above the line), the highest phi, the I
    where it is reached and the largest deviation from the line below local_top."""
    I, phi = np.asarray(I, float), np.asarray(phi, float)
    ok = np.isfinite(I) & np.isfinite(phi)
    dev = phi - (line["phi_c"] - line["A"] * I)
    off = ok & (dev > above) & (I < local_top)
    top = int(np.nanargmax(np.where(ok, phi, np.nan)))
    low = ok & (I < local_top)
    return dict(departure_I=float(I[off].max()) if off.any() else math.nan, phi_max=float(phi[top]),
                I_at_phi_max=float(I[top]), max_above_line=float(dev[low].max()) if low.any() else math.nan)


def branches(geometries, shear, results, density, replicates=200, seed=1):
    """geometries: [(run name, layered)]; shear: the shear cells' run names. One row per
    geometry: its frames and blocks, the point values and their block-bootstrap errors."""
    rng = np.random.default_rng(seed)
    cells = []
    for n in shear:
        t, a = profile_fits.load_run(results, n)
        if len(t) == 0:
            continue  # nothing recorded after its steady state yet
        cells.append((a, profile_fits.run_blocks(t, a, density, True)["block_frames"]))
    line = profile_fits.pooled_fit([np.nanmean(a, axis=0) for a, _ in cells], density, True)
    if "phi_c" not in line:
        return []
    runs = []
    for name, layered in geometries:
        t, a = profile_fits.load_run(results, name)
        if len(t) == 0:
            continue
        b = profile_fits.run_blocks(t, a, density, layered)
        phi, I, _ = profile_fits.derive(np.nanmean(a, axis=0), density, layered)
        runs.append(dict(name=name, layered=layered, frames=len(t), a=a, blocks=b, point=branch(I, phi, line)))
    reps = {r["name"]: [] for r in runs}
    for _ in range(replicates):
        rep_line = profile_fits.pooled_fit([np.nanmean(profile_fits.resample(rng, a, k), axis=0) for a, k in cells],
                                           density, True)
        for r in runs:
            m = np.nanmean(profile_fits.resample(rng, r["a"], r["blocks"]["block_frames"]), axis=0)
            phi, I, _ = profile_fits.derive(m, density, r["layered"])
            reps[r["name"]].append(branch(I, phi, rep_line))
    rows = []
    for r in runs:
        row = dict(name=r["name"], frames=r["frames"], block_frames=r["blocks"]["block_frames"],
                   blocks=r["blocks"]["blocks"], line_phi_c=line["phi_c"], line_A=line["A"])
        for k, v in r["point"].items():
            vals = np.array([x[k] for x in reps[r["name"]] if math.isfinite(x[k])])
            row[k] = v
            # Fewer than two blocks: the replicates cannot see the slow fluctuations.
            ok = r["blocks"]["blocks"] >= 2 and len(vals) > 1
            row[k + "_se"] = float(vals.std(ddof=1)) if ok else None
            row[k + "_ci95"] = [float(np.quantile(vals, 0.025)), float(np.quantile(vals, 0.975))] if ok else None
        rows.append(row)
    return rows


def finished_sets(runs, done):
    """Of the runs whose names are in `done`: the shear cells' names and the geometries
    (name, layered) whose branch is measured against them."""
    shear = [r["name"] for r in runs if r["group"] == "shear" and r["name"] in done]
    geometries = [(r["name"], r["group"] != "hopper") for r in runs
                  if r["group"] not in ("shear", "mass") and r["name"] in done]
    return shear, geometries


def of_finished(runs, done, results):
    """branches() of the finished geometries against the finished shear cells; none
    before two shear cells and a geometry have finished."""
    shear, geometries = finished_sets(runs, done)
    if len(shear) < 2 or not geometries:
        return []
    return branches(geometries, shear, results, store.material_density(results, shear[0]))


def markdown(rows):
    if not rows:
        return []

    def ci(r, k, fmt):
        if not math.isfinite(r[k]):
            return "- (never over the line)"
        c = r.get(k + "_ci95")
        return "%s (%s-%s)" % (fmt % r[k], fmt % c[0], fmt % c[1]) if c else fmt % r[k] + " (no error: < 2 blocks)"

    def blocks(r):
        if r["blocks"] >= 2:
            return "%d x %d frames" % (r["blocks"], r["block_frames"])
        return "< 2 of %d frames" % r["block_frames"]

    out = ["| run | frames | blocks | leaves the line below I (95 %% range) | highest phi (95 %% range) | at I | "
           "largest phi over the line, I < %g |" % LOCAL_TOP,
           "|---|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        out.append("| %s | %d | %s | %s | %s | %.2g | %.4f |" % (
            r["name"], r["frames"], blocks(r), ci(r, "departure_I", "%.3g"),
            ci(r, "phi_max", "%.4f"), r["I_at_phi_max"], r["max_above_line"]))
    return out
