"""Generated tables of the campaign: OUT/report.md and the generated block of
DOC_DIR/reproduction.md (between the GENERATED markers; the text around them is
kept). Called by campaign.py."""

import csv
import json
import math
import os
import time

PAPER = dict(phi_c=0.592, A=0.127, mu_s=0.374, I_0=0.767, mu_2=1.075)
# the reproduction criteria of docs/study.md (I_0, mu_2 weakly constrained: no criterion)
CRITERIA = dict(phi_c=("abs", 0.01), A=("rel", 0.25), mu_s=("abs", 0.03))
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEGIN = "<!-- GENERATED:BEGIN (reproduction/report.py rewrites this block) -->"
END = "<!-- GENERATED:END -->"


def _load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _profiles(path):
    out = {}
    if not os.path.exists(path):
        return out
    with open(path) as f:
        for r in csv.DictReader(f):
            out.setdefault(r["series"], []).append(r)
    return out


def _mean(rows, k):
    v = [float(r[k]) for r in rows if r.get(k) not in (None, "")]
    v = [x for x in v if math.isfinite(x)]
    return sum(v) / len(v) if v else float("nan")


def _f(v, p=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return "%.*f" % (p, v)


def _g(v):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return "%.3g" % v


def constants_table(fits):
    lines = ["| constant | dilatant | uncertainty (bootstrap SE) | 95 % CI | study | criterion | met |",
             "|---|---|---|---|---|---|---|"]
    for k, grp in (("phi_c", "phi_I"), ("A", "phi_I"), ("mu_s", "mu_I"), ("I_0", "mu_I"), ("mu_2", "mu_I")):
        g = fits.get(grp, {})
        v, se, ci = g.get(k), g.get(k + "_bootstrap_se"), g.get(k + "_ci95") or [None, None]
        crit, met = "-", "-"
        if k in CRITERIA and v is not None:
            kind, tol = CRITERIA[k]
            crit = ("+- %.2f" % tol) if kind == "abs" else ("+- %d %%" % (tol * 100))
            dev = abs(v - PAPER[k]) if kind == "abs" else abs(v - PAPER[k]) / PAPER[k]
            met = "yes" if dev <= tol else "**no**"
        lines.append("| %s | %s | %s | [%s, %s] | %s | %s | %s |" % (
            k, _f(v, 4), _f(se, 4), _f(ci[0], 3), _f(ci[1], 3), PAPER[k], crit, met))
    lines.append("")
    lines.append("Fit points: %s positions (phi(I) rms residual %s, mu(I) rms residual %s)." % (
        fits.get("phi_I", {}).get("points"), _g(fits.get("phi_I", {}).get("rms_residual")),
        _g(fits.get("mu_I", {}).get("rms_residual"))))
    return lines


def runs_table(runs, states, shear_profiles):
    lines = ["| run | Pw [Pa] | Vw [m/s] | particles | spin-up waited [s] | stationary | recorded [s] (frames) |"
             " mean I | mean phi | mean sigma_zz / Pw | wall: spin-up + record [s] | particle-steps/s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        s = states.get(r["name"])
        if not s or (s.get("phase") == "spinup" and not s.get("t")):
            lines.append("| %s | %s | %s | - | not run | | | | | | | |" % (r["name"], _g(r.get("Pw")),
                                                                       _g(r.get("Vw"))))
            continue
        done = s.get("phase") == "done"
        rows = shear_profiles.get(r["name"], [])
        szz = _mean(rows, "sigma_zz") / r["Pw"] if rows and r.get("Pw") else None
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["name"], _g(r.get("Pw")), _g(r.get("Vw")), s.get("particles", "-"),
            _f(s.get("t_steady"), 2) if "t_steady" in s else "(%s so far)" % _f(s.get("t"), 2),
            ("yes" if s.get("converged") else "**no**") if "converged" in s else "-",
            ("%s (%d)" % (_f(s["phases"]["record"], 2), s.get("frames_recorded", 0))) if done else
            s.get("phase", "-"),
            _f(_mean(rows, "I"), 3) if rows else "-", _f(_mean(rows, "phi"), 4) if rows else "-",
            _f(szz, 3), "%.0f + %.0f" % (s.get("wall_spinup", 0), s.get("wall_record", 0)),
            _g(s.get("particle_steps_per_s"))))
    return lines


def stationarity_table(runs, states):
    lines = ["| run | at the end of the spin-up: drift across the last window / limit | autocorrelation time"
             " in the recording [ms] | drift within the recording window |",
             "|---|---|---|---|"]
    for r in runs:
        s = states.get(r["name"])
        if not s or not s.get("checks"):
            continue
        last = s["checks"][-1]["details"] if "t_steady" in s else {}
        if "t_steady" in s:
            for c in s["checks"]:
                if abs(c["t"] - s["t_steady"]) < 1e-9 and "details" in c:
                    last = c["details"]
        det = "; ".join("%s %.2g/%.2g" % (k, d["drift"], d["limit"]) for k, d in last.items())
        acf = "; ".join("%s %.1f" % (k, 1e3 * v) for k, v in (s.get("autocorr_time") or {}).items()
                        if v is not None and math.isfinite(v))
        rc = s.get("record_check", {}).get("details", {})
        rec = "; ".join("%s %.2g/%.2g%s" % (k, d["drift"], d["limit"], "" if d["ok"] else " (!)")
                        for k, d in rc.items())
        lines.append("| %s | %s | %s | %s |" % (r["name"], det, acf, rec))
    return lines


def halves_table(an):
    a = _profiles(os.path.join(an, "shear_first_half", "profiles.csv"))
    b = _profiles(os.path.join(an, "shear_second_half", "profiles.csv"))
    fa = _load(os.path.join(an, "shear_first_half", "fits.json"))
    fb = _load(os.path.join(an, "shear_second_half", "fits.json"))
    if not a or not b:
        return []
    lines = ["| run | mean phi, 1st half | 2nd half | mean mu, 1st half | 2nd half | mean I, 1st | 2nd |",
             "|---|---|---|---|---|---|---|"]
    for n in sorted(a):
        if n not in b:
            continue
        lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            n, _f(_mean(a[n], "phi"), 4), _f(_mean(b[n], "phi"), 4), _f(_mean(a[n], "mu"), 3),
            _f(_mean(b[n], "mu"), 3), _f(_mean(a[n], "I"), 3), _f(_mean(b[n], "I"), 3)))
    if fa and fb:
        lines.append("")
        lines.append("Fits of each half: phi_c %s / %s, A %s / %s, mu_s %s / %s." % (
            _f(fa["phi_I"].get("phi_c"), 4), _f(fb["phi_I"].get("phi_c"), 4), _f(fa["phi_I"].get("A"), 3),
            _f(fb["phi_I"].get("A"), 3), _f(fa["mu_I"].get("mu_s"), 3), _f(fb["mu_I"].get("mu_s"), 3)))
    return lines


def comparison_table(an, group, a, b, label_a, label_b):
    """Two runs of one analysis group side by side, position by position."""
    p = _profiles(os.path.join(an, group, "profiles.csv"))
    if a not in p or b not in p:
        return []
    h, z = p[a], p[b]
    lines = ["| quantity | %s (mean over positions) | %s | largest difference at one position | its SE |" % (
             label_a, label_b), "|---|---|---|---|---|"]
    for k in ("phi", "mu", "I", "P"):
        diffs = []
        for ra, rb in zip(h, z):
            if ra.get(k) and rb.get(k):
                se = math.hypot(float(ra.get(k + "_se") or 0), float(rb.get(k + "_se") or 0))
                diffs.append((abs(float(ra[k]) - float(rb[k])), se))
        dmax = max(diffs) if diffs else (float("nan"), float("nan"))
        lines.append("| %s | %s | %s | %s | %s |" % (k, _g(_mean(h, k)), _g(_mean(z, k)), _g(dmax[0]), _g(dmax[1])))
    return lines


def timings_table(timings, states):
    lines = ["| part | wall [s] |", "|---|---|"]
    for k in ("build", "shear", "shear_first_half", "shear_second_half", "other", "hertz", "start", "hopper",
              "figures"):
        if k in timings:
            lines.append("| %s | %.1f |" % ("analysis " + k if k not in ("build", "figures") else k, timings[k]))
    tot = sum(s.get("wall_total", s.get("wall_spinup", 0) + s.get("wall_record", 0)) for s in states.values())
    lines.append("| all simulations (sum over runs, run %s at a time) | %.0f |" % ("2", tot))
    if "simulations_last_invocation" in timings:
        lines.append("| simulations, elapsed in the last invocation | %.0f |" % timings["simulations_last_invocation"])
    return lines


def budget(runs, states):
    """Predicted wall time of the full campaign from the measured throughput."""
    rates = [s["particle_steps_per_s"] for s in states.values() if s.get("particle_steps_per_s")]
    if not rates:
        return []
    rate = sorted(rates)[len(rates) // 2]
    worst = 0.0
    for r in runs:
        ph = r["phases"]
        worst += r["particles"] * (ph.spin_max + ph.record + (ph.slide_max or 0)) / r["timestep"] / rate
    return ["Median measured throughput per run: %.3g particle-steps/s (1 thread per run). Worst case "
            "(every run waiting its full spin-up limit and moving its recording on to its limit) for all %d runs: %.0f core-s, i.e. %.0f min on 2 cores "
            "with 2 runs at a time (hopper settling, analysis and load from other processes not included)." % (
                rate, len(runs), worst, worst / 2 / 60)]


def block_fits_tables(block_fits):
    """The fits from the stored per-frame profiles with their block-bootstrap errors, and
    each run's correlation times and blocks (pipeline/profile_fits.py)."""
    if not block_fits:
        return [], []
    keys = ("phi_c", "A", "mu_s", "I_0", "mu_2")
    fits = ["| group | " + " | ".join(keys) + " |", "|---|" + "---|" * len(keys)]
    runs = ["| run | frames | frame interval [s] | tau phi [s] | tau I [s] | tau mu [s] | block [frames] | blocks |",
            "|---|---|---|---|---|---|---|---|"]
    for group in sorted(block_fits):
        b = block_fits[group]
        cells = []
        for k in keys:
            f = b["fits"].get(k)
            cells.append("-" if not f else "%s +- %s" % (_g(f["value"]), _g(f["block_bootstrap_se"])
                                                        if f["block_bootstrap_se"] is not None else "(too few blocks)"))
        fits.append("| %s | %s |" % (group, " | ".join(cells)))
        for name, r in sorted(b["runs"].items()):
            t = r["autocorr_time"]
            runs.append("| %s | %d | %s | %s | %s | %s | %d | %d%s |" % (
                name, r["frames"], _g(r["frame_interval"]), _g(t["phi"]), _g(t["I"]), _g(t["mu"]), r["block_frames"],
                r["blocks"], "" if r["enough_blocks"] else " (few)"))
    return fits, runs


def write(out, runs, states, timings, doc_dir, quick=False, profile=None, block_fits=None, conventions=None,
          distributions=None, branches=None):
    an = os.path.join(out, "analysis")
    fits = _load(os.path.join(an, "shear", "fits.json"))
    shear_profiles = _profiles(os.path.join(an, "shear", "profiles.csv"))
    done = [r["name"] for r in runs if states.get(r["name"], {}).get("phase") == "done"]
    missing = [r["name"] for r in runs if r["name"] not in done]
    L = []
    L.append("_Generated %s (analysis at dilatant %s) by `reproduction/run.sh%s` from %s; %d of %d runs finished%s._" % (
        time.strftime("%Y-%m-%d %H:%M"), timings.get("git_commit", "?"),
        " --profile " + profile if profile else " --quick" if quick else "", (os.path.relpath(out, REPO)
        if out.startswith(REPO + os.sep) else out), len(done), len(runs), (" (not yet: " + ", ".join(missing) + ")") if missing else ""))
    L.append("")
    def section(title, rows, intro=None):
        """A titled block of the report; nothing when its table is empty."""
        if not rows:
            return
        if title:
            L.extend(["### " + title, ""])
        if intro:
            L.extend([intro, ""])
        L.extend(rows + [""])

    section("Fitted constants (shear cells pooled)", constants_table(fits) if fits else ["(no shear-cell fit yet)"])
    section("Runs", runs_table(runs, states, shear_profiles))
    section("Steady state and averaging", stationarity_table(runs, states))
    bf, bruns = block_fits_tables(block_fits)
    section("Fits with block-bootstrap errors (stored per-frame profiles)", bf,
            "The same phi(I) and mu(I) fits from each run's stored per-frame profiles, the errors from "
            "resampling blocks of frames at least ten correlation times long (pipeline/profile_fits.py): "
            "frames closer than their correlation time are not independent, unlike in the point bootstrap above.")
    section("Correlation times of the recorded frames", bruns,
            "Integrated autocorrelation times of each run's mean phi, I and mu over its probe positions, "
            "frame by frame, and the blocks they give.")
    section(None, halves_table(an), "Convergence of the averaging window: each shear cell analysed over the first "
            "and the second half of its recording window separately.")
    import sensitivity  # noqa: E402 - reproduction/ is on sys.path (campaign.py)

    section("Sensitivity to the choices the study leaves open (refits of the same shear-cell profiles)",
            sensitivity.table(os.path.join(an, "shear", "profiles.csv")),
            "The default convention: gdot = sqrt(gdot_ab gdot_ab / 2) with gdot_ab = dV_a/dr_b + dV_b/dr_a "
            "(simple shear: gdot), mu = sqrt(tau_ab tau_ab / 2) / P (docs/analysis.md).")
    from pipeline import conventions as conventions_module  # noqa: E402

    section("Conventions the study leaves open (shear cells, stored per-frame profiles)",
            conventions_module.markdown(conventions or []),
            "The fits under each candidate reading of the study's protocol (pipeline/conventions.py): the "
            "averaging order (the study: \"the values at each position were subsequently averaged over 200 "
            "time steps\"), the diameter in I (\"the local particle diameter\"), the range of the fit. "
            "The study: phi_c 0.592, A 0.127, mu_s 0.374.")
    section("Diameters uniform by mass instead of by number (twin shear cells at 100 Pa)",
            conventions_module.distribution_markdown(distributions or []),
            "The same cells, walls and Vw with particles.size_distribution = mass (every diameter carrying "
            "the same mass, as LIGGGHTS weighs its particle distributions; the study does not say which): "
            "the fit of each pair of runs, default conventions.")
    from pipeline import nonlocal_branch as branch_module  # noqa: E402

    section("The non-local branch of each geometry (stored per-frame profiles)", branch_module.markdown(branches or []),
            "Where each finished geometry's phi leaves the line phi_c - A I of the finished shear cells (more than "
            "%g over it, at I below %g) and the highest phi it reaches, with the 95 %% range of block-bootstrap "
            "replicates that resample the shear cells' and the geometry's frames (pipeline/nonlocal_branch.py). "
            "The study: phi leaves the line below I ~ 0.1 and approaches ~0.64." % (branch_module.ABOVE,
                                                                                    branch_module.LOCAL_TOP))
    section("Hooke vs Hertz (shear cell with gravity)",
            comparison_table(an, "hertz", "gravity_hooke", "gravity_hertz", "Hooke", "Hertz"))
    section("Initial velocity of the shear cell with gravity",
            comparison_table(an, "start", "gravity_hooke", "gravity_hooke_linear", "from rest",
                             "from the linear profile"),
            "The same cell started at rest and on the linear profile 0..Vw, each averaged over its recording "
            "window after the same spin-up rule: the difference is what the spin-up leaves unconverged.")
    section("Wall times", timings_table(timings, states))
    L += budget(runs, states)
    text = "\n".join(L) + "\n"
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(text)
    doc = os.path.join(doc_dir, "reproduction.md")
    if os.path.exists(doc):
        with open(doc) as f:
            old = f.read()
        if BEGIN in old and END in old:
            new = old[: old.index(BEGIN) + len(BEGIN)] + "\n" + text + old[old.index(END):]
        else:
            new = old.rstrip() + "\n\n" + BEGIN + "\n" + text + END + "\n"
    else:
        new = "# Reproduction (generated)\n\n" + BEGIN + "\n" + text + END + "\n"
    with open(doc, "w") as f:
        f.write(new)
    print("wrote %s and %s" % (os.path.join(out, "report.md"), doc))
