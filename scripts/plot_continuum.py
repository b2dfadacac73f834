#!/usr/bin/env python3
"""Plots a `torshear continuum` output directory: degradation and damping
the lab way vs the local law (continuum_curves.png), the loops (loops.png),
shear strain along the height at each amplitude (height_profiles.png) and
the cumulative torque against radius (cumulative_torque.png).
Usage: plot_continuum.py OUTPUT_DIR"""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        data = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return [dict(zip(data[0], r)) for r in data[1:]]


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=130)
    fig.savefig(os.path.join(out, name + ".svg"))
    plt.close(fig)


def main():
    out = sys.argv[1]
    loops = rows(os.path.join(out, "loops.csv"))
    summary = rows(os.path.join(out, "summary.csv")) if os.path.exists(
        os.path.join(out, "summary.csv")) else []
    if summary:
        g_lab = [100 * float(r["gamma_lab"]) for r in summary]
        g_loc = [100 * float(r["gamma_local"]) for r in summary]
        g0 = float(summary[0]["G_local_Pa"])
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.3))
        a1.semilogx(g_lab, [float(r["G_lab_Pa"]) / g0 for r in summary], "o-",
                    label="lab way ($\\gamma=\\theta r/H$, $\\tau=rT/J$, r = 0.8R)")
        a1.semilogx(g_loc, [float(r["G_local_Pa"]) / g0 for r in summary], "s--",
                    label="local law at 0.8R, mid-height")
        a2.semilogx(g_lab, [100 * float(r["D_lab"]) for r in summary], "o-",
                    label="lab way")
        a2.semilogx(g_loc, [100 * float(r["D_local"]) for r in summary], "s--",
                    label="local law (Masing)")
        a1.set_ylabel("$G/G_0$ [-] ($G_0$ local at the first amplitude)")
        a2.set_ylabel("damping ratio $D$ [%]")
        for a in (a1, a2):
            a.set_xlabel("shear strain amplitude $\\gamma$ [%]")
            a.grid(alpha=0.3, which="both")
            a.legend(fontsize=7)
        a1.set_title("Continuum reference: modulus")
        a2.set_title("Continuum reference: damping")
        save(fig, out, "continuum_curves")
    fig, a = plt.subplots(figsize=(6, 4.6))
    for amp in sorted({r["amplitude"] for r in loops}, key=int):
        sel = [r for r in loops if r["amplitude"] == amp]
        a.plot([100 * float(r["gamma"]) for r in sel],
               [1e-3 * float(r["tau"]) for r in sel], lw=0.8,
               label="amplitude %s" % amp)
    a.set_xlabel("shear strain $\\gamma$ at 0.8R [%]")
    a.set_ylabel("shear stress $\\tau = rT/J$ [kPa]")
    a.set_title("Torque-twist loops, the lab way")
    a.grid(alpha=0.3)
    a.legend(fontsize=7)
    save(fig, out, "loops")
    fig, a = plt.subplots(figsize=(5.5, 4.6))
    for f in sorted(glob.glob(os.path.join(out, "height_profile_*.csv")),
                    key=lambda s: int(s.split("_")[-1].split(".")[0])):
        d = rows(f)
        z = [float(r["z"]) for r in d]
        g = [float(r["gamma"]) for r in d]
        mean = sum(g) / len(g)
        a.plot([v / mean for v in g], [v / max(z) for v in z],
               label="amplitude " + f.split("_")[-1].split(".")[0])
    a.set_xlabel("$\\gamma(z)$ / mean over the height at 0.8R [-]")
    a.set_ylabel("$z/H$ [-]")
    a.set_title("Shear strain along the height")
    a.grid(alpha=0.3)
    a.legend(fontsize=7)
    save(fig, out, "height_profiles")
    fig, a = plt.subplots(figsize=(5.5, 4.6))
    for f in sorted(glob.glob(os.path.join(out, "radial_profile_*_z1.csv"))):
        d = rows(f)
        r = [float(v["r"]) for v in d]
        t = [float(v["torque"]) for v in d]
        a.plot([v / r[-1] for v in r], [v / t[-1] for v in t],
               label="amplitude " + f.split("_")[-2])
    a.axvline(0.8, color="0.6", ls="--", lw=0.8)
    a.set_xlabel("$r/R$ [-]")
    a.set_ylabel("$T(r)/T(R)$ [-]")
    a.set_title("Cumulative torque against radius")
    a.grid(alpha=0.3)
    a.legend(fontsize=7)
    save(fig, out, "cumulative_torque")
    print("plots written to %s" % out)


if __name__ == "__main__":
    main()
