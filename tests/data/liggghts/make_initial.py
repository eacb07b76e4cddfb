#!/usr/bin/env python3
"""Write a loose lattice of spheres (LIGGGHTS atom_style granular data file).

6 x 6 x 9 sites, 1.0 mm apart, small random x-y jitter, diameters uniform in
0.64..0.96 mm, density 2500 kg/m^3, all type 1, at rest.  Python's Mersenne
Twister with a fixed seed makes the file reproducible.
"""
import random
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "lattice.data"
rng = random.Random(20240611)
L, H, a = 0.006, 0.012, 0.001
rows = []
for k in range(9):
    for j in range(6):
        for i in range(6):
            x = (i + 0.5) * a + rng.uniform(-1.5e-5, 1.5e-5)
            y = (j + 0.5) * a + rng.uniform(-1.5e-5, 1.5e-5)
            z = 0.0006 + k * a
            d = rng.uniform(0.00064, 0.00096)
            rows.append((x, y, z, d))
with open(out, "w") as f:
    f.write("LIGGGHTS data file: loose lattice for the agreement case\n\n")
    f.write(f"{len(rows)} atoms\n1 atom types\n\n")
    f.write(f"0 {L:.17g} xlo xhi\n0 {L:.17g} ylo yhi\n0 {H:.17g} zlo zhi\n\n")
    f.write("Atoms\n\n")
    for n, (x, y, z, d) in enumerate(rows, 1):
        f.write(f"{n} 1 {d:.17g} 2500 {x:.17g} {y:.17g} {z:.17g}\n")
