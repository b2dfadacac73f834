#!/usr/bin/env python3
"""Converts a LAMMPS/LIGGGHTS 'atom_style granular' data file (Atoms:
id type diameter density x y z ...; Velocities: id vx vy vz wx wy wz) to the
torshear particle CSV (x,y,z,vx,vy,vz,wx,wy,wz,radius,material), rows
ordered by atom id. Usage: lammps_data_to_csv.py IN.data OUT.csv MATERIAL
"""
import sys


def main():
    src, dst, material = sys.argv[1], sys.argv[2], sys.argv[3]
    atoms, vel, section = {}, {}, None
    with open(src) as f:
        for line in f:
            t = line.split("#")[0].strip()
            if not t:
                continue
            if t in ("Atoms", "Velocities") or t.startswith("Atoms"):
                section = "Atoms" if t.startswith("Atoms") else "Velocities"
                continue
            if t[0].isalpha():
                section = None
                continue
            p = t.split()
            if section == "Atoms":
                atoms[int(p[0])] = (float(p[4]), float(p[5]), float(p[6]),
                                    0.5 * float(p[2]))
            elif section == "Velocities":
                vel[int(p[0])] = tuple(float(v) for v in p[1:7])
    with open(dst, "w") as out:
        out.write("# converted from %s\n" % src.split("/")[-1])
        out.write("x,y,z,vx,vy,vz,wx,wy,wz,radius,material\n")
        for i in sorted(atoms):
            x, y, z, r = atoms[i]
            v = vel.get(i, (0.0,) * 6)
            out.write(",".join(repr(c) for c in (x, y, z) + v + (r,)) +
                      "," + material + "\n")
    print("%d particles -> %s" % (len(atoms), dst))


if __name__ == "__main__":
    main()
