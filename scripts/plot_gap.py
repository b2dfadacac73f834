"""Figures of a 'torshear gap' output folder: gap_curves.png (G and D of the
lab tests, the full baseline and the model with the attributed effects),
responses.png (each candidate's change of the screening model at the ends
of its range), confusion.png (twin experiments).
Usage: plot_gap.py OUTPUT_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = [r for r in f if not r.startswith("#")]
    return list(csv.DictReader(rows))


def curves(out):
    rows = read(os.path.join(out, "curves.csv"))
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    labels = []
    for r in rows:
        if r["label"] not in labels:
            labels.append(r["label"])
    for lab in labels:
        rr = [r for r in rows if r["label"] == lab]
        kind = rr[0]["kind"]
        g = [float(r["gamma_percent"]) for r in rr]
        G = [1e-6 * float(r["G"]) for r in rr]
        D = [float(r["D"]) for r in rr]
        if kind == "lab_fit":
            style = dict(marker="o", color="k", ls="none", label=lab + " (fit)")
        elif kind == "lab_heldout":
            style = dict(marker=".", color="0.6", ls="none", ms=4)
        else:
            style = dict(marker="s", ls="-", label=lab)
        ax[0].plot(g, G, **style)
        ax[1].plot(g, D, **style)
    ax[0].plot([], [], marker=".", color="0.6", ls="none", label="held-out lab tests")
    for a, y in zip(ax, ["G [MPa]", "D [%]"]):
        a.set_xscale("log")
        a.set_xlabel("shear strain amplitude [%]")
        a.set_ylabel(y)
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "gap_curves.png"), dpi=130)


def responses(out):
    rows = [r for r in read(os.path.join(out, "responses.csv"))
            if r["model"] == "screening"]
    effects = []
    for r in rows:
        if r["effect"] not in effects:
            effects.append(r["effect"])
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for e in effects:
        rr = [r for r in rows if r["effect"] == e]
        values = sorted({float(r["value"]) for r in rr})
        # the baseline is the value whose curve equals most others' origin:
        # take the lowest and highest values and show the highest relative
        # to the lowest
        lo, hi = values[0], values[-1]
        a = [r for r in rr if float(r["value"]) == lo]
        b = [r for r in rr if float(r["value"]) == hi]
        g = [float(r["gamma_percent"]) for r in a]
        ax[0].plot(g, [float(q["G"]) / float(p["G"]) for p, q in zip(a, b)],
                   marker="o", label=f"{e}: {hi:g} vs {lo:g}")
        ax[1].plot(g, [float(q["D"]) - float(p["D"]) for p, q in zip(a, b)],
                   marker="o")
    ax[0].set_ylabel("G(high) / G(low) [-]")
    ax[1].set_ylabel("D(high) - D(low) [percentage points]")
    for a in ax:
        a.set_xscale("log")
        a.set_xlabel("shear strain amplitude [%]")
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.suptitle("screening model: each candidate across its range")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "responses.png"), dpi=130)


def confusion(out):
    path = os.path.join(out, "confusion.csv")
    if not os.path.exists(path):
        return
    with open(path) as f:
        rows = list(csv.reader(f))
    labels = rows[0][1:]
    m = [[int(x) for x in r[1:]] for r in rows[1:]]
    fig, ax = plt.subplots(figsize=(6.5, 5.5))
    ax.imshow(m, cmap="Blues")
    for i, r in enumerate(m):
        for j, v in enumerate(r):
            ax.text(j, i, str(v), ha="center", va="center")
    ax.set_xticks(range(len(labels)), labels, rotation=60, ha="right", fontsize=8)
    ax.set_yticks(range(len(labels)), labels, fontsize=8)
    ax.set_xlabel("found")
    ax.set_ylabel("planted")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "confusion.png"), dpi=130)


def main():
    out = sys.argv[1]
    curves(out)
    responses(out)
    confusion(out)


if __name__ == "__main__":
    main()
