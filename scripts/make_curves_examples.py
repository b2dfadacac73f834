#!/usr/bin/env python3
"""Writes closed-form illustration inputs for `torshear curves`
(examples/curves_data/): Masing loops of a hyperbolic backbone
(G0 = 130 MPa, gamma_r = 0.06 %, science notes 3.5) at three amplitudes,
and the elastic Saint-Venant solution of the 50 x 100 mm specimen
(science notes 4.2): linear twist, uniform strain at 0.8 R, T(r) ~ r^4.
Run from the repository root."""
import math
import os

OUT = "examples/curves_data"
G0, GR = 130e6, 6e-4  # [Pa], [-]


def backbone(x):
    return G0 * x / (1.0 + abs(x) / GR)


def masing(ga, n_cycles=3, m=400):
    rows = []
    for k in range(n_cycles * m + 1):
        t = k / m
        g = ga * math.sin(2 * math.pi * t)
        ph = t % 1.0
        if t <= 0.25:
            tau = backbone(g)
        else:
            gr = -ga if (ph < 0.25 or ph >= 0.75) else ga
            tau = backbone(gr) + 2.0 * backbone((g - gr) / 2.0)
        rows.append((t, g, tau))
    return rows


for ga, name in [(1e-5, "1e-3pc"), (1e-4, "1e-2pc"), (4e-4, "4e-2pc")]:
    with open(os.path.join(OUT, "masing_loops_%s.csv" % name), "w") as f:
        f.write("# closed-form Masing loops, gamma_a = %g; s, -, Pa\n" % ga)
        f.write("time,gamma,tau\n")
        for r in masing(ga):
            f.write("%.6f,%.9e,%.9e\n" % r)

R, H, theta = 0.025, 0.1, 1e-3  # [m], [m], top twist [rad]
with open(os.path.join(OUT, "elastic_height_profile.csv"), "w") as f:
    f.write("# Saint-Venant torsion, uniform G: twist linear in z\n")
    f.write("z,twist,gamma\n")
    for k in range(11):
        z = H * k / 10
        f.write("%.4f,%.6e,%.6e\n" % (z, theta * z / H, 0.8 * R * theta / H))
with open(os.path.join(OUT, "elastic_cumulative_torque.csv"), "w") as f:
    f.write("# Saint-Venant torsion: T(r) = T (r/R)^4, G = 100 MPa\n")
    f.write("r,torque\n")
    T = 100e6 * math.pi * R ** 4 / 2 * theta / H
    for k in range(11):
        r = R * k / 10
        f.write("%.5f,%.6e\n" % (r, T * (r / R) ** 4))
