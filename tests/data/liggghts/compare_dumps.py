#!/usr/bin/env python3
"""Largest position difference between two dumps of the same particles (by id,
minimum image in x and y, Lx = Ly = 6 mm), in m and in mean diameters (0.8 mm).

usage: compare_dumps.py A.dump B.dump
"""
import math
import sys

L, D = 0.006, 0.8e-3


def positions(path):
    with open(path) as f:
        lines = f.read().splitlines()
    k = next(i for i, s in enumerate(lines) if s.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    out = {}
    for s in lines[k + 1:]:
        r = dict(zip(cols, s.split()))
        out[int(r["id"])] = [float(r[c]) for c in "xyz"]
    return out


a, b = positions(sys.argv[1]), positions(sys.argv[2])
worst, who = 0.0, None
for i, p in a.items():
    d = [p[c] - b[i][c] for c in range(3)]
    for c in (0, 1):
        d[c] -= L * round(d[c] / L)
    e = math.sqrt(sum(x * x for x in d))
    if e > worst:
        worst, who = e, i
print(f"max |dx| = {worst:.3e} m = {worst / D:.3e} d (id {who})")
