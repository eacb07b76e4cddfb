"""The analysis steps of the campaign: dilatant-analyze over a group's frames, the
constants, the figures and the report."""

import os
import subprocess
import sys
import time

from . import conventions, nonlocal_branch, profile_fits, runs as runlist, store

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Analysis groups: (runs, extra dilatant-analyze options). "shear" pools every shear
# cell for the fits; the others use its mu_s (--reference-fits) to classify points.
GROUPS = {
    "shear": None,
    "other": ["gravity_hooke", "chute"],
    "hertz": ["gravity_hooke", "gravity_hertz"],
    "start": ["gravity_hooke", "gravity_hooke_linear"],
    "hopper": ["hopper"],
    "mass": None,  # the shear cells with diameters uniform by mass and their twins by number
}


# The groups whose fits are also made from the stored per-frame profiles (block bootstrap).
BLOCK_FIT_GROUPS = ["shear", "other", "hopper"]


def group_runs(group, runs):
    if group in ("shear", "shear_first_half", "shear_second_half"):
        return [r["name"] for r in runs if r["group"] == "shear"]
    if group == "mass":
        return [n for r in runs if r["group"] == "mass" for n in (r["twin"], r["name"])]
    return list(GROUPS[group])


def analyze_group(group, runs, bindir, work, results, bootstrap, threads, log=print):
    """dilatant-analyze over the recorded frames of the group's runs (in the work
    directory) into WORK/analysis/GROUP/."""
    names = group_runs(group, runs)
    at_hand = [frames_at_hand(os.path.join(work, "runs", n, "frames.h5"), os.path.join(results, n)) for n in names]
    recorded = [store.load_json(os.path.join(results, n, "done.json"))["frames_recorded"] for n in names]
    if at_hand != recorded:
        return stored_group(group, names, work, results, log)
    nrec = min(at_hand)
    window, boot = "-%d:" % nrec, bootstrap
    if group == "shear_first_half":
        window, boot = "-%d:-%d" % (2 * (nrec // 2), nrec // 2), min(bootstrap, 50)
    elif group == "shear_second_half":
        window, boot = "-%d:" % (nrec // 2), min(bootstrap, 50)
    out = os.path.join(work, "analysis", group)
    cmd = [runlist.executable(bindir, "dilatant-analyze")] + [os.path.join(work, "runs", n, "frames.h5") for n in names]
    cmd += ["--labels", ",".join(names), "--out", out, "--window", window, "--overwrite", "--bootstrap", str(boot),
            "--threads", str(threads)]
    if group == "hopper":
        cmd += ["--layout", "hopper"]
    if not group.startswith("shear"):
        cmd += ["--reference-fits", os.path.join(work, "analysis", "shear", "fits.json")]
    os.makedirs(out, exist_ok=True)
    t = time.time()
    with open(out + ".log", "w") as lf:
        lf.write("$ " + " ".join(cmd) + "\n")
        lf.flush()
        rc = subprocess.call(cmd, stdout=lf, stderr=subprocess.STDOUT)
    if rc != 0:
        raise RuntimeError("dilatant-analyze for %s failed (%d, see %s.log)" % (group, rc, out))
    wall = time.time() - t
    timings_path = os.path.join(work, "timings.json")
    timings = store.load_json(timings_path, {}) or {}
    timings[group] = wall
    store.save_json(timings_path, timings)
    log("analysis %s: %d runs, %.1f s" % (group, len(names), wall))
    return wall


def frames_at_hand(frames_h5, results):
    """Recorded frames of a run that its frame file holds: all of them, unless the run
    was continued on another machine (then only those written since; the stored
    per-frame profiles hold every one, reproduction/README.md)."""
    import h5py  # Debian's python3-h5py; only this step reads frame files

    state = store.load_json(os.path.join(results, "state.json"))
    recorded = store.load_json(os.path.join(results, "done.json"))["frames_recorded"]
    if not os.path.exists(frames_h5):
        return 0
    with h5py.File(frames_h5, "r") as f:
        times = [g.attrs["time"] for g in f["frames"].values()]
    held = sum(1 for t in times if t > state["t_steady"] + 1e-9)
    return min(recorded, held)


def stored_group(group, names, work, results, log=print):
    """The group's profiles.csv and fits.json from the stored per-frame profiles, when
    some of its recorded frames are not at hand (runs continued on other machines)."""
    density = store.material_density(results, names[0])
    ref = None
    if not group.startswith("shear"):
        ref = (store.load_json(os.path.join(work, "analysis", "shear", "fits.json")) or {}).get("mu_I", {}).get("mu_s")
    part = {"shear_first_half": "first", "shear_second_half": "second"}.get(group)
    columns, rows, fits = profile_fits.stored_analysis(names, results, density, group != "hopper", ref, part)
    out = os.path.join(work, "analysis", group)
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "profiles.csv"), "w") as f:
        f.write(",".join(columns) + "\n" + "".join(",".join(r) + "\n" for r in rows))
    store.save_json(os.path.join(out, "fits.json"), fits)
    log("analysis %s: from the stored per-frame profiles (frames not all at hand)" % group)
    return 0.0


# The figures' groups while a campaign runs (campaign.py interim): each from those of its
# runs that have finished; the two-run comparisons only once both have. The gravity cell
# started on the linear profile stands in beside the one from rest until that finishes.
INTERIM_GROUPS = {
    "other": ["gravity_hooke", "gravity_hooke_linear", "chute"],
    "hertz": ["gravity_hooke", "gravity_hertz"],
    "start": ["gravity_hooke", "gravity_hooke_linear"],
    "hopper": ["hopper"],
}


def interim_groups(runs, results):
    """{group: finished runs}, the shear cells first (the others classify their points by
    the shear cells' mu_s), groups without finished runs left out."""
    done = {r["name"] for r in runs if os.path.exists(os.path.join(results, r["name"], "done.json"))}
    out = {"shear": [r["name"] for r in runs if r["group"] == "shear" and r["name"] in done]}
    for group, names in INTERIM_GROUPS.items():
        have = [n for n in names if n in done]
        out[group] = have if group not in ("hertz", "start") or len(have) == len(names) else []
    return {g: names for g, names in out.items() if names}


def interim(runs, work, results, figdir, log=print):
    """Figures 2-4 and the pair comparisons from the finished runs' stored per-frame
    profiles, while the campaign still runs: WORK/interim/analysis/GROUP/ and the PNGs
    in figdir. Returns the groups drawn."""
    groups = interim_groups(runs, results)
    if "shear" not in groups:
        log("interim: no shear cell has finished, nothing to draw")
        return {}
    base = os.path.join(work, "interim")
    for group, names in groups.items():
        stored_group(group, names, base, results, log)
    if subprocess.call(["/usr/bin/python3", os.path.join(HERE, "figures.py"), "--out", base, "--figdir", figdir]):
        raise RuntimeError("figures.py failed for the interim figures")
    for group, names in groups.items():
        log("interim %s: %s" % (group, ", ".join(names)))
    return groups


def constants(fits_path):
    f = store.load_json(fits_path)
    if not f:
        return None
    out = {}
    for group, keys in (("phi_I", ("phi_c", "A")), ("mu_I", ("mu_s", "I_0", "mu_2"))):
        g = f.get(group, {})
        for k in keys:
            out[k] = dict(value=g.get(k), uncertainty=g.get(k + "_bootstrap_se"))
    return out


def branch_rows(runs, states, results):
    """The non-local branch of every finished geometry (pipeline/nonlocal_branch.py)."""
    done = {r["name"] for r in runs if states.get(r["name"], {}).get("phase") == "done"}
    return nonlocal_branch.of_finished(runs, done, results)


def report(profile, runs, work, results, docdir, log=print):
    """constants.json, the figures and report.md (+ docs/reproduction.md's generated
    block when docdir is the repository's docs/)."""
    figdir = os.path.join(docdir, "reproduction")
    os.makedirs(figdir, exist_ok=True)
    states = {r["name"]: store.load_json(os.path.join(results, r["name"], "state.json")) or {} for r in runs}
    c = constants(os.path.join(work, "analysis", "shear", "fits.json"))
    failed = []
    if c:
        store.save_json(os.path.join(figdir, "constants.json"), c)
    else:
        failed.append("shear-cell fit")
    if subprocess.call(["/usr/bin/python3", os.path.join(HERE, "figures.py"), "--out", work, "--figdir", figdir]):
        failed.append("figures")
    sys.path.insert(0, HERE)
    import report as report_module  # noqa: E402 - reproduction/report.py

    timings = store.load_json(os.path.join(work, "timings.json"), {}) or {}
    timings["git_commit"] = subprocess.run(["git", "-C", HERE, "describe", "--always", "--dirty"],
                                           capture_output=True, text=True).stdout.strip() or "?"
    block_fits = {}
    for g in BLOCK_FIT_GROUPS:
        b = store.load_json(os.path.join(results, "fits", g + ".json"))
        if b:
            block_fits[g] = b
    shear = [r["name"] for r in runs if r["group"] == "shear"]
    report_module.write(work, runs, states, timings, docdir, quick=profile == "quick", profile=profile,
                        block_fits=block_fits, conventions=conventions.table_rows(shear, results),
                        distributions=conventions.distribution_rows(
                            [(r["twin"], r["name"]) for r in runs if r["group"] == "mass"], results),
                        branches=branch_rows(runs, states, results))
    log("report: %s/report.md%s" % (work, (", FAILED: " + ", ".join(failed)) if failed else ""))
    return 1 if failed else 0
