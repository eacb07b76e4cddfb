#!/usr/bin/python3
"""frames.xmf against frames.h5: every dataset the sidecar names exists with the
declared shape and number type, each frame has its particle grid (one Polyvertex
cell per particle) and its line grid (one line per pair contact). Where ParaView is installed (pvpython and xvfb-run), its default Xdmf3
reader loads the file headless and must see those points and cells at every time.

    xdmf_test.py RUN_DIR      (RUN_DIR holds frames.h5 and frames.xmf)
Exit 77 (ctest: skipped) without h5py.
"""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import h5py
except ImportError as error:
    print(f"skipped: {error}")
    sys.exit(77)

run_dir = os.path.abspath(sys.argv[1])
xmf = os.path.join(run_dir, "frames.xmf")
root = ET.parse(xmf).getroot()
NUMBER_KINDS = {("Float", "8"): "f8", ("Int", "8"): "i8", ("UChar", "1"): "u1"}

h5 = h5py.File(os.path.join(run_dir, "frames.h5"), "r", locking=False)
temporal = root.find("Domain/Grid")
assert temporal.get("CollectionType") == "Temporal", temporal.attrib
expected = []  # (time, points, cells) per frame, as ParaView should see them
checked = 0
for frame in temporal.findall("Grid"):
    grids = {g.get("Name"): g for g in frame.findall("Grid")}
    particles = grids["particles"]
    for item in frame.iter("DataItem"):
        file_name, path = item.text.split(":", 1)
        assert file_name == "frames.h5", item.text
        assert path in h5, f"{xmf}: {path} is not in frames.h5"
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        dataset = h5[path]
        assert dataset.shape == dims, f"{path}: shape {dataset.shape}, the sidecar says {dims}"
        kind = NUMBER_KINDS[(item.get("NumberType"), item.get("Precision"))]
        assert dataset.dtype.str.lstrip("<>|=") == kind, f"{path}: {dataset.dtype} is not {kind}"
        checked += 1
    group = h5[particles.find("Geometry/DataItem").text.split(":", 1)[1].rsplit("/", 1)[0]]
    n, m = group["id"].shape[0], group["contact_ids"].shape[0]
    topology = particles.find("Topology")
    assert topology.get("TopologyType") == "Polyvertex" and int(topology.get("NumberOfElements")) == n
    attributes = {a.get("Name") for a in particles.findall("Attribute")}
    assert {"radius", "velocity", "angular_velocity", "mass", "id", "group"} <= attributes, attributes
    lines = grids["contacts"].find("Topology")
    assert lines.get("TopologyType") == "Polyline" and lines.get("NodesPerElement") == "2"
    assert int(lines.get("NumberOfElements")) == m
    rows = group["contact_rows"][...]
    assert m == 0 or (rows.min() >= 0 and rows.max() < n), "a contact line indexes no particle"
    assert {a.get("Name") for a in grids["contacts"].findall("Attribute")} == {"normal_force", "force"}
    # ParaView counts the geometry once per grid: the contacts' grid repeats the particles.
    expected.append((float(frame.find("Time").get("Value")), 2 * n, n + m))
assert len(expected) >= 2, f"{xmf}: {len(expected)} frames; the test run should store several"
print(f"{xmf}: {len(expected)} frames, {checked} datasets as declared")

pvpython, xvfb = shutil.which("pvpython"), shutil.which("xvfb-run")
if not (pvpython and xvfb):
    print("ParaView check skipped: no pvpython or xvfb-run (Debian: paraview, xvfb)")
    sys.exit(0)
script = f"""
from paraview.simple import OpenDataFile
reader = OpenDataFile({xmf!r})
assert reader.GetXMLName().startswith("Xdmf3"), reader.GetXMLName()
for time, points, cells in {expected!r}:
    reader.UpdatePipeline(time)
    info = reader.GetDataInformation()
    got = (info.GetNumberOfPoints(), info.GetNumberOfCells())
    assert got == (points, cells), (time, got, (points, cells))
print("paraview: points and cells as expected at", len({expected!r}), "times")
"""
result = subprocess.run([xvfb, "-a", pvpython, "-c", script], capture_output=True, text=True, timeout=300)
print(result.stdout.strip())
if result.returncode != 0 or "as expected" not in result.stdout:
    sys.exit(f"ParaView could not load {xmf}:\n{result.stdout}\n{result.stderr[-3000:]}")
