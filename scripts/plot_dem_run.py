#!/usr/bin/env python3
"""Plots a `torshear dem` output directory: energy budget against time
(energies.png) and a side view of the final packing with the void ratio
profile (final_state.png). Usage: plot_dem_run.py OUTPUT_DIR"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header = rows[0]
    return {h: [r[k] for r in rows[1:]] for k, h in enumerate(header)}


def main():
    out = sys.argv[1]
    e = read(os.path.join(out, "energies.csv"))
    t = [float(v) for v in e["time"]]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key, label in [("kinetic_translational", "kinetic (translation)"),
                       ("kinetic_rotational", "kinetic (rotation)"),
                       ("elastic", "elastic (contacts)"),
                       ("gravitational", "gravitational potential"),
                       ("dissipated", "dissipated (cumulative)"),
                       ("total", "total")]:
        ax.plot(t, [float(v) for v in e[key]], label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("energy [J]")
    ax.set_title("Energy budget of the DEM run")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "energies.png"), dpi=130)

    s = read(os.path.join(out, "final_state.csv"))
    x = [float(v) for v in s["x"]]
    z = [float(v) for v in s["z"]]
    r = [float(v) for v in s["radius"]]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 5),
                                 gridspec_kw={"width_ratios": [1.3, 1]})
    sel = [k for k in range(len(x)) if abs(float(s["y"][k])) < 0.005]
    for k in sel:
        a1.add_patch(plt.Circle((1e3 * x[k], 1e3 * z[k]), 1e3 * r[k],
                                fill=False, lw=0.6))
    a1.set_xlim(-27, 27)
    a1.set_ylim(0, 1e3 * max(z) + 5)
    a1.set_aspect("equal")
    a1.set_xlabel("x [mm]")
    a1.set_ylabel("z [mm]")
    a1.set_title("Final packing, slice |y| < 5 mm")
    # solid fraction in horizontal layers of the cylinder R = 25 mm
    h = 0.005
    top = max(z)
    zs, nf = [], []
    for k in range(int(top / h)):
        lo, hi = k * h, (k + 1) * h
        vol = 0.0
        for zi, ri in zip(z, r):
            d_lo, d_hi = max(lo, zi - ri), min(hi, zi + ri)
            if d_hi > d_lo:  # volume of the sphere slice between d_lo, d_hi
                f = lambda u: math.pi * (ri * ri * (u - zi) - (u - zi) ** 3 / 3)
                vol += f(d_hi) - f(d_lo)
        zs.append(1e3 * (lo + hi) / 2)
        nf.append(vol / (math.pi * 0.025 ** 2 * h))
    e_void = [1.0 / v - 1.0 if v > 0 else float("nan") for v in nf]
    a2.plot(e_void, zs, "o-")
    a2.set_xlabel("void ratio e [-] (5 mm layers)")
    a2.set_ylabel("z [mm]")
    a2.set_xlim(0.4, 1.5)
    a2.grid(alpha=0.3)
    a2.set_title("Void ratio profile")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "final_state.png"), dpi=130)
    print("plots written to %s/energies.png and final_state.png" % out)


if __name__ == "__main__":
    main()
