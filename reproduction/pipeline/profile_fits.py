"""phi(I) and mu(I) fits from the stored per-frame profiles, with block-bootstrap
uncertainties and the measured correlation times (reproduction/README.md, "Uncertainties").

Each run's recorded frames are resampled in blocks of at least ten integrated
correlation times of the run's mean phi, I and mu (over the positions): a replicate
draws, run by run, circular blocks at random starts until it has as many frames as the
run, averages the fields over the drawn frames, derives phi, I and mu per position and
refits. No error is given when a run holds fewer than two blocks. The spread of the replicates is
the error; frames closer than the correlation time are never treated as independent.

The time average: phi, the stress components (P, |tau| from the averaged symmetric
stress), the local diameter and, for the layered cells, the velocity gradient
components dvx_dz and dvz_dx (|gdot| = |dvx_dz + dvz_dx|, simple shear) are averaged
over frames and the derived quantities computed from the averages, as dilatant-analyze
does; the hopper's probes also strain in extension, which frame_profiles.csv does not
hold, so there |gdot| is the frame average of each frame's |gdot|."""

import math
import os

import numpy as np

from . import steady, store

FIELDS = ("phi", "d", "P", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy", "sigma_xz", "sigma_yz", "dvx_dz",
          "dvz_dx", "gdot")


def load_run(results, name, fields=FIELDS):
    """frame_profiles.csv.gz -> (frame times, fields[frame, position, field]): the frames
    after the run's t_steady (a recording that drifted moved its start on, and its
    earlier frames count as spin-up, simulate.slide_recording). A field the file does
    not hold (d_volume, written by later builds) is NaN."""
    header, rows = store.read_frame_profiles(os.path.join(results, name, "frame_profiles.csv.gz"))
    col = {h: k for k, h in enumerate(header)}
    t_steady = (store.load_json(os.path.join(results, name, "state.json")) or {}).get("t_steady", -math.inf)
    rows = [r for r in rows if float(r[0]) > t_steady + 1e-9]
    times = sorted({float(r[0]) for r in rows})
    positions = sorted({int(r[col["position"]]) for r in rows})
    t_index, p_index = {t: k for k, t in enumerate(times)}, {p: k for k, p in enumerate(positions)}
    a = np.full((len(times), len(positions), len(fields)), np.nan)
    where = [col.get(f) for f in fields]
    for r in rows:
        k, p = t_index[float(r[0])], p_index[int(r[col["position"]])]
        a[k, p] = [float(r[q]) if q is not None and r[q] not in ("", "nan") else np.nan for q in where]
    return np.array(times), a


def derive(mean, density, layered):
    """phi, I, mu per position from frame-averaged fields (mean[position, field])."""
    f = {name: mean[:, k] for k, name in enumerate(FIELDS)}
    s = np.stack([f["sigma_xx"], f["sigma_yy"], f["sigma_zz"]])
    P = s.sum(axis=0) / 3
    dev = s - P
    tau = np.sqrt(0.5 * (dev ** 2).sum(axis=0) + f["sigma_xy"] ** 2 + f["sigma_xz"] ** 2 + f["sigma_yz"] ** 2)
    gdot = np.abs(f["dvx_dz"] + f["dvz_dx"]) if layered else f["gdot"]
    with np.errstate(divide="ignore", invalid="ignore"):
        I = gdot * f["d"] / np.sqrt(P / density)
        mu = tau / P
    return f["phi"], I, mu


def fit_phi(I, phi):
    """phi = phi_c - A I, least squares."""
    ok = np.isfinite(I) & np.isfinite(phi)
    if ok.sum() < 3:
        return None
    slope, intercept = np.polyfit(I[ok], phi[ok], 1)
    return dict(phi_c=float(intercept), A=float(-slope))


def fit_mu(I, mu):
    """mu = mu_s + (mu_2 - mu_s) / (1 + I_0 / I): linear in (mu_s, mu_2) at fixed I_0,
    I_0 by a log grid refined twice around the best value."""
    ok = np.isfinite(I) & np.isfinite(mu) & (I > 0)
    if ok.sum() < 4:
        return None
    I, mu = I[ok], mu[ok]
    best = None
    grid = np.logspace(-4, 1, 101)
    for _ in range(3):
        for I0 in grid:
            w = 1 / (1 + I0 / I)
            X = np.stack([1 - w, w], axis=1)
            coef, *_ = np.linalg.lstsq(X, mu, rcond=None)
            sse = float(((X @ coef - mu) ** 2).sum())
            if best is None or sse < best[0]:
                best = (sse, I0, coef)
        step = grid[1] / grid[0]
        grid = np.logspace(math.log10(best[1] / step), math.log10(best[1] * step), 41)
    return dict(mu_s=float(best[2][0]), mu_2=float(best[2][1]), I_0=float(best[1]))


def fit_points(I, phi, mu):
    """phi(I) and mu(I) fitted to the same points: one dict (a fit that fails is left out)."""
    out = {}
    for part in (fit_phi(I, phi), fit_mu(I, mu)):
        out.update(part or {})
    return out


def pooled_fit(means, density, layered):
    I, phi, mu = [], [], []
    for m in means:
        p, i, u = derive(m, density, layered)
        phi.append(p), I.append(i), mu.append(u)
    return fit_points(np.concatenate(I), np.concatenate(phi), np.concatenate(mu))


def block_fits(names, results, density, layered, replicates=500, seed=1):
    """The fits of the pooled runs and their block-bootstrap errors; per run the
    correlation times (in s) and the block length."""
    rng = np.random.default_rng(seed)
    data, info = [], {}
    for n in names:
        t, a = load_run(results, n)
        b = run_blocks(t, a, density, layered)
        info[n] = dict(frames=len(t), frame_interval=b["frame_interval"], autocorr_time=b["autocorr_time"],
                       block_frames=b["block_frames"], blocks=b["blocks"], enough_blocks=b["blocks"] >= 8)
        data.append((a, b["block_frames"], b["blocks"]))
    point = pooled_fit([np.nanmean(a, axis=0) for a, _, _ in data], density, layered)
    reps = []
    for _ in range(replicates):
        reps.append(pooled_fit([np.nanmean(resample(rng, a, block), axis=0) for a, block, _ in data], density,
                               layered))
    # With fewer than two blocks in a run the replicates cannot see its slow fluctuations.
    determinable = all(nb >= 2 for _, _, nb in data)
    fits = {}
    for k, v in point.items():
        vals = np.array([r[k] for r in reps if k in r and np.isfinite(r[k])])
        ok = determinable and len(vals) > 1
        fits[k] = dict(value=v, block_bootstrap_se=float(vals.std(ddof=1)) if ok else None,
                       ci95=[float(np.quantile(vals, 0.025)), float(np.quantile(vals, 0.975))] if ok else None)
    return dict(runs=info, fits=fits, replicates=replicates, seed=seed,
                note="circular blocks of >= 10 integrated correlation times of each run's mean phi, I and mu; "
                     "enough_blocks false: fewer than 8 blocks, the error is a rough guide only; "
                     "no error (null) when a run has fewer than 2 blocks")


def run_blocks(t, a, density, layered):
    """The blocks a run's frames are resampled in: the frame interval, the integrated
    correlation times of the run's mean phi, I and mu, the block length (frames, at least
    ten correlation times) and how many whole blocks the recording holds."""
    dt = float(np.median(np.diff(t))) if len(t) > 1 else float("nan")
    phi_t, I_t, mu_t = derive_per_frame(a, density, layered)
    taus = {"phi": steady.autocorr_time(phi_t, dt), "mu": steady.autocorr_time(mu_t, dt),
            "I": steady.autocorr_time(I_t, dt)}
    finite = [v for v in taus.values() if math.isfinite(v)]
    block = steady.block_length(max(finite), dt) if finite else max(1, len(t))
    return dict(frame_interval=dt, autocorr_time=taus, block_frames=block, blocks=max(1, len(t) // block))


def resample(rng, a, block):
    """One bootstrap draw of the frames a[frame, ...] in circular blocks: ceil(n / block)
    random starts, each block wrapping round the end, cut to n frames, so that every
    frame is equally likely to be drawn."""
    n = len(a)
    starts = rng.integers(0, n, size=-(-n // block))
    return a[((starts[:, None] + np.arange(block)[None, :]) % n).ravel()[:n]]


def derive_per_frame(a, density, layered):
    """Per frame the mean over positions of phi, I and mu (the series whose correlation
    times set the blocks)."""
    phi, I, mu = [], [], []
    for frame in a:
        p, i, u = derive(frame, density, layered)
        phi.append(np.nanmean(p)), I.append(np.nanmean(i)), mu.append(np.nanmean(u))
    return np.array(phi), np.array(I), np.array(mu)


def _frames_of(a, part):
    """All frames, or the first or second half (the convergence of the average)."""
    half = len(a) // 2
    return a if part is None else a[len(a) - 2 * half:len(a) - half] if part == "first" else a[len(a) - half:]


def stored_analysis(names, results, density, layered, reference_mu_s=None, part=None):
    """profiles.csv rows and a fits.json like dilatant-analyze's, from the stored per-frame
    profiles: for groups whose frames are not all at hand (runs continued on other
    machines). Per position, the errors are the scatter of block means (blocks as in
    block_fits) over the square root of their number."""
    columns = ["series", "source", "position", "x", "y", "z", "frames"]
    quantities = ["phi", "P", "sigma_zz", "sigma_xz", "gdot", "mu", "I"]
    for q in quantities:
        columns += [q, q + "_se"]
    columns.append("below_mu_s")
    rows, means = [], []
    for n in names:
        header, raw = store.read_frame_profiles(os.path.join(results, n, "frame_profiles.csv.gz"))
        col = {h: k for k, h in enumerate(header)}
        xyz = {}
        for r in raw:
            xyz[int(r[col["position"]])] = (r[col["x"]], r[col["y"]], r[col["z"]])
        t, a = load_run(results, n)
        a = _frames_of(a, part)
        dt = float(np.median(np.diff(t))) if len(t) > 1 else float("nan")
        tau = max([v for v in (steady.autocorr_time(x, dt) for x in derive_per_frame(a, density, layered))
                   if math.isfinite(v)] or [float("nan")])
        block = steady.block_length(tau, dt) or len(a)
        nb = max(1, len(a) // block)
        blocks = [np.nanmean(a[len(a) - (b + 1) * block:len(a) - b * block], axis=0) for b in range(nb)]
        mean = np.nanmean(a, axis=0)
        means.append(mean)
        values = _quantities(mean, density, layered)
        spread = [_quantities(m, density, layered) for m in blocks]
        for p in range(mean.shape[0]):
            r = [n, "stored", str(p)] + list(xyz.get(p, ("", "", ""))) + [str(len(a))]
            for q in quantities:
                se = float(np.std([s[q][p] for s in spread], ddof=1) / math.sqrt(nb)) if nb > 1 else float("nan")
                r += ["%.17g" % values[q][p], "%.17g" % se]
            mu_s = reference_mu_s
            r.append("1" if mu_s is not None and values["mu"][p] < mu_s else "0")
            rows.append(r)
    fit = pooled_fit(means, density, layered)
    fits = {"source": "stored per-frame profiles (reproduction/pipeline/profile_fits.py)",
            # The status field of dilatant-analyze's fits.json, which figures.py reads; the
            # block-bootstrap errors of these fits are in block_fits' output.
            "phi_I": {"model": "phi = phi_c - A*I", "status": "ok" if "phi_c" in fit else "failed",
                      "points": len(rows)},
            "mu_I": {"model": "mu = mu_s + (mu_2 - mu_s)/(I_0/I + 1)", "status": "ok" if "mu_s" in fit else "failed",
                     "points": len(rows)}}
    for k in ("phi_c", "A"):
        fits["phi_I"][k] = fit.get(k)
    for k in ("mu_s", "mu_2", "I_0"):
        fits["mu_I"][k] = fit.get(k)
    return columns, rows, fits


def _quantities(mean, density, layered):
    f = {name: mean[:, k] for k, name in enumerate(FIELDS)}
    phi, I, mu = derive(mean, density, layered)
    s = np.stack([f["sigma_xx"], f["sigma_yy"], f["sigma_zz"]])
    gdot = np.abs(f["dvx_dz"] + f["dvz_dx"]) if layered else f["gdot"]
    return dict(phi=phi, P=s.sum(axis=0) / 3, sigma_zz=f["sigma_zz"], sigma_xz=f["sigma_xz"], gdot=gdot, mu=mu, I=I)
