#!/usr/bin/env python3
"""Convert the first snapshot of a LIGGGHTS/LAMMPS `dump custom` file (columns by
name: id type x y z, radius or diameter, mass, optional vx vy vz omegax omegay omegaz)
into an atom_style granular data file, written to OUTPUT or to stdout.

    python3 dump2data.py DUMP [OUTPUT] [--density RHO]

The C++ converter `dilatant-to-liggghts` (docs/scenarios.md) does the same and also
reads frames.h5; this script is kept for tests/data/liggghts/generate.sh.

Ids and types are copied as they are (LIGGGHTS needs ids >= 1: a dump numbered from 0
is shifted by one), the header declares the largest type. Atoms line: id type diameter
density x y z, with diameter = 2*radius (exact in binary floating point) and per
particle the density whose LIGGGHTS mass 4/3 pi r^3 rho is the dump's mass bit for bit
(--density only for dumps without a mass column). Every float is copied as the dump's
own text or printed with repr(), which round-trips. Velocities line: id vx vy vz
omegax omegay omegaz (0 for absent columns).
"""
import argparse
import math
import sys

PI = 3.14159265358979323846  # MY_PI of LAMMPS


def lammps_mass(radius, density):
    return 4.0 * PI / 3.0 * radius * radius * radius * density  # atom_vec_sphere's order


def density_for_mass(radius, mass):
    quotient = mass / (4.0 * PI / 3.0 * radius * radius * radius)
    candidate = quotient
    for _ in range(4):
        candidate = math.nextafter(candidate, -math.inf)
    for _ in range(9):
        if lammps_mass(radius, candidate) == mass:
            return candidate
        candidate = math.nextafter(candidate, math.inf)
    return quotient


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dump")
    parser.add_argument("output", nargs="?", help="data file to write (default: stdout)")
    parser.add_argument("--density", type=float, help="kg/m^3, for dumps without a mass column")
    args = parser.parse_args()
    with open(args.dump) as f:
        lines = f.read().splitlines()
    try:
        i = lines.index("ITEM: NUMBER OF ATOMS")
        n = int(lines[i + 1])
        j = next(k for k, s in enumerate(lines) if s.startswith("ITEM: BOX BOUNDS"))
        k = next(k for k, s in enumerate(lines) if s.startswith("ITEM: ATOMS"))
    except (ValueError, StopIteration):
        sys.exit(f"dump2data.py: {args.dump}: not a dump custom file (needs NUMBER OF ATOMS, BOX BOUNDS, ATOMS)")
    box = [lines[j + 1 + d].split()[:2] for d in range(3)]
    cols = lines[k].split()[2:]
    for need in ("id", "type", "x", "y", "z"):
        if need not in cols:
            sys.exit(f"dump2data.py: {args.dump}: ITEM: ATOMS has no '{need}' column")
    if "radius" not in cols and "diameter" not in cols:
        sys.exit(f"dump2data.py: {args.dump}: ITEM: ATOMS has neither 'radius' nor 'diameter'")
    if "mass" not in cols and args.density is None:
        sys.exit(f"dump2data.py: {args.dump}: no 'mass' column; give --density")
    rows = [dict(zip(cols, s.split())) for s in lines[k + 1:k + 1 + n]]
    shift = max(0, 1 - min(int(r["id"]) for r in rows)) if rows else 0
    types = max([int(r["type"]) for r in rows] + [1])
    out = open(args.output, "w") if args.output else sys.stdout
    out.write(f"LIGGGHTS data file converted from {args.dump}\n\n{n} atoms\n{types} atom types\n\n")
    for (lo, hi), ax in zip(box, "xyz"):
        out.write(f"{lo} {hi} {ax}lo {ax}hi\n")
    out.write("\nAtoms\n\n")
    for r in rows:
        radius = float(r["radius"]) if "radius" in r else 0.5 * float(r["diameter"])
        density = args.density if "mass" not in r else density_for_mass(radius, float(r["mass"]))
        out.write(f"{int(r['id']) + shift} {r['type']} {repr(2.0 * radius)} {repr(density)} "
                  f"{r['x']} {r['y']} {r['z']}\n")
    out.write("\nVelocities\n\n")
    for r in rows:
        v = " ".join(r.get(c, "0") for c in ("vx", "vy", "vz", "omegax", "omegay", "omegaz"))
        out.write(f"{int(r['id']) + shift} {v}\n")
    if args.output:
        out.close()


if __name__ == "__main__":
    main()
