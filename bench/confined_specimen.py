#!/usr/bin/env python3
"""Prepares the confined-specimen benchmark from a built specimen
(the final state CSV of 'torshear specimen', phase 3): orders the spheres
as body (cap, glued band and the membrane rings sealed to it), base (fixed
soil and membrane), tethered membrane, free soil; writes the torshear CSV
(ids = row order), the LIGGGHTS data file (atom_style granular, types
1 glass, 2 cap, 3 membrane) and the id ranges of the groups as shell
variables. The membership is taken from the geometry as the driver does
(band above 0.9 H, base below 0.1 H, membrane reach = largest soil radius).

Usage: confined_specimen.py FINAL_STATE.csv CAP_DENSITY OUT_DIR
"""
import math
import os
import sys


def main():
    src, cap_density, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    density = {"glass": 2500.0, "cap": cap_density, "membrane": 1000.0}
    types = {"glass": 1, "cap": 2, "membrane": 3}
    rows = []
    with open(src) as f:
        header = None
        for line in f:
            if line.startswith("#"):
                continue
            p = line.strip().split(",")
            if header is None:
                header = p
                continue
            rows.append(dict(zip(header, p)))
    cap_bottom = min(float(r["z"]) - float(r["radius"]) for r in rows
                     if r["material"] == "cap")
    reach = max(float(r["radius"]) for r in rows if r["material"] == "glass")
    band, base_top = 0.9 * cap_bottom, 0.1 * cap_bottom

    def group(r):
        z, m = float(r["z"]), r["material"]
        if m == "cap" or (m == "glass" and z > band) or \
                (m == "membrane" and z > band - reach):
            return 0
        if (m == "glass" and z < base_top) or \
                (m == "membrane" and z < base_top + reach):
            return 1
        return 2 if m == "membrane" else 3

    rows.sort(key=group)
    counts = [sum(1 for r in rows if group(r) == g) for g in range(4)]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "confined_g1.csv"), "w") as c:
        c.write("# confined G1 specimen; SI units\n"
                "x,y,z,vx,vy,vz,wx,wy,wz,radius,material\n")
        for r in rows:
            c.write(",".join(r[k] for k in header) + "\n")
    lo = [min(float(r[a]) for r in rows) - 0.01 for a in "xyz"]
    hi = [max(float(r[a]) for r in rows) + 0.01 for a in "xyz"]
    lo[2] = -0.005
    with open(os.path.join(out, "confined_g1.data"), "w") as d:
        d.write("confined G1 specimen from torshear\n\n%d atoms\n3 atom types\n\n"
                % len(rows))
        for a, b, n in zip(lo, hi, "xyz"):
            d.write("%.6f %.6f %slo %shi\n" % (a, b, n, n))
        d.write("\nAtoms\n\n")
        for k, r in enumerate(rows):
            d.write("%d %d %.17g %.17g %s %s %s\n" % (
                k + 1, types[r["material"]], 2 * float(r["radius"]),
                density[r["material"]], r["x"], r["y"], r["z"]))
        d.write("\nVelocities\n\n")
        for k, r in enumerate(rows):
            d.write("%d %s %s %s %s %s %s\n" % (
                k + 1, r["vx"], r["vy"], r["vz"], r["wx"], r["wy"], r["wz"]))
    first = [0, counts[0], counts[0] + counts[1],
             counts[0] + counts[1] + counts[2]]
    with open(os.path.join(out, "confined_groups.env"), "w") as e:
        e.write("N_TOTAL=%d\n" % len(rows))
        for name, g in (("BODY", 0), ("BASE", 1), ("MEMBRANE", 2), ("FREE", 3)):
            e.write("%s_MIN=%d\n%s_MAX=%d\n" % (name, first[g], name,
                                                 first[g] + counts[g] - 1))
    print("body %d, base %d, tethered membrane %d, free soil %d" % tuple(counts))


if __name__ == "__main__":
    main()
