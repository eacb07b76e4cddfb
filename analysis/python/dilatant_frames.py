"""Read dilatant's HDF5 outputs into numpy arrays (docs/frame-format.md, docs/analysis.md).

    import sys; sys.path.insert(0, "PREFIX/share/dilatant/python")
    import dilatant_frames as df
    frames = df.read_frames("run/frames.h5")          # particles stacked over frames
    frames["position"].shape                          # (frames, N, 3), rows sorted by id
    frames["contacts"][k]["contact_force"]            # frame k's pair contacts (M_k x 3)
    profiles = df.read_profiles("out/profiles.h5")    # {series: {column: array, ...}}

Needs h5py and numpy (Debian: python3-h5py, python3-numpy).
"""
import h5py
import numpy as np

__all__ = ["PARTICLE_FIELDS", "CONTACT_FIELDS", "read_metadata", "frame_steps", "read_frames", "read_profiles"]

# Per-particle datasets of a frame group, and the per-contact ones (pair and wall).
PARTICLE_FIELDS = ("id", "position", "velocity", "angular_velocity", "radius", "mass", "group")
CONTACT_FIELDS = ("contact_ids", "contact_force", "contact_branch", "wall_contact_id", "wall_contact_wall",
                  "wall_contact_force", "wall_contact_point")


def _attrs(obj):
    """HDF5 attributes as plain Python values (numbers, str, lists)."""
    out = {}
    for key, value in obj.attrs.items():
        if isinstance(value, bytes):
            value = value.decode()
        elif isinstance(value, np.ndarray):
            value = value.tolist()
        elif isinstance(value, np.generic):
            value = value.item()
        out[key] = value
    return out


def read_metadata(path):
    """The root attributes, with the /domain attributes under "domain"."""
    with h5py.File(path, "r", locking=False) as f:
        meta = _attrs(f)
        meta["domain"] = _attrs(f["domain"])
        return meta


def _complete(frames):
    """Names of the complete frame groups (a group gets its time attribute last), by step."""
    names = [name for name in frames if "time" in frames[name].attrs]
    return sorted(names, key=lambda name: int(frames[name].attrs["step"]))


def frame_steps(path):
    """Steps of the complete frames, increasing."""
    with h5py.File(path, "r", locking=False) as f:
        return [int(f["frames"][name].attrs["step"]) for name in _complete(f["frames"])]


def read_frames(path, fields=PARTICLE_FIELDS, contacts=True, steps=None):
    """Stacked frames: "step" and "time" (F,), each particle field (F, N, ...) with the
    rows of every frame sorted by particle id, and, with contacts=True, "contacts": a
    list of F dicts of the contact datasets (their row counts differ between frames).
    steps: only these steps. Raises ValueError when the frames hold different particles.
    """
    with h5py.File(path, "r", locking=False) as f:
        frames = f["frames"]
        names = _complete(frames)
        if steps is not None:
            wanted = set(int(s) for s in steps)
            names = [name for name in names if int(frames[name].attrs["step"]) in wanted]
            missing = wanted - set(int(frames[name].attrs["step"]) for name in names)
            if missing:
                raise ValueError(f"{path}: no complete frame at step(s) {sorted(missing)}")
        out = {"step": np.array([int(frames[n].attrs["step"]) for n in names], dtype=np.int64),
               "time": np.array([float(frames[n].attrs["time"]) for n in names])}
        columns = {field: [] for field in fields}
        out_contacts = []
        first_ids = None
        for name in names:
            group = frames[name]
            ids = group["id"][...]
            order = np.argsort(ids, kind="stable")
            if first_ids is None:
                first_ids = ids[order]
            elif ids.shape != first_ids.shape or not np.array_equal(ids[order], first_ids):
                raise ValueError(f"{path}: frame {name} holds other particles than frame {names[0]}; "
                                 f"read it alone (steps=[...])")
            for field in fields:
                if field not in group:
                    raise ValueError(f"{path}: /frames/{name} has no dataset '{field}' "
                                     f"(particle fields: {', '.join(PARTICLE_FIELDS)})")
                columns[field].append(group[field][...][order])
            if contacts:
                out_contacts.append({field: group[field][...] for field in CONTACT_FIELDS})
        for field in fields:
            out[field] = np.stack(columns[field]) if columns[field] else np.empty((0,))
        if contacts:
            out["contacts"] = out_contacts
        return out


def read_profiles(path):
    """profiles.h5 as {series label: {column: 1-D array, ...}}; each series' attributes
    (source, scenario, layout, cutoff, frames, first_step, last_step) under "attrs"."""
    with h5py.File(path, "r", locking=False) as f:
        out = {}
        for name in sorted(f["profiles"]):
            group = f["profiles"][name]
            attrs = _attrs(group)
            series = {column: group[column][...] for column in group}
            series["attrs"] = attrs
            out[attrs.get("series", name)] = series
        return out
