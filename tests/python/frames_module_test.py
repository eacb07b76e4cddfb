#!/usr/bin/python3
"""dilatant_frames (the installed Python reader) on a real run and its analysis:
frames stacked with rows sorted by id, contacts per frame, profiles as a dict of
arrays whose steps are integers in the file. Exit 77 (ctest: skipped) without h5py.

    frames_module_test.py MODULE_DIR RUN_DIR ANALYSIS_DIR
"""
import os
import sys

try:
    import h5py
    import numpy as np
except ImportError as error:
    print(f"skipped: {error}")
    sys.exit(77)

module_dir, run_dir, analysis_dir = sys.argv[1:4]
sys.path.insert(0, module_dir)
import dilatant_frames as df  # noqa: E402

frames_path = os.path.join(run_dir, "frames.h5")
meta = df.read_metadata(frames_path)
assert meta["scenario"] == "shear_cell" and meta["format_version"] == 1, meta
assert len(meta["domain"]["lo"]) == 3

steps = df.frame_steps(frames_path)
frames = df.read_frames(frames_path)
f, n = len(steps), frames["id"].shape[1]
assert f >= 2 and frames["step"].tolist() == steps and frames["step"].dtype == np.int64, frames["step"]
assert frames["position"].shape == (f, n, 3) and frames["radius"].shape == (f, n)
assert frames["angular_velocity"].shape == (f, n, 3) and frames["mass"].shape == (f, n)
assert (np.diff(frames["id"], axis=1) > 0).all(), "rows are not sorted by id"
assert (frames["id"] == frames["id"][0]).all()
assert np.all(np.diff(frames["time"]) > 0)

# The stacked rows are the file's rows, reordered by id: compare one frame exactly.
with h5py.File(frames_path, "r", locking=False) as h5:
    group = h5["frames/%010d" % steps[-1]]
    order = np.argsort(group["id"][...])
    assert np.array_equal(frames["position"][-1], group["position"][...][order])
    assert np.array_equal(frames["contacts"][-1]["contact_force"], group["contact_force"][...])
assert len(frames["contacts"]) == f and frames["contacts"][-1]["contact_ids"].shape[1] == 2

only = df.read_frames(frames_path, fields=("position",), contacts=False, steps=[steps[-1]])
assert set(only) == {"step", "time", "position"} and only["position"].shape == (1, n, 3)
try:
    df.read_frames(frames_path, steps=[steps[-1] + 1])
    sys.exit("a missing step was not reported")
except ValueError as error:
    assert "no complete frame" in str(error), error

profiles = df.read_profiles(os.path.join(analysis_dir, "profiles.h5"))
assert len(profiles) == 1, profiles.keys()
(label, series), = profiles.items()
for column in ("z", "phi", "mu", "I", "phi_se"):
    assert series[column].ndim == 1 and series[column].shape == series["z"].shape, column
attrs = series["attrs"]
for key in ("first_step", "last_step", "frames"):
    assert isinstance(attrs[key], int), (key, type(attrs[key]))  # integers in profiles.h5, not floats
assert attrs["first_step"] <= attrs["last_step"] == steps[-1], attrs
with h5py.File(os.path.join(analysis_dir, "profiles.h5"), "r") as h5:
    assert h5["profiles/000"].attrs["first_step"].dtype.kind == "i"
print(f"dilatant_frames: {f} frames of {n} particles, profiles of '{label}' ({series['z'].size} positions)")
