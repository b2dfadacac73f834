"""Figures of a 'torshear run' output folder: curves.png (G/G0 and D of the
DEM against the lab curve), loops.png (the stress-strain loops of every
amplitude, normalised), profiles.png (twist and strain along the height at
the peak of each amplitude), cumulative_torque.png (T(r)/T(R) at mid-height).
Usage: plot_run.py OUTPUT_DIR
"""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = [r for r in f if not r.startswith("#")]
    return list(csv.DictReader(rows))


def col(rows, key):
    return [float(r[key]) for r in rows]


def main():
    out = sys.argv[1]
    res = read(os.path.join(out, "results.csv"))
    lab = read(os.path.join(out, "lab_curve.csv"))
    ok = [r for r in res if r["G"] not in ("nan", "-nan")]
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    if ok:
        g0 = float(ok[0]["G"])
        ax[0].semilogx(col(ok, "gamma"), [float(r["G"]) / g0 for r in ok],
                       "o-", label="DEM (torshear)")
        ax[1].semilogx(col(ok, "gamma"), col(ok, "D"), "o-", label="DEM (torshear)")
    if lab:
        ax[0].semilogx(col(lab, "gamma"), col(lab, "G_over_G0"), "s--",
                       label="lab")
        ax[1].semilogx(col(lab, "gamma"), col(lab, "D"), "s--", label="lab")
    ax[0].set_xlabel("shear strain amplitude [%]")
    ax[0].set_ylabel("G/G0 [-]")
    ax[1].set_xlabel("shear strain amplitude [%]")
    ax[1].set_ylabel("damping ratio D [%]")
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
        a.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "curves.png"), dpi=120)

    series = read(os.path.join(out, "series.csv"))
    fig, ax = plt.subplots(figsize=(6, 5))
    segs = sorted({int(r["segment"]) for r in series})
    for k in segs:
        rows = [r for r in series if int(r["segment"]) == k]
        g = col(rows, "gamma")
        t = col(rows, "tau")
        ga, ta = max(abs(x) for x in g) or 1.0, max(abs(x) for x in t) or 1.0
        amp = res[k]["amplitude"] if k < len(res) else "?"
        ax.plot([x / ga for x in g], [x / ta for x in t], lw=0.8,
                label="%s %%" % amp)
    ax.set_xlabel("gamma / gamma_max [-]")
    ax.set_ylabel("tau / tau_max [-]")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "loops.png"), dpi=120)

    profiles = sorted(glob.glob(os.path.join(out, "profile_*.csv")))
    if profiles:
        fig, ax = plt.subplots(1, 2, figsize=(10, 5))
        for p in profiles:
            k = int(os.path.basename(p)[8:-4])
            rows = read(p)
            z = [1e3 * v for v in col(rows, "z")]
            tw = col(rows, "twist")
            top = max(abs(v) for v in tw) or 1.0
            amp = res[k]["amplitude"] if k < len(res) else "?"
            line = ax[0].plot([v / top for v in tw], z, "o-",
                              label="%s %%" % amp)[0]
            gam = [float(r["gamma"]) for r in rows]
            gmax = max(abs(v) for v in gam if v == v) or 1.0
            ax[1].plot([v / gmax for v in gam], z, "o-", color=line.get_color(),
                       label="%s %%" % amp)
            # the continuum reference (dashed), scaled as the DEM's
            cont = os.path.join(out, "continuum_profile_%d.csv" % k)
            if os.path.exists(cont):
                crow = read(cont)
                cz = [1e3 * v for v in col(crow, "z")]
                ctw = col(crow, "twist")
                ctop = max(abs(v) for v in ctw) or 1.0
                ax[0].plot([v / ctop for v in ctw], cz, "--",
                           color=line.get_color(), lw=0.8)
                ax[1].plot([v / gmax for v in col(crow, "gamma")], cz, "--",
                           color=line.get_color(), lw=0.8)
        ax[0].set_xlabel("twist / max twist [-] (dashed: continuum)")
        ax[1].set_xlabel("gamma(z) / DEM max [-] (dashed: continuum)")
        for a in ax:
            a.set_ylabel("z [mm]")
            a.grid(True, alpha=0.3)
            a.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "profiles.png"), dpi=120)

    torques = sorted(glob.glob(os.path.join(out, "cumulative_torque_*.csv")))
    if torques:
        fig, ax = plt.subplots(figsize=(6, 4))
        for p in torques:
            k = int(os.path.basename(p)[18:-4])
            rows = read(p)
            r = col(rows, "r")
            tr = col(rows, "T")
            amp = res[k]["amplitude"] if k < len(res) else "?"
            if tr[-1] != 0.0:
                ax.plot([v / r[-1] for v in r], [v / tr[-1] for v in tr],
                        "o-", label="%s %%" % amp)
        ax.axvline(0.8, color="k", lw=0.5)
        ax.set_xlabel("r / R [-]")
        ax.set_ylabel("T(r) / T(R) [-]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "cumulative_torque.png"), dpi=120)


if __name__ == "__main__":
    main()
