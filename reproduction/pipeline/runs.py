"""The runs of each campaign profile (quick, short, study) and their protocols.

Only what the campaign chooses lives here (target inertial numbers, phases, steady-state
tolerances, the --set keys of each run); the physics defaults (diameter, density,
timestep, particle counts) are the executables' own, read with --print-config."""

import math
import os
import subprocess
import tomllib

PROFILES = ("quick", "short", "study")

H_NOMINAL = 0.040  # bed height that turns a target I into Vw (the study: about 40 mm)


class Phases:
    """Spin-up and recording of one run [s of simulated time].

    chunk: spin-up chunk (a frame and a checkpoint at its end); window: the steady-state
    test's window; spin_min/spin_max: the spin-up's bounds; record: the recording
    (frames every frame_every); record_min/record_chunk: when set, the recording is done
    in chunks and may end after record_min once the run's profiles are stationary and the
    block-bootstrap error of its mean phi is below phi_se_target (no-gravity shear cells
    of the study); slide/slide_max: when set, a recording that has reached its length
    but drifts over it moves on by `slide` (its first frames become spin-up) until it is
    stationary or has moved by slide_max in all (simulate.slide_recording)."""

    def __init__(self, chunk, window, spin_min, spin_max, record, frame_every, record_min=None,
                 record_chunk=None, phi_se_target=None, slide=None, slide_max=None):
        self.chunk, self.window = chunk, window
        self.spin_min, self.spin_max = spin_min, spin_max
        self.record, self.frame_every = record, frame_every
        self.record_min, self.record_chunk, self.phi_se_target = record_min, record_chunk, phi_se_target
        self.slide, self.slide_max = slide, slide_max

    def frames(self, recorded=None):
        return int(round((self.record if recorded is None else recorded) / self.frame_every))

    def as_dict(self):
        return dict(vars(self))


# Steady-state tolerances per series column: (column, kind, tolerance[, "strict"])
#   rel: drift <= tol * |mean|   abs: drift <= tol
#   scale: drift <= tol * the largest |mean| of the columns sharing the prefix (profiles)
# A column ending in "_" is a prefix: every slab column (phi_slab_0, ...). The drift is
# the change across the window of a line fitted to the column; except for "strict"
# columns a drift within 3 standard errors (noise) also passes (steady.py).
CELL_CHECKS = [("height", "rel", 0.002, "strict"), ("wall_mu", "abs", 0.02), ("kinetic_energy", "rel", 0.10),
               ("mean_velocity_x", "rel", 0.05)]
CHUTE_CHECKS = [("mean_velocity_x", "rel", 0.02, "strict"), ("kinetic_energy", "rel", 0.05),
                ("wall_shear", "rel", 0.05)]
HOPPER_CHECKS = [("discharge_rate", "rel", 0.10), ("kinetic_energy", "rel", 0.05),
                 ("mean_velocity_z", "rel", 0.10)]
# The study judges steady state on the profiles too: phi of every slab within 0.005
# (the non-local branch spans about 0.04 in phi), the velocity of every slab within 5 %
# of the fastest slab (the creeping slabs' own velocity is too small for a relative test).
CELL_PROFILE_CHECKS = [("phi_slab_", "abs", 0.005), ("vx_slab_", "scale", 0.05)]
HOPPER_PROFILE_CHECKS = [("phi_slab_", "abs", 0.005), ("vz_slab_", "scale", 0.05)]

SHORT_CELL = Phases(chunk=0.05, window=0.1, spin_min=0.1, spin_max=0.4, record=0.3, frame_every=0.005)
# With gravity the bed below the flowing layer creeps and takes long to settle; the
# chute accelerates for about 0.7 s (docs/reproduction.md).
SHORT_GRAVITY = Phases(chunk=0.05, window=0.1, spin_min=0.1, spin_max=0.8, record=0.3, frame_every=0.005)
SHORT_CHUTE = SHORT_GRAVITY
SHORT_HOPPER = Phases(chunk=0.05, window=0.1, spin_min=0.1, spin_max=0.3, record=0.2, frame_every=0.01)
QUICK = Phases(chunk=0.01, window=0.01, spin_min=0.01, spin_max=0.03, record=0.02, frame_every=0.002)
# The study: 200 frames 0.1 s apart after steady state. Spin-up chunks of one frame
# interval, tested over 2 s (tens of strain units at the lowest Vw: 0.087 m/s over
# 40 mm is 2 strain units per second). The no-gravity cells may stop recording after
# 5 s once stationary with a mean-phi error below 0.0005; the creeping gravity cell
# needs strains of order 1 at I ~ 1e-4 (tens of seconds), so it may spin up for 40 s.
# A 2 s spin-up window cannot see a slow drift: the chute's plug densified by 0.011 in
# phi and its mean vx rose 4 % over its first 20 s of recording (2026-12-22). So a
# recording is judged over its whole 20 s, and one that drifts moves on 2 s at a time
# (the 2 s of frames become spin-up) for up to 20 s more.
SLIDE = dict(slide=2.0, slide_max=20.0)
STUDY_CELL = Phases(chunk=0.1, window=2.0, spin_min=1.0, spin_max=10.0, record=20.0, frame_every=0.1,
                    record_min=5.0, record_chunk=1.0, phi_se_target=0.0005, **SLIDE)
STUDY_GRAVITY = Phases(chunk=0.1, window=2.0, spin_min=2.0, spin_max=40.0, record=20.0, frame_every=0.1, **SLIDE)
STUDY_CHUTE = Phases(chunk=0.1, window=2.0, spin_min=2.0, spin_max=20.0, record=20.0, frame_every=0.1, **SLIDE)
STUDY_HOPPER = Phases(chunk=0.1, window=2.0, spin_min=1.0, spin_max=10.0, record=20.0, frame_every=0.1, **SLIDE)

# The shear cells (at 100 Pa) run a second time with diameters uniform by mass instead
# of by number (particles.size_distribution): a candidate cause of the study's smaller A.
MASS_TWIN_I = {"quick": [0.02, 0.3], "short": [0.03, 0.15], "study": [0.03, 0.15]}
I_TARGETS = {"quick": [0.02, 0.3], "short": [0.005, 0.01, 0.03, 0.08, 0.15, 0.3],
             # The measured I comes out 1.5-1.9 I* at the top (docs/reproduction.md): 0.5
             # makes sure the measured I passes 0.5.
             "study": [0.005, 0.01, 0.03, 0.08, 0.15, 0.3, 0.5]}


def executable(build, name):
    """An executable of a build directory (BUILD/scenarios/, BUILD/analysis/) or of a
    directory that holds them all."""
    flat = os.path.join(build, name)
    if os.path.exists(flat):
        return flat
    return os.path.join(build, "analysis" if name == "dilatant-analyze" else "scenarios", name)


def executable_defaults(build, exe="dilatant-shear-cell"):
    """The executable's resolved default configuration (--print-config) as a dict."""
    out = subprocess.run([executable(build, exe), "--print-config"], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError("%s --print-config failed: %s" % (exe, out.stderr.strip()))
    return tomllib.loads(out.stdout)


def wall_velocity(I, P, defaults, H=H_NOMINAL):
    """Vw giving the target I with I = gdot d sqrt(rho_s/P) and gdot ~ Vw/H, d and rho_s
    from the executable's defaults."""
    d = defaults["particles"]["mean_diameter"]
    rho = defaults["material"]["density"]
    return I / (d * math.sqrt(rho / P)) * H


def _run(name, exe, kind, group, sets, phases, checks, **extra):
    r = dict(name=name, exe=exe, kind=kind, group=group, sets=sets, phases=phases, checks=checks)
    r.update(extra)
    return r


def campaign(profile, defaults):
    """The list of runs of a profile, in the order they are started (most informative first).
    `defaults`: executable_defaults() of dilatant-shear-cell."""
    if profile not in PROFILES:
        raise ValueError("profile %r: expected one of %s" % (profile, ", ".join(PROFILES)))
    quick, study = profile == "quick", profile == "study"
    small = {"particles.count": 1850, "length_x": 4.8e-3, "length_y": 4.8e-3} if quick else {}
    cell_ph = QUICK if quick else STUDY_CELL if study else SHORT_CELL
    grav_ph = QUICK if quick else STUDY_GRAVITY if study else SHORT_GRAVITY
    chute_ph = QUICK if quick else STUDY_CHUTE if study else SHORT_CHUTE
    hop_ph = QUICK if quick else STUDY_HOPPER if study else SHORT_HOPPER
    cell_checks = CELL_CHECKS + (CELL_PROFILE_CHECKS if study else [])
    chute_checks = CHUTE_CHECKS + (CELL_PROFILE_CHECKS if study else [])
    hop_checks = HOPPER_CHECKS + (HOPPER_PROFILE_CHECKS if study else [])
    targets = I_TARGETS[profile]

    def keys(section):
        return {(k if "." in k else section + "." + k): v for k, v in small.items()}

    runs = []
    for I in targets:
        for P in (300.0, 100.0):
            vw = round(wall_velocity(I, P, defaults), 5)
            sets = keys("shear_cell")
            sets.update({"shear_cell.wall_pressure": P, "shear_cell.wall_velocity": vw})
            runs.append(_run("shear_P%03d_I%.3f" % (P, I), "dilatant-shear-cell", "cell", "shear", sets, cell_ph,
                             cell_checks, target_I=I, Pw=P, Vw=vw))
    g = keys("shear_cell_gravity")
    # From rest and from the linear profile: the difference measures what the spin-up
    # leaves unconverged (docs/reproduction.md).
    g["shear_cell_gravity.initial_velocity"] = "rest"
    runs.append(_run("gravity_hooke", "dilatant-shear-cell-gravity", "cell", "other", dict(g), grav_ph, cell_checks))
    runs.append(_run("gravity_hooke_linear", "dilatant-shear-cell-gravity", "cell", "start",
                     dict(g, **{"shear_cell_gravity.initial_velocity": "linear"}), grav_ph, cell_checks))
    runs.append(_run("chute", "dilatant-chute", "chute", "other", keys("chute"), chute_ph, chute_checks))
    runs.append(_run("gravity_hertz", "dilatant-shear-cell-gravity", "cell", "hertz",
                     dict(g, **{"contact.model": "hertz"}), grav_ph, cell_checks))
    if quick:
        hs = {"particles.count": 3000, "hopper.wall_height": 0.05}
    elif study:
        hs = {}  # the executable's defaults: 53,125 particles, 200 mm walls, filled to about 160 mm
    else:
        # short: 20000 particles into 120 mm walls (a head of > 10 outlet widths, the Beverloo regime)
        hs = {"particles.count": 20000, "hopper.wall_height": 0.12}
    runs.append(_run("hopper", "dilatant-hopper", "hopper", "hopper", hs, hop_ph, hop_checks, threads=2))
    shear = by_name(runs)
    for I in MASS_TWIN_I[profile]:
        twin = shear["shear_P100_I%.3f" % I]
        runs.append(_run("mass_P100_I%.3f" % I, twin["exe"], "cell", "mass",
                         dict(twin["sets"], **{"particles.size_distribution": "mass"}), cell_ph, cell_checks,
                         target_I=I, Pw=twin["Pw"], Vw=twin["Vw"], twin=twin["name"]))
    if study:
        # A series row every 10 ms (wall stresses averaged over it): a minute of a run is
        # 6000 rows, which keeps the stored series and checkpoints small
        # (reproduction/README.md, "Size"); the steady-state windows are 2 s.
        for r in runs:
            r["sets"]["run.series_every"] = 0.01
    return sorted(runs, key=_start_order(targets))


def _start_order(targets):
    """The lowest I at both pressures, the highest at 300 Pa, the gravity cell, the highest
    at 100 Pa, the chute, the middle of the I range, the Hertz cell, the rest, the hopper."""
    first = ["shear_P300_I%.3f" % targets[0], "shear_P100_I%.3f" % targets[0], "shear_P300_I%.3f" % targets[-1],
             "gravity_hooke", "shear_P100_I%.3f" % targets[-1], "chute"]
    mid = targets[len(targets) // 2]

    def key(r):
        if r["name"] in first:
            return (0, first.index(r["name"]), "")
        if r["group"] in ("shear", "mass"):
            return (1 if r["target_I"] == mid and r["group"] == "shear" else 3, 0, r["name"])
        return ({"gravity_hertz": 2, "gravity_hooke_linear": 2, "hopper": 4}[r["name"]], 0, r["name"])

    return key


def by_name(runs):
    return {r["name"]: r for r in runs}


def resolved_campaign(profile, build):
    """campaign() with each run's particle count and timestep, from the executable's
    defaults unless the run sets them."""
    defaults = {"dilatant-shear-cell": executable_defaults(build)}
    runs = campaign(profile, defaults["dilatant-shear-cell"])
    for r in runs:
        if r["exe"] not in defaults:
            defaults[r["exe"]] = executable_defaults(build, r["exe"])
        d = defaults[r["exe"]]
        r["particles"] = int(r["sets"].get("particles.count", d["particles"]["count"]))
        r["timestep"] = float(r["sets"].get("numerics.timestep", d["numerics"]["timestep"]))
    return runs
