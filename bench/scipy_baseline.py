#!/usr/bin/python3
"""SciPy's solve_ivp (DOP853) on period-map cells of model 1: the baseline of bench_sweeps.

Reads one JSON object on stdin: {"params": {...}, "cells": [[f_hz, im_a], ...], "phase_rad": ...,
"initial_state": [th, v], "transient_periods": n, "sample_periods": m, "rtol": r, "atol": a}
and prints {"seconds": total wall time, "cells": count, "strobe_last": [[th, v], ...]}.
"""
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp


def main():
    job = json.load(sys.stdin)
    p = job["params"]
    J, C, g, beta = p["j"], p["c"], p["gamma"], p["beta"]
    mc, ms, vs, chi = p["mc"], p["ms"], p["vs"], p["chi"]
    sigma, eps, alpha = p["sigma"], p["eps"], p["alpha"]
    phase = job["phase_rad"]
    n_t, n_s = job["transient_periods"], job["sample_periods"]
    out, start = [], time.perf_counter()
    for f, im in job["cells"]:
        w = 2 * math.pi * f

        def rhs(t, y):
            th, v = y
            i1 = im * math.sin(w * t)
            i2 = im * math.sin(w * t - phase)
            x1, x2 = th - alpha, th + alpha
            g1 = math.sin(x1) / (1 + eps - math.cos(x1)) ** 1.5
            g2 = math.sin(x2) / (1 + eps - math.cos(x2)) ** 1.5
            fr = beta * v + (mc + (ms - mc) * math.exp(-v * v / (vs * vs))) * math.tanh(chi * v)
            return [v, (sigma * (i1 * g1 + i2 * g2) - C * th - g * math.sin(th) - fr) / J]

        T = 1.0 / f
        t_eval = np.array([(n_t + k) * T for k in range(1, n_s + 1)])
        r = solve_ivp(rhs, (0.0, (n_t + n_s) * T), job["initial_state"], method="DOP853",
                      rtol=job["rtol"], atol=job["atol"], t_eval=t_eval)
        out.append([float(r.y[0][-1]), float(r.y[1][-1])] if r.success else None)
    print(json.dumps({"seconds": time.perf_counter() - start, "cells": len(out),
                      "strobe_last": out}))


if __name__ == "__main__":
    main()
