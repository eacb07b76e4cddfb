#!/usr/bin/python3
"""Campaign driver: reproduce the study's Figures 2-4 and fitted constants.

Runs every simulation of the campaign (shear cells at Pw = 100 and 300 Pa over a
series of Vw, the gravity shear cell with Hooke and Hertz, the vertical chute and
the pseudo-2D hopper) through the scenario executables, each in two phases:

  spin-up  : chunks of simulated time, one frame + checkpoint per chunk; after each
             chunk the run's time series (series.csv) is tested for stationarity;
  record   : once stationary, the run is resumed with the recording frame interval
             for the averaging window; only those frames are analysed.

Then dilatant-analyze on each group (shear cells pooled for the fits), the figures
(reproduction/figures.py), constants.json and the generated parts of the document.

Resumable: each run keeps its phase in RUNDIR/driver.json; finished runs are skipped,
interrupted ones continue from their last checkpoint. Only Debian's python3 and
numpy are used (matplotlib in figures.py).

See reproduction/README.md.
"""

import argparse
import concurrent.futures as cf
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import threading
import time

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HERE = os.path.join(REPO, "reproduction")

# ---------------------------------------------------------------------------
# The campaign
# ---------------------------------------------------------------------------

D_M = 0.8e-3       # mean diameter [m]
RHO_S = 2500.0     # particle density [kg/m^3]
H_NOMINAL = 0.040  # bed height used to turn a target I into Vw (the study: about 40 mm)

# Target inertial numbers of the shear-cell series, the same for both pressures.
I_TARGETS = [0.005, 0.01, 0.03, 0.08, 0.15, 0.3]
I_TARGETS_QUICK = [0.02, 0.3]


def wall_velocity(I, P, H=H_NOMINAL):
    """Vw giving the target I with I = gdot d sqrt(rho_s/P) and gdot ~ Vw/H."""
    return I / (D_M * math.sqrt(RHO_S / P)) * H


class Phases:
    """Spin-up and recording times of one run [s of simulated time]."""

    def __init__(self, chunk, window, spin_min, spin_max, record, frame_every):
        self.chunk, self.window = chunk, window
        self.spin_min, self.spin_max = spin_min, spin_max
        self.record, self.frame_every = record, frame_every

    def frames(self):
        return int(round(self.record / self.frame_every))

    def as_dict(self):
        return dict(chunk=self.chunk, window=self.window, spin_min=self.spin_min, spin_max=self.spin_max,
                    record=self.record, frame_every=self.frame_every)


# Defaults of the full campaign (see reproduction/README.md "Budget" for the estimate).
CELL_PHASES = Phases(chunk=0.05, window=0.1, spin_min=0.1, spin_max=0.4, record=0.3, frame_every=0.005)
# With gravity the bed below the flowing layer creeps and takes long to settle (from
# the linear profile the mean velocity falls from Vw/2 = 2 to 1.2 m/s over the first
# 0.28 s and is still falling at 1.1 s): longer spin-up. The chute accelerates for
# about 0.7 s (mean vx 0.16 m/s at 23 ms, 0.40 at 0.5 s, 0.42 at 0.7 s).
GRAVITY_PHASES = Phases(chunk=0.05, window=0.1, spin_min=0.1, spin_max=0.8, record=0.3, frame_every=0.005)
CHUTE_PHASES = Phases(chunk=0.05, window=0.1, spin_min=0.1, spin_max=0.8, record=0.3, frame_every=0.005)
HOPPER_PHASES = Phases(chunk=0.05, window=0.1, spin_min=0.1, spin_max=0.3, record=0.2, frame_every=0.01)
QUICK_CELL = Phases(chunk=0.01, window=0.01, spin_min=0.01, spin_max=0.03, record=0.02, frame_every=0.002)
QUICK_HOPPER = Phases(chunk=0.01, window=0.01, spin_min=0.01, spin_max=0.03, record=0.02, frame_every=0.002)

# Default hopper size. The study filled 53125 particles to ~160 mm; the probes sit
# 1.2-15 mm above the outlet, where a head of > 10 outlet widths makes the flow
# independent of the fill height (Janssen/Beverloo), so the budgeted default fills
# fewer particles. --hopper-count 53125 gives the study's fill.
HOPPER_COUNT = 20000
HOPPER_WALL_HEIGHT = 0.12

# Steady-state tolerances per series column: (column, kind, tolerance)
#   rel: drift <= tol * |mean|   abs: drift <= tol
# where drift = |slope| x window of a straight line fitted to the last `window` of the
# series; except for the "strict" columns a drift within 3 standard errors (noise,
# from the detrended residuals and their autocorrelation time) also passes. Two
# consecutive passing chunk ends are required.
CELL_CHECKS = [("height", "rel", 0.002, "strict"), ("wall_mu", "abs", 0.02), ("kinetic_energy", "rel", 0.10),
               ("mean_velocity_x", "rel", 0.05)]
CHUTE_CHECKS = [("mean_velocity_x", "rel", 0.02, "strict"), ("kinetic_energy", "rel", 0.05),
                ("wall_shear", "rel", 0.05)]
HOPPER_CHECKS = [("discharge_rate", "rel", 0.10), ("kinetic_energy", "rel", 0.05),
                 ("mean_velocity_z", "rel", 0.10)]


def campaign(quick, hopper_count):
    """The list of runs, in the order they are started (most informative first)."""
    runs = []
    if quick:
        cell_sets = {"particles.count": 1850, "length_x": 4.8e-3, "length_y": 4.8e-3}
        ph, hph = QUICK_CELL, QUICK_HOPPER
        targets = I_TARGETS_QUICK
    else:
        cell_sets = {}
        ph, hph = CELL_PHASES, HOPPER_PHASES
        targets = I_TARGETS

    def cell_keys(section):
        out = {}
        for k, v in cell_sets.items():
            out[k if "." in k else section + "." + k] = v
        return out

    # Shear cells: every target I at both pressures.
    for i in range(len(targets)):
        for P in (300.0, 100.0):
            I = targets[i]
            vw = wall_velocity(I, P)
            sets = cell_keys("shear_cell")
            sets.update({"shear_cell.wall_pressure": P, "shear_cell.wall_velocity": round(vw, 5)})
            runs.append(dict(name="shear_P%03d_I%.3f" % (P, I), exe="dilatant-shear-cell", kind="cell",
                             group="shear", sets=sets, phases=ph, target_I=I, Pw=P, Vw=round(vw, 5)))
    g = cell_keys("shear_cell_gravity")
    gph = ph if quick else GRAVITY_PHASES
    # From rest the flowing layer under the top wall forms within 0.02 s and the bed below
    # only creeps; from the linear profile the bed decelerates for over a second
    # (docs/reproduction.md). Both are run: the difference measures what the short
    # spin-up leaves unconverged.
    g["shear_cell_gravity.initial_velocity"] = "rest"
    runs.append(dict(name="gravity_hooke", exe="dilatant-shear-cell-gravity", kind="cell", group="other",
                     sets=dict(g), phases=gph, Pw=200.0, Vw=4.0))
    linear = dict(g)
    linear["shear_cell_gravity.initial_velocity"] = "linear"
    runs.append(dict(name="gravity_hooke_linear", exe="dilatant-shear-cell-gravity", kind="cell", group="start",
                     sets=linear, phases=gph, Pw=200.0, Vw=4.0))
    c = cell_keys("chute")
    runs.append(dict(name="chute", exe="dilatant-chute", kind="chute", group="other", sets=c,
                     phases=(QUICK_CELL if quick else CHUTE_PHASES)))
    hertz = dict(g)
    hertz["contact.model"] = "hertz"
    runs.append(dict(name="gravity_hertz", exe="dilatant-shear-cell-gravity", kind="cell", group="hertz",
                     sets=hertz, phases=gph, Pw=200.0, Vw=4.0))
    if quick:
        hs = {"particles.count": 3000, "hopper.wall_height": 0.05}
    else:
        hs = {"particles.count": hopper_count}
        if hopper_count < 53125:
            hs["hopper.wall_height"] = HOPPER_WALL_HEIGHT
    # The hopper starts last, mostly alone: it gets two threads.
    runs.append(dict(name="hopper", exe="dilatant-hopper", kind="hopper", group="hopper", sets=hs, phases=hph,
                     threads=2))
    # Start order, so that a partial campaign is already informative: the lowest I at
    # both pressures, the highest I at 300 Pa, the gravity cell, the highest I at 100 Pa,
    # the chute, the middle of the I range, the Hertz cell, the rest, the hopper last.
    first = ["shear_P300_I%.3f" % targets[0], "shear_P100_I%.3f" % targets[0], "shear_P300_I%.3f" % targets[-1],
             "gravity_hooke", "shear_P100_I%.3f" % targets[-1], "chute"]
    mid = len(targets) // 2
    prio = {}
    for k, r in enumerate(runs):
        if r["name"] in first:
            prio[r["name"]] = (0, first.index(r["name"]))
        elif r["group"] == "shear":
            prio[r["name"]] = (1 if targets.index(r["target_I"]) == mid else 3, k)
        else:
            prio[r["name"]] = ({"gravity_hertz": 2, "gravity_hooke_linear": 2, "hopper": 4}[r["name"]], k)
    runs.sort(key=lambda r: prio[r["name"]])
    return runs


# ---------------------------------------------------------------------------
# Helpers
# ---------------------------------------------------------------------------

PRINT_LOCK = threading.Lock()
T0 = time.time()
STOP = threading.Event()
GIT_COMMIT = subprocess.run(["git", "-C", REPO, "describe", "--always", "--dirty"], capture_output=True,
                            text=True).stdout.strip()


def log(msg):
    with PRINT_LOCK:
        print("[%7.1f s] %s" % (time.time() - T0, msg), flush=True)


def load_json(path, default=None):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return default


def save_json(path, obj):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)


def read_series(path):
    """series.csv -> dict of numpy columns (empty dict if unreadable)."""
    try:
        with open(path) as f:
            header = f.readline().strip().split(",")
            rows = [l.strip().split(",") for l in f if l.strip()]
    except OSError:
        return {}
    rows = [r for r in rows if len(r) == len(header)]
    if not rows:
        return {}
    a = np.array(rows, dtype=float)
    s = {h: a[:, k] for k, h in enumerate(header)}
    if "top_shear_stress" in s and "top_pressure" in s:
        with np.errstate(divide="ignore", invalid="ignore"):
            s["wall_mu"] = s["top_shear_stress"] / s["top_pressure"]
    if "top_shear_stress" in s and "bottom_shear_stress" in s:
        s["wall_shear"] = s["top_shear_stress"] + s["bottom_shear_stress"]
    return s


def stationarity(series, checks, window, t_end=None):
    """Test the last `window` seconds of the series: the halves' means must agree within
    the tolerance, or within 3 standard errors of their difference (noise).

    Returns (ok, details) with details[column] = dict(mean, drift, tol, ok)."""
    if not series:
        return False, {}
    t = series["time"]
    if t_end is None:
        t_end = t[-1]
    sel = (t > t_end - window - 1e-12) & (t <= t_end + 1e-12)
    tt = t[sel]
    if len(tt) < 4 or tt[-1] - tt[0] < 0.9 * window - 2e-3:
        return False, {}
    half = tt[0] + 0.5 * (tt[-1] - tt[0])
    details, ok = {}, True
    for check in checks:
        col, kind, tol = check[:3]
        strict = len(check) > 3 and check[3] == "strict"
        if col not in series:
            continue
        v = series[col][sel]
        v = v[np.isfinite(v)]
        if len(v) < 4:
            continue
        first, second = v[: len(v) // 2], v[len(v) // 2:]
        m1, m2, m = float(first.mean()), float(second.mean()), float(v.mean())
        # Linear trend over the window: the change it makes across the window is the
        # drift. Its noise: the standard error of the slope from the detrended
        # residuals, inflated by their integrated autocorrelation time; a change within
        # 3 standard errors is not evidence of a trend (quasi-static cells fluctuate by
        # more than the tolerance over a fraction of a strain unit).
        tv = tt[np.isfinite(series[col][sel])]
        tc = tv - tv.mean()
        slope = float(np.dot(tc, v - m) / np.dot(tc, tc))
        span = float(tv[-1] - tv[0])
        drift = abs(slope) * span
        limit = tol * abs(m) if kind == "rel" else tol
        resid = v - m - slope * tc
        dt = float(tv[1] - tv[0])
        tau = autocorr_time(resid, dt)
        inflate = max(1.0, 2 * tau / dt) if math.isfinite(tau) else float(len(v))
        se_slope = math.sqrt(float(resid.var()) * inflate / float(np.dot(tc, tc)))
        noise = 3.0 * se_slope * span
        good = drift <= (limit if strict else max(limit, noise))
        details[col] = dict(mean=m, first=m1, second=m2, drift=drift, slope=slope, limit=limit,
                            noise_limit=noise, autocorr_time=tau, std=float(v.std()), ok=bool(good))
        ok = ok and good
    del half
    return ok, details


def autocorr_time(x, dt):
    """Integrated autocorrelation time of a series [s] (window at the first zero)."""
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    n = len(x)
    if n < 8:
        return float("nan")
    x = x - x.mean()
    var = x.var()
    if var <= 0:
        return 0.0
    f = np.fft.rfft(x, 2 * n)
    ac = np.fft.irfft(f * np.conj(f))[:n] / (var * np.arange(n, 0, -1))
    tau = 0.5
    for k in range(1, n // 2):
        if ac[k] <= 0:
            break
        tau += ac[k]
    return float(tau * dt)


# ---------------------------------------------------------------------------
# One run
# ---------------------------------------------------------------------------


class RunFailed(Exception):
    pass


def fmt(v):
    if isinstance(v, float):
        return repr(v)
    return str(v)


def run_exe(cmd, logfile):
    """Run one executable invocation; returns wall seconds."""
    t = time.time()
    with open(logfile, "a") as lf:
        lf.write("$ " + " ".join(cmd) + "\n")
        lf.flush()
        p = subprocess.Popen(cmd, stdout=lf, stderr=subprocess.STDOUT)
        while True:
            try:
                rc = p.wait(timeout=0.5)
                break
            except subprocess.TimeoutExpired:
                if STOP.is_set():
                    p.send_signal(signal.SIGTERM)  # the runner checkpoints at its next frame
                    rc = p.wait()
                    break
    wall = time.time() - t
    if STOP.is_set() and rc in (0, 130, 143):
        return wall  # stopped at a frame with a checkpoint: the next invocation resumes it
    if rc != 0:
        raise RunFailed("%s exited with %d (see %s)" % (cmd[0], rc, logfile))
    return wall


def particle_count(run, rundir):
    cfg = os.path.join(rundir, "config.toml")
    try:
        with open(cfg) as f:
            for line in f:
                if line.strip().startswith("count ="):
                    return int(line.split("=")[1].split("#")[0])
    except OSError:
        pass
    return int(run["sets"].get("particles.count", 7400))


def do_run(run, args, bindir):
    name = run["name"]
    if STOP.is_set():
        return None
    rundir = os.path.join(args.out, "runs", name)
    os.makedirs(rundir, exist_ok=True)
    stpath = os.path.join(rundir, "driver.json")
    st = load_json(stpath)
    ph = run["phases"]
    checks = {"cell": CELL_CHECKS, "chute": CHUTE_CHECKS, "hopper": HOPPER_CHECKS}[run["kind"]]
    if st and st.get("phase") == "done":
        log("%s: done earlier (%.0f s wall), skipped" % (name, st.get("wall_total", 0)))
        return st
    if st is None or not os.path.exists(os.path.join(rundir, "frames.h5")):
        st = dict(name=name, phase="spinup", t=0.0, checks=[], wall_spinup=0.0, wall_record=0.0,
                  sets=run["sets"], phases=ph.as_dict(), exe=run["exe"], kind=run["kind"], group=run["group"],
                  git_commit=GIT_COMMIT)
        for k in ("target_I", "Pw", "Vw"):
            if k in run:
                st[k] = run[k]
    save_json(stpath, st)
    exe = os.path.join(bindir, run["exe"])
    logfile = os.path.join(rundir, "driver.log")
    threads = str(run.get("threads", args.threads_per_run))
    base = [exe, "--out", rundir, "--threads", threads, "--quiet"]

    # --- spin-up: chunks until the series is stationary over the window ---------
    while st["phase"] == "spinup" and not STOP.is_set():
        t_next = round(st["t"] + ph.chunk, 9)
        if not os.path.exists(os.path.join(rundir, "checkpoint.latest")):
            cmd = base + ["--overwrite", "--duration", fmt(t_next), "--frame-every", fmt(ph.chunk),
                          "--set", "run.checkpoint_every=1"]
            for k, v in run["sets"].items():
                cmd += ["--set", "%s=%s" % (k, fmt(v))]
        else:
            cmd = base + ["--resume", "--duration", fmt(t_next), "--frame-every", fmt(ph.chunk),
                          "--set", "run.checkpoint_every=1"]
        st["wall_spinup"] += run_exe(cmd, logfile)
        if STOP.is_set():
            save_json(stpath, st)
            break
        st["t"] = t_next
        series = read_series(os.path.join(rundir, "series.csv"))
        ok, det = stationarity(series, checks, ph.window)
        st["checks"].append(dict(t=t_next, ok=ok, details=det))
        enough = t_next >= ph.spin_min - 1e-9
        twice = len(st["checks"]) >= 2 and st["checks"][-2]["ok"]
        if (ok and twice and enough) or t_next >= ph.spin_max - 1e-9:
            st["phase"] = "record"
            st["t_steady"] = t_next
            st["converged"] = bool(ok)
            log("%s: %s after %.3f s simulated (%.0f s wall)%s" % (
                name, "stationary" if ok else "NOT stationary, spin-up limit reached", t_next, st["wall_spinup"],
                "" if ok else ": " + ", ".join(c for c, d in det.items() if not d["ok"])))
        save_json(stpath, st)

    # --- record: the averaging window ----------------------------------------------
    if st["phase"] == "record" and not STOP.is_set():
        t_end = round(st["t_steady"] + ph.record, 9)
        cmd = base + ["--resume", "--duration", fmt(t_end), "--frame-every", fmt(ph.frame_every),
                      "--set", "run.checkpoint_every=10"]
        st["wall_record"] += run_exe(cmd, logfile)
        if not STOP.is_set():
            series = read_series(os.path.join(rundir, "series.csv"))
            if not series or series["time"][-1] < t_end - 1e-6:
                raise RunFailed("%s: series ends before %.3f s" % (name, t_end))
            ok, det = stationarity(series, checks, ph.record, t_end)
            dt = float(series["time"][1] - series["time"][0])
            rec = series["time"] > st["t_steady"]
            acf = {}
            for col in (c[0] for c in checks):
                if col in series:
                    acf[col] = autocorr_time(series[col][rec], dt)
            n = particle_count(run, rundir)
            steps = int(round(t_end / 1e-6))
            wall = st["wall_spinup"] + st["wall_record"]
            st.update(phase="done", t_end=t_end, record_check=dict(ok=ok, details=det), autocorr_time=acf,
                      frames_recorded=ph.frames(), particles=n, steps=steps, wall_total=wall,
                      particle_steps_per_s=n * steps / wall if wall > 0 else None)
            save_json(stpath, st)
            log("%s: recorded %.3f s (%d frames), %.0f s wall in all, %.2e particle-steps/s%s" % (
                name, ph.record, ph.frames(), wall, st["particle_steps_per_s"],
                "" if ok else " (drift within the recording: " +
                ", ".join(c for c, d in det.items() if not d["ok"]) + ")"))
    save_json(stpath, st)
    return st


# ---------------------------------------------------------------------------
# Analysis
# ---------------------------------------------------------------------------


def analyze(bindir, args, files, labels, out, window, extra, timings, key):
    cmd = [os.path.join(bindir, "dilatant-analyze")] + files + [
        "--labels", ",".join(labels), "--out", out, "--window", window, "--overwrite",
        "--threads", str(args.jobs * args.threads_per_run)] + extra
    if "--bootstrap" not in extra:
        cmd += ["--bootstrap", str(args.bootstrap)]
    t = time.time()
    os.makedirs(out, exist_ok=True)
    with open(out + ".log", "w") as lf:
        lf.write("$ " + " ".join(cmd) + "\n")
        lf.flush()
        rc = subprocess.call(cmd, stdout=lf, stderr=subprocess.STDOUT)
    timings[key] = time.time() - t
    if rc != 0:
        raise RunFailed("dilatant-analyze for %s failed (%d, see %s.log)" % (key, rc, out))
    log("analysis %s: %d series, %.1f s" % (key, len(files), timings[key]))


def run_analysis(runs, states, args, bindir, timings):
    an = os.path.join(args.out, "analysis")
    os.makedirs(an, exist_ok=True)
    done = {r["name"]: r for r in runs if states.get(r["name"], {}).get("phase") == "done"}

    def files(names):
        return [os.path.join(args.out, "runs", n, "frames.h5") for n in names]

    results = {}
    shear = [n for n in done if done[n]["group"] == "shear"]
    if len(shear) >= 2:
        nrec = min(states[n]["frames_recorded"] for n in shear)
        half = nrec // 2
        analyze(bindir, args, files(shear), shear, os.path.join(an, "shear"), "-%d:" % nrec, [], timings, "shear")
        # convergence of the averaging window: the two halves separately
        analyze(bindir, args, files(shear), shear, os.path.join(an, "shear_first_half"), "-%d:-%d" % (2 * half, half),
                ["--bootstrap", "50"], timings, "shear_first_half")
        analyze(bindir, args, files(shear), shear, os.path.join(an, "shear_second_half"), "-%d:" % half,
                ["--bootstrap", "50"], timings, "shear_second_half")
        results["shear"] = os.path.join(an, "shear")
    ref = os.path.join(an, "shear", "fits.json")
    refargs = ["--reference-fits", ref] if os.path.exists(ref) else []
    other = [n for n in ("gravity_hooke", "chute") if n in done]
    if other:
        nrec = min(states[n]["frames_recorded"] for n in other)
        analyze(bindir, args, files(other), other, os.path.join(an, "other"), "-%d:" % nrec, refargs, timings, "other")
        results["other"] = os.path.join(an, "other")
    hh = [n for n in ("gravity_hooke", "gravity_hertz") if n in done]
    if "gravity_hertz" in done:
        nrec = min(states[n]["frames_recorded"] for n in hh)
        analyze(bindir, args, files(hh), hh, os.path.join(an, "hertz"), "-%d:" % nrec, refargs, timings, "hertz")
        results["hertz"] = os.path.join(an, "hertz")
    gs = [n for n in ("gravity_hooke", "gravity_hooke_linear") if n in done]
    if "gravity_hooke_linear" in done:
        nrec = min(states[n]["frames_recorded"] for n in gs)
        analyze(bindir, args, files(gs), gs, os.path.join(an, "start"), "-%d:" % nrec, refargs, timings, "start")
        results["start"] = os.path.join(an, "start")
    if "hopper" in done:
        nrec = states["hopper"]["frames_recorded"]
        analyze(bindir, args, files(["hopper"]), ["hopper"], os.path.join(an, "hopper"), "-%d:" % nrec,
                ["--layout", "hopper"] + refargs, timings, "hopper")
        results["hopper"] = os.path.join(an, "hopper")
    return results


def constants(fits_path):
    f = load_json(fits_path)
    if not f:
        return None
    out = {}
    for group, keys in (("phi_I", ("phi_c", "A")), ("mu_I", ("mu_s", "I_0", "mu_2"))):
        g = f.get(group, {})
        for k in keys:
            out[k] = dict(value=g.get(k), uncertainty=g.get(k + "_bootstrap_se"),
                          ci95=g.get(k + "_ci95"), residual_se=g.get(k + "_se"))
    out["points"] = f.get("phi_I", {}).get("points")
    return out


# ---------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------


def build(args, timings):
    t = time.time()
    bdir = args.build_dir
    if not os.path.exists(os.path.join(bdir, "CMakeCache.txt")):
        subprocess.check_call(["cmake", "-S", REPO, "-B", bdir, "-DDILATANT_BUILD_BENCH=OFF",
                               "-DDILATANT_BUILD_TESTS=OFF"], stdout=subprocess.DEVNULL)
    subprocess.check_call(["cmake", "--build", bdir, "-j", str(max(2, args.jobs)), "--target",
                           "dilatant-shear-cell", "dilatant-shear-cell-gravity", "dilatant-chute",
                           "dilatant-hopper", "dilatant-analyze"], stdout=subprocess.DEVNULL)
    timings["build"] = time.time() - t
    log("build: %.1f s (%s)" % (timings["build"], bdir))


def find_bindir(bdir):
    return os.path.join(bdir, "bin") if os.path.exists(os.path.join(bdir, "bin", "dilatant-analyze")) else None


def main():
    ap = argparse.ArgumentParser(description="dilatant reproduction campaign (reproduction/README.md)")
    ap.add_argument("--quick", action="store_true", help="tiny campaign for CI (a few minutes on 2 cores)")
    ap.add_argument("--only", action="append", default=[],
                    help="run only these runs (comma list or repeated); 'analysis' redoes only the analysis")
    ap.add_argument("--redo", action="store_true", help="discard the selected runs' earlier results first")
    ap.add_argument("--out", default=None, help="campaign directory (default reproduction/out[-quick])")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    ap.add_argument("--threads-per-run", type=int, default=1, help="threads of each run (default 1)")
    ap.add_argument("--hopper-count", type=int, default=HOPPER_COUNT, help="hopper particles (study: 53125)")
    ap.add_argument("--bootstrap", type=int, default=1000, help="bootstrap replicates of the fits")
    ap.add_argument("--build-dir", default=os.path.join(REPO, "build-repro"))
    ap.add_argument("--no-build", action="store_true", help="use the executables already in --build-dir")
    ap.add_argument("--no-analysis", action="store_true", help="simulations only")
    ap.add_argument("--doc-dir", default=None,
                    help="where figures, constants.json and the generated tables go "
                         "(default docs/ for the full campaign, OUT/docs for --quick)")
    ap.add_argument("--list", action="store_true", help="list the runs and exit")
    args = ap.parse_args()
    if args.out is None:
        args.out = os.path.join(HERE, "out-quick" if args.quick else "out")
    args.out = os.path.abspath(args.out)
    if args.doc_dir is None:
        args.doc_dir = os.path.join(args.out, "docs") if args.quick else os.path.join(REPO, "docs")
    if args.quick and args.bootstrap == 1000:
        args.bootstrap = 200
    runs = campaign(args.quick, args.hopper_count)
    if args.list:
        for r in runs:
            print("%-22s %-28s %s" % (r["name"], r["exe"], " ".join("%s=%s" % kv for kv in r["sets"].items())))
        return 0
    only = [x for o in args.only for x in o.split(",") if x]
    names = {r["name"] for r in runs}
    for o in only:
        if o not in names and o != "analysis":
            ap.error("--only %s: no such run (see --list)" % o)
    selected = [r for r in runs if not only or r["name"] in only]
    if only == ["analysis"]:
        selected = []
    os.makedirs(os.path.join(args.out, "runs"), exist_ok=True)

    def on_signal(signum, frame):
        log("signal %d: stopping runs at their next frame (resume by running the same command)" % signum)
        STOP.set()

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)

    timings = load_json(os.path.join(args.out, "timings.json"), {}) or {}
    if not args.no_build:
        build(args, timings)
    timings["git_commit"] = GIT_COMMIT
    bindir = os.path.join(args.build_dir, "scenarios")
    abin = os.path.join(args.build_dir, "analysis")

    if args.redo:
        for r in selected:
            d = os.path.join(args.out, "runs", r["name"])
            if os.path.isdir(d):
                shutil.rmtree(d)
                log("%s: earlier results removed (--redo)" % r["name"])

    t_sims = time.time()
    states, failed = {}, []
    with cf.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futs = {pool.submit(do_run, r, args, bindir): r for r in selected}
        for fu in cf.as_completed(futs):
            r = futs[fu]
            try:
                res = fu.result()
                if res is not None:
                    states[r["name"]] = res
            except Exception as e:  # noqa: BLE001 - report and go on with the others
                failed.append(r["name"])
                log("%s FAILED: %s" % (r["name"], e))
    if selected:
        timings["simulations_last_invocation"] = time.time() - t_sims
    for r in runs:
        if r["name"] not in states:
            s = load_json(os.path.join(args.out, "runs", r["name"], "driver.json"))
            if s:
                states[r["name"]] = s
    save_json(os.path.join(args.out, "timings.json"), timings)
    if STOP.is_set():
        log("stopped; finished runs are kept, rerun the same command to continue")
        return 130
    if args.no_analysis:
        return 1 if failed else 0

    results = run_analysis(runs, states, args, abin, timings)
    os.makedirs(args.doc_dir, exist_ok=True)
    figdir = os.path.join(args.doc_dir, "reproduction")
    os.makedirs(figdir, exist_ok=True)
    if "shear" not in results:
        failed.append("shear-cell fit")
    else:
        c = constants(os.path.join(results["shear"], "fits.json"))
        save_json(os.path.join(figdir, "constants.json"),
                  {k: {"value": c[k]["value"], "uncertainty": c[k]["uncertainty"]}
                   for k in ("phi_c", "A", "mu_s", "I_0", "mu_2")})
    t = time.time()
    rc = subprocess.call(["/usr/bin/python3", os.path.join(HERE, "figures.py"), "--out", args.out,
                          "--figdir", figdir])
    timings["figures"] = time.time() - t
    if rc != 0:
        failed.append("figures")
    t = time.time()
    sys.path.insert(0, HERE)
    import report  # noqa: E402

    report.write(args.out, runs, states, timings, args.doc_dir, quick=args.quick)
    timings["report"] = time.time() - t
    save_json(os.path.join(args.out, "timings.json"), timings)
    total_wall = sum(s.get("wall_total", 0) for s in states.values())
    log("done: %d runs finished (%.0f s of run wall time in all), %d failed%s" % (
        sum(1 for s in states.values() if s.get("phase") == "done"), total_wall, len(failed),
        (": " + ", ".join(failed)) if failed else ""))
    log("results: %s/analysis, figures and constants.json: %s" % (args.out, figdir))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
