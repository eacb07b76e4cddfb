"""The compact results of a run, kept in the repository (reproduction/README.md):

  results/<profile>/<run>/state.json          the driver's state (phase, times, checks)
  results/<profile>/<run>/config.toml         the run's resolved configuration
  results/<profile>/<run>/series.csv.gz       the whole time series
  results/<profile>/<run>/frame_profiles.csv.gz  the coarse-grained profiles of every recorded frame
  results/<profile>/<run>/checkpoint.tar.xz   the latest checkpoint, only while unfinished
  results/<profile>/<run>/final-checkpoint.tar.xz  the last checkpoint of a run that finished
                                              drifting (to continue it: campaign.py reopen)
  results/<profile>/<run>/done.json           written when the run has finished (Snakemake's target)

Never the frame files: they stay in the git-ignored work directory."""

import gzip
import io
import json
import os
import shutil
import tarfile


def material_density(results, name):
    """The particles' density [kg/m^3] of a stored run, from its config.toml."""
    import tomllib

    with open(os.path.join(results, name, "config.toml"), "rb") as f:
        return tomllib.load(f)["material"]["density"]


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


def gzip_copy(src, dst):
    tmp = dst + ".tmp"
    # No name or time in the gzip header: the same series gives the same bytes.
    with open(src, "rb") as fi, open(tmp, "wb") as raw, \
            gzip.GzipFile(filename="", mode="wb", compresslevel=9, fileobj=raw, mtime=0) as fo:
        shutil.copyfileobj(fi, fo)
    os.replace(tmp, dst)


def checkpoint_files(work):
    """The files a --resume needs: checkpoint.latest, its engine and state files, the
    series (cut back to the checkpoint's length on resume) and the resolved config."""
    with open(os.path.join(work, "checkpoint.latest")) as f:
        step = int(f.read().split()[0])
    names = ["checkpoint.latest", "checkpoint-%d.engine" % step, "checkpoint-%d.state" % step, "series.csv",
             "config.toml"]
    return step, [n for n in names if os.path.exists(os.path.join(work, n))]


CHECKPOINT, FINAL_CHECKPOINT = "checkpoint.tar.xz", "final-checkpoint.tar.xz"


def save_checkpoint(work, results, name=CHECKPOINT):
    """The latest checkpoint of the work directory as results/name (xz, level 6)."""
    step, names = checkpoint_files(work)
    tmp = os.path.join(results, name + ".tmp")
    with tarfile.open(tmp, "w:xz") as tar:
        for n in names:
            info = tar.gettarinfo(os.path.join(work, n), arcname=n)
            info.mtime, info.uid, info.gid, info.uname, info.gname = 0, 0, 0, "", ""
            with open(os.path.join(work, n), "rb") as f:
                tar.addfile(info, f)
    os.replace(tmp, os.path.join(results, name))
    return step


def restore_checkpoint(work, results):
    """On a fresh clone (no checkpoint in the work directory): unpack the stored one.
    Returns True when a checkpoint was restored."""
    archive = os.path.join(results, "checkpoint.tar.xz")
    if os.path.exists(os.path.join(work, "checkpoint.latest")) or not os.path.exists(archive):
        return False
    os.makedirs(work, exist_ok=True)
    with tarfile.open(archive, "r:xz") as tar:
        for m in tar.getmembers():
            if not m.isfile() or "/" in m.name or m.name.startswith("."):
                raise RuntimeError("%s: unexpected member %r" % (archive, m.name))
        tar.extractall(work)
    return True


def drop_checkpoint(results):
    path = os.path.join(results, "checkpoint.tar.xz")
    if os.path.exists(path):
        os.remove(path)


def append_frame_profiles(results, rows_by_frame):
    """Appends [(time, header, rows)] of per-frame profiles.csv to frame_profiles.csv.gz
    (a leading frame_time column; a gzip member per call, read back as one stream)."""
    if not rows_by_frame:
        return
    path = os.path.join(results, "frame_profiles.csv.gz")
    stored = None
    if os.path.exists(path):
        with gzip.open(path, "rt") as f:
            stored = f.readline().strip().split(",")[1:]
    buf = io.StringIO()
    for k, (t, header, rows) in enumerate(rows_by_frame):
        if stored is None:
            stored = header.split(",")
            buf.write("frame_time," + header + "\n")
        names = header.split(",")
        if names != stored:
            # A run continued by a build whose analysis writes other columns: its rows
            # in the file's columns (a column new to it is left out, a missing one empty).
            where = {h: q for q, h in enumerate(names)}
            rows = [",".join(v[where[h]] if h in where else "" for h in stored)
                    for v in (r.split(",") for r in rows)]
        for r in rows:
            buf.write("%.9g,%s\n" % (t, r))
    with gzip.open(path, "at", compresslevel=9) as f:
        f.write(buf.getvalue())


def read_frame_profiles(path):
    """frame_profiles.csv.gz -> (header list, list of row lists)."""
    with gzip.open(path, "rt") as f:
        header = f.readline().strip().split(",")
        rows = [l.rstrip("\n").split(",") for l in f if l.strip()]
    return header, rows


def recorded_frame_times(path):
    if not os.path.exists(path):
        return set()
    _, rows = read_frame_profiles(path)
    return {round(float(r[0]), 9) for r in rows}
