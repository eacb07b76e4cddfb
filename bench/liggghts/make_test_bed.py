#!/usr/bin/env python3
"""Small test input for sheared_bed.in: a loose lattice bed between two
particle walls (atom_style granular data file, stdlib only).

8 x 8 x 28 free particles (type 1) on a 0.97 mm lattice, d uniform in
0.64..0.96 mm, random velocities up to 0.1 m/s per component (so contacts
form); a 10 x 10 layer of 0.8 mm wall particles (type 2) below and above.
Lx = Ly = 7.76 mm, z from 0 to 29.0 mm.  1992 particles, density 2500.
usage: make_test_bed.py [OUT]   (default test_bed.data)
"""
import random
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "test_bed.data"
rng = random.Random(12345)
a, nxy, nz = 0.00097, 8, 28
L = nxy * a
dw, nw = 0.0008, 10
z_bottom = 0.0004
z_first = z_bottom + a
z_top = z_first + nz * a
H = z_top + 0.00047
atoms, vels = [], []


def add(typ, d, x, y, z, v=(0.0, 0.0, 0.0)):
    atoms.append((typ, d, x, y, z))
    vels.append(v)


for z in (z_bottom, z_top):
    for j in range(nw):
        for i in range(nw):
            add(2, dw, (i + 0.5) * L / nw, (j + 0.5) * L / nw, z)
for k in range(nz):
    for j in range(nxy):
        for i in range(nxy):
            v = tuple(rng.uniform(-0.1, 0.1) for _ in range(3))
            add(1, rng.uniform(0.00064, 0.00096), (i + 0.5) * a, (j + 0.5) * a, z_first + k * a, v)
with open(out, "w") as f:
    f.write("sheared_bed.in test bed: loose lattice between particle walls\n\n")
    f.write(f"{len(atoms)} atoms\n2 atom types\n\n")
    f.write(f"0 {L!r} xlo xhi\n0 {L!r} ylo yhi\n0 {H!r} zlo zhi\n\nAtoms\n\n")
    for n, (t, d, x, y, z) in enumerate(atoms, 1):
        f.write(f"{n} {t} {d!r} 2500 {x!r} {y!r} {z!r}\n")
    f.write("\nVelocities\n\n")
    for n, v in enumerate(vels, 1):
        f.write(f"{n} {v[0]!r} {v[1]!r} {v[2]!r} 0 0 0\n")
