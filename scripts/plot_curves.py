#!/usr/bin/env python3
"""Plots the tables written by `torshear curves`: for every test, G/G0 and
damping against shear strain (log axis), lab points by frequency and the
fitted model curves. Writes curves_<test>.png and .svg in the same folder.
Usage: plot_curves.py OUTPUT_DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODEL_STYLE = {"darendeli": ("Darendeli (2001) fit", "-"),
               "menq": ("Menq (2003) fit", "--"),
               "hardin_drnevich": ("Hardin-Drnevich (1972) fit", ":")}
MARKERS = "osD^v<>px*"


def rows(path):
    with open(path) as f:
        data = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    head = data[0]
    return [dict(zip(head, r)) for r in data[1:]]


def main():
    out = sys.argv[1]
    points = rows(os.path.join(out, "lab_points.csv"))
    models = rows(os.path.join(out, "model_curves.csv"))
    tests = sorted({p["test"] for p in points})
    for test in tests:
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.6))
        freqs = []
        for p in points:
            if p["test"] == test and p["frequency_Hz"] not in freqs:
                freqs.append(p["frequency_Hz"])
        for k, f in enumerate(freqs):
            sel = [p for p in points if p["test"] == test and p["frequency_Hz"] == f]
            g = [float(p["gamma_percent"]) for p in sel]
            lab = "%s, %s Hz" % (test, f) if f != "RC" else "%s (RC)" % test
            a1.plot(g, [float(p["G_over_G0"]) for p in sel], MARKERS[k % 10],
                    mfc="none", label=lab)
            a2.plot(g, [float(p["damping_percent"]) for p in sel],
                    MARKERS[k % 10], mfc="none", label=lab)
        for m, (label, style) in MODEL_STYLE.items():
            sel = [r for r in models if r["test"] == test and r["model"] == m]
            if not sel:
                continue
            g = [float(r["gamma_percent"]) for r in sel]
            a1.plot(g, [float(r["G_over_G0"]) for r in sel], "k" + style,
                    label=label)
            a2.plot(g, [float(r["damping_percent"]) for r in sel], "k" + style,
                    label=label)
        for a in (a1, a2):
            a.set_xscale("log")
            a.set_xlabel("shear strain amplitude $\\gamma$ [%]")
            a.grid(alpha=0.3, which="both")
            a.set_xlim(1e-5, 1e-1)
        a1.set_ylabel("$G/G_0$ [-]")
        a1.set_ylim(0, 1.1)
        a2.set_ylabel("damping ratio $D$ [%]")
        dmax = max(float(p["damping_percent"]) for p in points
                   if p["test"] == test)
        a2.set_ylim(0, 1.3 * dmax)
        a1.set_title("Modulus degradation, %s" % test)
        a2.set_title("Damping, %s" % test)
        a1.legend(fontsize=7, loc="lower left")
        a2.legend(fontsize=7, loc="upper left")
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(out, "curves_%s.%s" % (test, ext)),
                        dpi=130)
        plt.close(fig)
    extra_figures(out)
    print("plots written to %s/curves_<test>.png and .svg" % out)


def extra_figures(out):
    """Loops, profiles along the height and cumulative torque, listed in
    extra_figures.csv by `torshear curves`."""
    path = os.path.join(out, "extra_figures.csv")
    if not os.path.exists(path):
        return
    extras = rows(path)
    for kind in ("loops", "height", "torque"):
        files = [os.path.join(out, e["file"]) for e in extras
                 if e["kind"] == kind]  # paths relative to OUTPUT_DIR
        if not files:
            continue
        if kind == "height":
            fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 4.6), sharey=True)
        else:
            fig, a1 = plt.subplots(figsize=(6, 4.6))
        for f in files:
            d = rows(f)
            name = os.path.splitext(os.path.basename(f))[0]
            if kind == "loops":
                a1.plot([100 * float(r["gamma"]) for r in d],
                        [1e-3 * float(r["tau"]) for r in d], lw=0.8, label=name)
            elif kind == "height":
                z = [float(r["z"]) for r in d]
                h = max(z)
                a1.plot([float(r["twist"]) for r in d], [v / h for v in z],
                        "o-", label=name)
                a2.plot([100 * float(r["gamma"]) for r in d],
                        [v / h for v in z], "o-", label=name)
            else:
                r_ = [float(r["r"]) for r in d]
                t = [float(r["torque"]) for r in d]
                a1.plot([v / max(r_) for v in r_], [v / t[-1] for v in t],
                        "o-", label=name)
        if kind == "loops":
            a1.set_xlabel("shear strain $\\gamma$ [%]")
            a1.set_ylabel("shear stress $\\tau$ [kPa]")
            a1.set_title("Hysteresis loops")
        elif kind == "height":
            a1.set_xlabel("twist $\\theta$ [rad]")
            a1.set_ylabel("height $z/H$ [-]")
            a2.set_xlabel("shear strain $\\gamma$ at $r = 0.8R$ [%]")
            a1.set_title("Twist along the height")
            a2.set_title("Shear strain along the height")
            a2.grid(alpha=0.3)
            a2.legend(fontsize=7)
        else:
            a1.axvline(0.8, color="0.6", ls="--", lw=0.8)
            a1.set_xlabel("radius $r/R$ [-]")
            a1.set_ylabel("cumulative torque $T(r)/T(R)$ [-]")
            a1.set_title("Cumulative torque against radius")
        a1.grid(alpha=0.3)
        a1.legend(fontsize=7)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(out, "%s.%s" % (
                {"loops": "loops", "height": "height_profiles",
                 "torque": "cumulative_torque"}[kind], ext)), dpi=130)
        plt.close(fig)


if __name__ == "__main__":
    main()
