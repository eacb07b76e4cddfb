#!/usr/bin/env python3
"""Convert a single-snapshot LIGGGHTS dump (columns id type radius mass x y z
vx vy vz omegax omegay omegaz) into an atom_style granular data file.

Atoms line: id type diameter density x y z.  The diameter is written as
2*radius (exact in binary floating point) so that LIGGGHTS recovers the very
same radius (0.5*diameter); the density is the exact material value (2500),
so LIGGGHTS recomputes bit-identical masses (4/3 pi r^3 rho).  Every float is
copied as the dump's own %.17g text or printed with repr(), which round-trips.
Velocities line: id vx vy vz omegax omegay omegaz.
"""
import sys

DENSITY = "2500"


def main(src, dst):
    with open(src) as f:
        lines = f.read().splitlines()
    i = lines.index("ITEM: NUMBER OF ATOMS")
    n = int(lines[i + 1])
    j = next(k for k, s in enumerate(lines) if s.startswith("ITEM: BOX BOUNDS"))
    box = [lines[j + 1 + d].split() for d in range(3)]
    k = next(k for k, s in enumerate(lines) if s.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    rows = [dict(zip(cols, s.split())) for s in lines[k + 1:k + 1 + n]]
    with open(dst, "w") as f:
        f.write(f"LIGGGHTS data file converted from {src}\n\n")
        f.write(f"{n} atoms\n1 atom types\n\n")
        for (lo, hi), ax in zip(box, "xyz"):
            f.write(f"{lo} {hi} {ax}lo {ax}hi\n")
        f.write("\nAtoms\n\n")
        for r in rows:
            diameter = repr(2.0 * float(r["radius"]))
            f.write(f"{r['id']} {r['type']} {diameter} {DENSITY} {r['x']} {r['y']} {r['z']}\n")
        f.write("\nVelocities\n\n")
        for r in rows:
            f.write(f"{r['id']} {r['vx']} {r['vy']} {r['vz']} "
                    f"{r['omegax']} {r['omegay']} {r['omegaz']}\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
