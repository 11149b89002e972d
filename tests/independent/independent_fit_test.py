#!/usr/bin/env python3
"""Logs made without magpend's code, fitted by `magpend fit`.

The logs of magpend's own virtual rig share its conventions (how counts are quantised, where the
counter's zero is, how files are written), so they cannot catch a reader or a fit that relies on
them. This script integrates model 2 itself (docs/model.md §1, Eq. (8) with Eq. (7), SciPy's
solve_ivp, DOP853) with the coil angles α₁ ≠ α₂, quantises the angle as an encoder that rounds
(not floors), puts the counter's zero many revolutions away, and writes the logs as other
software does:

  decay.csv   a free decay, magpend log v1, jittered sample times written as taken;
  ac.csv      a sine-driven run, noisy current columns, a CRLF file;
  decay.lvm   a free decay as LabVIEW writes it on a Polish Windows: Decimal_Separator ',',
              X_Columns No (times from X0 and Delta_X), channel names in Windows-1250
              ("Kąt enkodera"), an unused channel, a Comment column, two data segments with
              their own headers.

Then it runs `magpend fit --json` on each and checks that every true value (parameters and the
angle offset, modulo a revolution) lies inside the reported 95 % interval, that the residual is
at the noise level (residual_to_noise <= 1.2) and that the fit says it explains the data.

  independent_fit_test.py MAGPEND WORKDIR        generate, fit and check (exit 0 / 1)
  independent_fit_test.py --generate WORKDIR     only write the logs and truth.json

Exit status 77 (ctest's SKIP_RETURN_CODE) when NumPy or SciPy is missing (Debian: python3-scipy).
"""

import json
import math
import os
import subprocess
import sys

try:
    import numpy as np
    from scipy.integrate import solve_ivp
except ImportError as e:  # pragma: no cover
    print(f"SKIPPED: this test needs NumPy and SciPy (Debian: apt-get install python3-scipy): {e}")
    sys.exit(77)

# Table 1 of the paper (docs/model.md §2), α = π/6, written out here rather than read from magpend.
PAPER = dict(J=6.787e-4, beta=2.019e-4, C=1.742e-2, gamma=5.800e-2, Mc=2.223e-4, Ms=4.436e-4,
             vs=5.374e-1, chi=5.759, a=4.253e-2, b=1.818e-2, alpha=math.pi / 6)
N_COUNTS = 4000
Q = 2 * math.pi / N_COUNTS
RATE_HZ = 1000.0


def acceleration(p, theta, omega, i1, i2):
    """θ̈ of model 2: J θ̈ = Γ2 − β θ̇ − C θ − γ sin θ − Γs(θ̇)."""
    x1 = theta - p["alpha_1"]
    x2 = theta + p["alpha_2"]
    torque = (i1 * 2 * p["a"] * x1 / p["b"] * math.exp(-x1 * x1 / p["b"]) +
              i2 * 2 * p["a"] * x2 / p["b"] * math.exp(-x2 * x2 / p["b"]))
    friction = ((p["Mc"] + (p["Ms"] - p["Mc"]) * math.exp(-omega * omega / (p["vs"] ** 2))) *
                math.tanh(p["chi"] * omega))
    return (torque - p["beta"] * omega - p["C"] * theta - p["gamma"] * math.sin(theta) -
            friction) / p["J"]


def currents(drive, t):
    if drive is None:
        return 0.0, 0.0
    w = 2 * math.pi * drive["f"]
    return drive["i1"] * math.sin(w * t), drive["i2"] * math.sin(w * t - drive["phase"])


def integrate(p, y0, times, drive):
    def rhs(t, y):
        i1, i2 = currents(drive, t)
        return [y[1], acceleration(p, y[0], y[1], i1, i2)]

    sol = solve_ivp(rhs, (0.0, float(times[-1])), y0, method="DOP853", t_eval=times, rtol=1e-11,
                    atol=1e-13, max_step=5e-4)
    if not sol.success:
        raise RuntimeError("solve_ivp: " + sol.message)
    return sol.y[0]


def rounded_counts(theta, offset):
    """What a counter that rounds reads when its zero is `offset` away from the vertical."""
    return np.round((theta + offset) / Q).astype(np.int64)


def wrap(x):
    w = math.remainder(x, 2 * math.pi)
    return w + 2 * math.pi if w <= -math.pi else w


def write_csv(path, t, counts, header, i1=None, i2=None, crlf=False):
    nl = "\r\n" if crlf else "\n"
    lines = ["# magpend-log: 1", f"# encoder_counts_per_rev: {N_COUNTS}",
             f"# sample_rate_hz: {RATE_HZ:g}"] + [f"# {k}: {v}" for k, v in header.items()]
    lines.append("t_s,encoder_counts" + (",i1_A,i2_A" if i1 is not None else ""))
    for k in range(len(t)):
        row = f"{t[k]:.6f},{counts[k]}"
        if i1 is not None:
            row += f",{i1[k]:.5f},{i2[k]:.5f}"
        lines.append(row)
    with open(path, "w", newline="") as f:
        f.write(nl.join(lines) + nl)


def comma(v, fmt):
    return format(v, fmt).replace(".", ",")


def write_lvm(path, segments, dt):
    """LabVIEW's text format as a Polish system writes it: Tab separator, decimal commas,
    X_Columns No, one header per segment, names in Windows-1250, a Comment column."""
    angle, supply = "Kąt enkodera", "Napięcie zasilacza"
    out = ["LabVIEW Measurement\t", "Writer_Version\t2", "Reader_Version\t2", "Separator\tTab",
           "Decimal_Separator\t,", "Multi_Headings\tYes", "X_Columns\tNo", "Time_Pref\tRelative",
           "Operator\tPracownia", "Description\tWahadło, swobodne tłumienie",
           "Date\t2024/03/11", "Time\t10:15:02,5", "***End_of_Header***\t", "\t"]
    for x0, counts in segments:
        n = len(counts)
        out += ["Channels\t2\t\t", f"Samples\t{n}\t{n}\t", "Date\t2024/03/11\t2024/03/11\t",
                "Time\t10:15:02,5\t10:15:02,5\t", "Y_Unit_Label\timpulsy\tV\t",
                "X_Dimension\tCzas\tCzas\t", f"X0\t{comma(x0, '.7E')}\t{comma(x0, '.7E')}\t",
                f"Delta_X\t{comma(dt, '.6E')}\t{comma(dt, '.6E')}\t", "***End_of_Header***\t\t\t",
                f"X_Value\t{angle}\t{supply}\tComment"]
        for k, c in enumerate(counts):
            note = "\tstart segmentu" if k == 0 else ""
            out.append(f"\t{comma(float(c), '.6E')}\t{comma(30.0 + 0.01 * (k % 3), '.4f')}{note}")
        out.append("")
    with open(path, "wb") as f:
        f.write("\r\n".join(out).encode("cp1250"))


def generate(workdir):
    rng = np.random.default_rng(20240311)
    os.makedirs(workdir, exist_ok=True)
    truth = {}

    # A free decay, rounded counts, the zero seven revolutions and 0.41 rad away, jittered times.
    p = dict(PAPER, alpha_1=PAPER["alpha"], alpha_2=PAPER["alpha"])
    p.update(beta=PAPER["beta"] * 1.12, C=PAPER["C"] * 0.94, gamma=PAPER["gamma"] * 1.03,
             Mc=PAPER["Mc"] * 1.15, Ms=PAPER["Ms"] * 0.9)
    n = 6000
    t = np.arange(n) / RATE_HZ
    t[1:] += 2e-5 * np.clip(rng.standard_normal(n - 1), -4, 4)
    offset = 7 * 2 * math.pi + 0.4123
    counts = rounded_counts(integrate(p, [0.95, 0.0], t, None), offset)
    write_csv(os.path.join(workdir, "decay.csv"), t, counts, {"drive": "none"})
    truth["decay.csv"] = dict(free=["beta", "C", "gamma", "Mc", "Ms"], segment=1.0,
                              values={k: p[k] for k in ["beta", "C", "gamma", "Mc", "Ms"]},
                              offset=wrap(offset))

    # A sine-driven run: coils off their nominal angle, the zero 3.6 revolutions below, noisy
    # currents, CRLF line ends.
    p = dict(PAPER, alpha_1=PAPER["alpha"] + 0.011, alpha_2=PAPER["alpha"] - 0.007)
    p.update(a=PAPER["a"] * 1.06, b=PAPER["b"] * 0.95)
    drive = dict(f=2.7, i1=0.6, i2=0.6, phase=0.0)
    n = 5000
    t = np.arange(n) / RATE_HZ
    t[1:] += 2e-5 * np.clip(rng.standard_normal(n - 1), -4, 4)
    offset = -3.6 * 2 * math.pi
    counts = rounded_counts(integrate(p, [0.2, 3.0], t, drive), offset)
    i1 = np.array([currents(drive, x)[0] for x in t]) + 2e-3 * rng.standard_normal(n)
    i2 = np.array([currents(drive, x)[1] for x in t]) + 2e-3 * rng.standard_normal(n)
    header = {"drive": "sine", "drive_frequency_hz": drive["f"], "drive_amplitude_1_A": drive["i1"],
              "drive_amplitude_2_A": drive["i2"], "drive_phase_rad": drive["phase"]}
    write_csv(os.path.join(workdir, "ac.csv"), t, counts, header, i1, i2, crlf=True)
    truth["ac.csv"] = dict(free=["a", "b", "alpha_1", "alpha_2"], segment=0.25,
                           values={k: p[k] for k in ["a", "b", "alpha_1", "alpha_2"]},
                           offset=wrap(offset))

    # A free decay in LVM, two segments (the second picks up where the first ends).
    p = dict(PAPER, alpha_1=PAPER["alpha"], alpha_2=PAPER["alpha"])
    p.update(beta=PAPER["beta"] * 0.9, C=PAPER["C"] * 1.05, Mc=PAPER["Mc"] * 1.2)
    n1, n2 = 2500, 3000
    dt = 1.0 / RATE_HZ
    t = np.arange(n1 + n2) * dt
    offset = -11 * 2 * math.pi - 2.2
    counts = rounded_counts(integrate(p, [-0.85, 0.0], t, None), offset)
    write_lvm(os.path.join(workdir, "decay.lvm"), [(0.0, counts[:n1]), (n1 * dt, counts[n1:])], dt)
    truth["decay.lvm"] = dict(free=["beta", "C", "gamma", "Mc"], segment=1.0,
                              values={k: p[k] for k in ["beta", "C", "gamma", "Mc"]},
                              offset=wrap(offset),
                              lvm=["--lvm-angle", "Kąt enkodera", "--lvm-encoding",
                                   "windows-1250"])
    with open(os.path.join(workdir, "truth.json"), "w") as f:
        json.dump(truth, f, indent=2)
    return truth


def check(magpend, workdir, truth):
    failures = []
    for name, want in truth.items():
        cmd = [magpend, "fit", "--model", "2", "--log", os.path.join(workdir, name), "--free",
               ",".join(want["free"]), "--segment", str(want["segment"]), "--json"]
        cmd += want.get("lvm", [])
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        if run.returncode != 0:
            failures.append(f"{name}: magpend fit exited {run.returncode}: {run.stderr.strip()}")
            continue
        fit = json.loads(run.stdout)
        rows = [(k, v, fit["parameters"][k]) for k, v in want["values"].items()]
        rows.append(("offset", want["offset"], fit["offsets"][0]))
        for key, true, got in rows:
            lo, hi = got["ci95"]
            inside = lo is not None and hi is not None and lo <= true <= hi
            print(f"{name}: {key:8s} truth {true:.6g}  fit {got['value']:.6g}  "
                  f"[{lo:.6g}, {hi:.6g}] ({got['interval']}){'' if inside else '  OUTSIDE'}")
            if not inside:
                failures.append(f"{name}: {key} = {true:.6g} lies outside [{lo:.6g}, {hi:.6g}]")
            if got["interval"] != "profile":
                failures.append(f"{name}: {key}'s interval is '{got['interval']}', not a profile")
        ratio = fit["residual_to_noise"]
        print(f"{name}: residual {fit['rms_residual_rad']:.4g} rad = {ratio:.3f} x the noise "
              f"({fit['noise_rad']:.4g} rad)")
        if not ratio <= 1.2 or not fit["explains_data_to_noise"]:
            failures.append(f"{name}: residual {ratio:.3f} x the noise, above 1.2")
        if not fit["ok"]:
            failures.append(f"{name}: fit not ok: {fit['message']}")
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


def main(argv):
    if len(argv) == 3 and argv[1] == "--generate":
        generate(argv[2])
        return 0
    if len(argv) != 3:
        print(__doc__)
        return 2
    return check(argv[1], argv[2], generate(argv[2]))


if __name__ == "__main__":
    sys.exit(main(sys.argv))
