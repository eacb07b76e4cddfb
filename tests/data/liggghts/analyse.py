#!/usr/bin/env python3
"""Contact statistics of the LIGGGHTS golden dumps (needs numpy).

usage: analyse.py DUMP [TRACE]
  DUMP   one snapshot with id radius x y z (e.g. initial.dump)
  TRACE  optional per-step dump (id x y z every step) of the reference run

Touching pair: |x_i - x_j| < r_i + r_j, minimum image in x and y.
Wall contact: z < r (bottom plane z = 0) or Lz - z < r (top plane).
With TRACE, the script replays LIGGGHTS's neighbour-list decisions (rebuild
when any particle moved more than skin/2 since the last build) and counts
"stale re-touches": a pair touches again after separating while no rebuild
happened in between, so LIGGGHTS 3.8 reuses the shear it kept (a rebuild keeps
only the history of pairs that touched at the previous force evaluation).
"""
import sys
import numpy as np

SKIN = 1e-4


def read_snapshots(path):
    with open(path) as f:
        lines = f.read().splitlines()
    k = 0
    while k < len(lines):
        step = int(lines[k + 1])
        n = int(lines[k + 3])
        box = np.array([[float(v) for v in lines[k + 5 + d].split()[:2]] for d in range(3)])
        cols = lines[k + 8].split()[2:]
        data = np.array([[float(v) for v in s.split()] for s in lines[k + 9:k + 9 + n]])
        yield step, box, dict(zip(cols, data.T))
        k += 9 + n


def pair_distances(pos, box, iu):
    L = box[:, 1] - box[:, 0]
    d = pos[:, None, :] - pos[None, :, :]
    for a in (0, 1):
        d[..., a] -= L[a] * np.round(d[..., a] / L[a])
    return np.sqrt((d ** 2).sum(-1))[iu]


def main():
    step, box, c = next(read_snapshots(sys.argv[1]))
    pos = np.stack([c["x"], c["y"], c["z"]], 1)
    r = c["radius"]
    n = len(r)
    iu = np.triu_indices(n, 1)
    radsum = (r[:, None] + r[None, :])[iu]
    overlap = radsum - pair_distances(pos, box, iu)
    touching = overlap > 0
    bottom = int((pos[:, 2] < r).sum())
    top = int((box[2, 1] - pos[:, 2] < r).sum())
    print(f"{sys.argv[1]} (step {step}): {n} particles, {int(touching.sum())} touching pairs, "
          f"{bottom} bottom-wall contacts, {top} top-wall contacts")
    print(f"  pair overlap max {overlap.max():.3e} m, mean {overlap[touching].mean():.3e} m; "
          f"bottom-wall overlap max {(r - pos[:, 2]).max():.3e} m")
    print(f"  bed top {(pos[:, 2] + r).max():.4e} m; vx mean {c['vx'].mean():.6f} m/s, "
          f"std {c['vx'].std():.3e} m/s")
    if len(sys.argv) < 3:
        return
    hold = None
    touch_prev = None
    history = np.zeros(len(radsum), bool)
    rebuilds, events, pairs_hit = [], 0, set()
    for s, b, cc in read_snapshots(sys.argv[2]):
        p = np.stack([cc["x"], cc["y"], cc["z"]], 1)
        if hold is None:
            build = True
        else:
            disp = p - hold
            for a in (0, 1):
                L = b[a, 1] - b[a, 0]
                disp[:, a] -= L * np.round(disp[:, a] / L)
            build = (disp ** 2).sum(1).max() > 0.25 * SKIN * SKIN
        touch = pair_distances(p, b, iu) < radsum
        if build:
            if hold is not None:
                rebuilds.append(s)
                history &= touch_prev
            hold = p.copy()
        if touch_prev is not None:
            stale = touch & ~touch_prev & history
            events += int(stale.sum())
            pairs_hit.update(np.flatnonzero(stale).tolist())
            history |= touch          # step 0 (setup) does not advance the shear
        touch_prev = touch
    print(f"  reconstructed neighbour rebuilds during the run at steps: {rebuilds}")
    print(f"  stale re-touches (pair touches again before a rebuild cleared its kept shear): "
          f"{events} events, {len(pairs_hit)} distinct pairs")
    print(f"  step {s}: {int(touch.sum())} touching pairs")


if __name__ == "__main__":
    main()
