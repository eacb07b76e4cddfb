"""The campaign's state as Markdown, from the stored results alone: each run's phase
(`campaign.py status`), and from the finished runs the non-local branch of every
geometry and the shear cells' fits under each convention. `campaign.py status --doc
FILE` writes it between FILE's markers (docs/reproduction.md, the study profile's
section), so that the page shows what the stored results hold, whoever ran them."""

import os

from . import conventions, nonlocal_branch, profile_fits, store

BEGIN = "<!-- campaign-status:begin (campaign.py status --doc; do not edit by hand) -->"
END = "<!-- campaign-status:end -->"


def run_table(runs, results):
    """One row per run: phase, simulated time, steady-state start, stationarity, recorded time, wall hours."""
    out = ["| run | phase | simulated [s] | steady from [s] | stationary | recorded [s] | wall [h] |",
           "|---|---|---|---|---|---|---|"]
    for r in runs:
        st = store.load_json(os.path.join(results, r["name"], "state.json"))
        if not st:
            out.append("| %s | not started | | | | | |" % r["name"])
            continue
        wall = (st.get("wall_spinup", 0) + st.get("wall_record", 0)) / 3600
        t = st.get("t_end", st.get("t_steady", st["t"]) + st.get("t_recorded", 0))
        # Steady at the end of the spin-up, and (once finished) over the whole recording.
        stationary = {True: "yes", False: "**no**"}.get(st.get("converged"), "-")
        if st.get("converged") and not st.get("record_check", {}).get("ok", True):
            stationary = "**no**: drifts in the recording"
        stored = os.path.exists(os.path.join(results, r["name"], store.CHECKPOINT))
        phase = "finished" if st["phase"] == "done" else st["phase"] + (" (checkpoint stored)" if stored else "")
        steady = ("%.2f" % st["t_steady"] + (" (moved on %.1f)" % st["slid"] if st.get("slid") else "")
                  if "t_steady" in st else "-")
        out.append("| %s | %s | %.2f | %s | %s | %.2f | %.2f |" % (r["name"], phase, t, steady, stationary,
                                                                   st.get("t_recorded", 0), wall))
    return out


def block(runs, results):
    """The Markdown between the markers."""
    phase_of = {r["name"]: (store.load_json(os.path.join(results, r["name"], "state.json")) or {}).get("phase")
                for r in runs}
    done = {n for n, ph in phase_of.items() if ph == "done"}
    phases = list(phase_of.values())
    counts = "%d of %d runs finished, %d recording, %d in spin-up, %d not started" % (
        phases.count("done"), len(runs), phases.count("record"), phases.count("spinup"), phases.count(None))
    L = ["_From the stored results (`campaign.py status --doc`): %s; wall hours include time a run spent "
         "stopped._" % counts, ""]
    L += run_table(runs, results) + [""]
    shear, _ = nonlocal_branch.finished_sets(runs, done)
    branch_rows = nonlocal_branch.of_finished(runs, done, results)
    if branch_rows:
        L += ["The non-local branch of each finished geometry against the line of the %d finished shear cells "
              "(pipeline/nonlocal_branch.py: where phi lies more than %g over it below I = %g, and the highest phi; "
              "95 %% ranges of block-bootstrap replicates that resample the cells' and the geometry's frames; the "
              "study: phi leaves the line below I ~ 0.1 and approaches ~0.64):" % (
                  len(shear), nonlocal_branch.ABOVE, nonlocal_branch.LOCAL_TOP), ""]
        L += nonlocal_branch.markdown(branch_rows) + [""]
    if shear:
        L += ["The shear-cell fits under each convention the study leaves open (pipeline/conventions.py), from "
              "the %d finished cells (%s); the study: phi_c 0.592, A 0.127, mu_s 0.374:" % (len(shear),
                                                                                            ", ".join(shear)), ""]
        L += conventions.markdown(conventions.table_rows(shear, results)) + [""]
        L += [block_fit_line(shear, results), ""]
    return "\n".join(L).rstrip("\n") + "\n"


def block_fit_line(shear, results, replicates=200):
    """The default convention's fit of the finished cells with its block-bootstrap errors
    and the cells' correlation times (pipeline/profile_fits.py, fixed seed)."""
    b = profile_fits.block_fits(shear, results, store.material_density(results, shear[0]), True,
                                replicates=replicates)

    def value(k, digits):
        v = b["fits"].get(k, {})
        if v.get("value") is None:
            return "%s -" % k
        se = v.get("block_bootstrap_se")
        text = "%s %.*f" % (k, digits, v["value"])
        if se is not None:
            text += " +- %.*f" % (digits, se)
        if v.get("ci95"):
            text += " (95 %%: %.*f-%.*f)" % (digits, v["ci95"][0], digits, v["ci95"][1])
        return text

    taus = [t for r in b["runs"].values() for t in r["autocorr_time"].values() if t == t]
    blocks = [r["blocks"] for r in b["runs"].values()]
    return ("Block-bootstrap errors of the default convention's fit (%d replicates resampling each cell's frames in "
            "blocks of at least ten correlation times, pipeline/profile_fits.py): %s, %s, %s, %s, %s; the cells' "
            "correlation times of mean phi, I and mu %.2f-%.2f s, %d-%d blocks per cell." % (
                replicates, value("phi_c", 4), value("A", 4), value("mu_s", 4), value("I_0", 2), value("mu_2", 2),
                min(taus) if taus else float("nan"), max(taus) if taus else float("nan"), min(blocks), max(blocks)))


def replace(text, new_block, path="the document"):
    """text with the part between BEGIN and END replaced by new_block."""
    a, b = text.find(BEGIN), text.find(END)
    if a < 0 or b < a:
        raise ValueError("%s: no '%s' ... '%s' markers, in that order, for the campaign status" % (path, BEGIN, END))
    return text[:a + len(BEGIN)] + "\n" + new_block + text[b:]


def write(doc, runs, results):
    with open(doc) as f:
        text = f.read()
    text = replace(text, block(runs, results), doc)
    with open(doc, "w") as f:
        f.write(text)
