#!/usr/bin/env python3
"""Height and void ratio of a settled packing in the 50 mm cylinder, from a
torshear particle CSV (final_state.csv). Definitions (the same as the shared
LIGGGHTS benchmark's analysis, so the two codes can be compared):
  H_surf  mean over 2.5 mm x 2.5 mm columns (centres inside R - 1.25 mm) of
          the highest particle top z + r of the spheres centred in the column
  e_surf  pi R^2 H_surf / V_s - 1
  e_core  void ratio of the slab 0.2 H_surf < z < 0.8 H_surf over the whole
          cross-section (exact sphere-slab volumes, wall layer included)
Usage: analyze_packing.py final_state.csv [R]   (standard library only)"""
import csv
import math
import sys


def slab(r, zc, z1, z2):
    a, b = max(z1, zc - r) - zc, min(z2, zc + r) - zc
    return 0.0 if b <= a else math.pi * (r * r * (b - a) - (b ** 3 - a ** 3) / 3)


def main():
    path = sys.argv[1]
    radius = float(sys.argv[2]) if len(sys.argv) > 2 else 0.025
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    head = rows[0]
    ix, iy, iz, ir = (head.index(c) for c in ("x", "y", "z", "radius"))
    beads = [(float(r[ir]), float(r[ix]), float(r[iy]), float(r[iz]))
             for r in rows[1:]]
    vs = sum(4.0 / 3.0 * math.pi * r ** 3 for r, _, _, _ in beads)
    area = math.pi * radius ** 2
    cell = 0.0025
    tops = {}
    for r, x, y, z in beads:
        k = (math.floor(x / cell), math.floor(y / cell))
        tops[k] = max(tops.get(k, 0.0), z + r)
    cols = [h for (i, j), h in tops.items()
            if math.hypot((i + 0.5) * cell, (j + 0.5) * cell) < radius - 0.5 * cell]
    h_surf = sum(cols) / len(cols)
    z1, z2 = 0.2 * h_surf, 0.8 * h_surf
    phi = sum(slab(r, z, z1, z2) for r, _, _, z in beads) / (area * (z2 - z1))
    e_surf = area * h_surf / vs - 1.0
    print("particles N = %d, solid volume %.6e m3" % (len(beads), vs))
    print("mean top surface H_surf = %.2f mm, highest top %.2f mm" %
          (1e3 * h_surf, 1e3 * max(z + r for r, _, _, z in beads)))
    print("void ratio e_surf = %.4f, core slab e_core = %.4f" %
          (e_surf, 1.0 / phi - 1.0))
    print("PACKING: N %d H_surf_mm %.2f e_surf %.4f e_core %.4f" %
          (len(beads), 1e3 * h_surf, e_surf, 1.0 / phi - 1.0))


if __name__ == "__main__":
    main()
