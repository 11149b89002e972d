#!/usr/bin/env python3
"""Free pendulums that are not magpend's rig, identified by `magpend identify`.

`magpend identify LOG... --json` fits a free pendulum, θ'' = −ω₀² sin θ − F(θ')/J with the measured
angle θ + offset (the encoder's zero is arbitrary), to free-decay logs, tries its friction laws
(viscous, coulomb, quadratic, viscous+coulomb, viscous+quadratic, viscous+coulomb+stribeck) and
chooses one by BIC. magpend's own virtual rig shares its conventions (how the angle is quantised,
how friction is regularised, how files are written), so its logs cannot catch an identification
that relies on them. This script integrates four other pendulums itself (SciPy's solve_ivp,
DOP853, rtol 1e-10, atol 1e-12, dense output evaluated at the file's own sample times), with
friction written in conventions other than magpend's, and writes each log as other software does:

  arduino_deg.csv          an Arduino's serial capture (CRLF): boot messages before the header row
                           "ms,angle_deg", firmware messages among the data rows, millis() times
                           20-38 ms apart, the angle in degrees from a sensor with 0.1° steps
                           (0.05° Gaussian noise, then rounded); viscous friction given as a
                           damping ratio ζ; T ≈ 1.6 s;
  as5600_counts.txt        the raw counts of a 12-bit magnetic encoder (4096 a revolution) at
                           100 Hz, its zero about 20 counts above the rest angle so that the swing
                           crosses the counter's wrap (4095 -> 0 and back) every half period
                           until late in the record; Gaussian noise of 0.4 count, then rounded;
                           dry (Coulomb) friction with a true sign and sticking (integrated half
                           swing by half swing, held at the first turning point where gravity no
                           longer overcomes friction), given as the amplitude a half swing loses;
                           T ≈ 1.1 s;
  quadrature_semicolon.csv a spreadsheet's export on a German system: ';' between columns, ','
                           as the decimal point, header "Zeit [s];Winkel [rad]", CRLF, 200 Hz, the
                           angle in radians of a 1000-line quadrature encoder read x4 (4000 counts
                           a revolution, a counter that floors, zeroed at power-up with the
                           pendulum held near its release angle) printed to 6 decimals; air drag
                           of a light foam bob (½ ρ C_d A v², the drag torque ∝ θ'|θ'|) and a
                           viscous pivot, each a large share of the energy lost; T ≈ 0.85 s;
  onehdr.lvm               LabVIEW appending with "one header only": the file header, one segment
                           header (X_Columns No, Samples 100, Delta_X 0.01), then 100-row blocks
                           under it; the angle channel in degrees from a 4096-count encoder, a
                           supply-voltage channel and a Comment column; viscous friction given as
                           a quality factor Q and Coulomb friction regularised as
                           (2/π)·arctan(θ'/v₀), in N m with the pendulum's J; T ≈ 2.3 s.

Each log has NAME.truth.json (NAME the log's name without its extension): ω₀², the friction law
magpend should choose and its coefficients per J, named as magpend's JSON names them
(viscous_per_s: θ'' gets −β/J·θ'; coulomb_per_s2: −Mc/J·sign θ'; quadratic_per_rad:
−d/J·θ'|θ'|), the friction in the truth's own convention, the share of the energy each term
dissipates, the angle's noise (√(σ² + q²/12): σ the Gaussian noise, q the sensor's step) and the
offset (modulo a revolution). The script then reads each log back and fits it independently
(scipy.optimize.least_squares, single shooting over the whole record, reached through windows of
3, 6, 12, ... periods; θ(0), θ'(0), the offset, ω₀² and the truth law's friction coefficients
free, ω₀² started from the zero-crossing period) and stores that fit's ω₀² as
independent_omega0_sq_per_s2.

Then it runs `magpend identify FILE <the file's format options> --json --out WORKDIR/NAME.out` on
each and checks: exit status 0 and "ok"; the chosen law is the truth's; ω₀² within 0.5 % of the
truth and of the independent fit; the rms residual at most 1.5 x the file's noise; no parameter
of the chosen law at a bound. It prints one line per log (law chosen / expected, ω₀²'s error
against the truth and the independent fit, rms residual / noise, the tool's noise estimate /
noise), and before it each parameter of the chosen law against the truth and each law's verdict.

  identify_test.py MAGPEND WORKDIR      generate, fit independently, run magpend, check (exit 0 / 1)
  identify_test.py --generate WORKDIR   only write the logs, the truth files and independent fits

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
    from scipy.optimize import least_squares
except ImportError as e:  # pragma: no cover
    print(f"SKIPPED: this test needs NumPy and SciPy (Debian: apt-get install python3-scipy): {e}")
    sys.exit(77)

RTOL, ATOL = 1e-10, 1e-12
G = 9.81
SEED = 20240611
TOLERANCE = 0.005          # ω₀² within 0.5 % of the truth and of the independent fit
RESIDUAL_LIMIT = 1.5       # rms residual / the file's noise


# ---- integration -------------------------------------------------------------------------------

def integrate_smooth(accel, y0, t):
    """θ at the times t (t[0] = 0) of θ'' = accel(θ, θ')."""
    def rhs(_, y):
        return (y[1], accel(y[0], y[1]))

    sol = solve_ivp(rhs, (0.0, float(t[-1])), y0, method="DOP853", rtol=RTOL, atol=ATOL,
                    dense_output=True)
    if not sol.success:
        raise RuntimeError("solve_ivp: " + sol.message)
    return sol.sol(t)[0]


def integrate_stick_slip(w2, mu, y0, t):
    """θ at the times t (t[0] = 0) of θ'' = −w2 sin θ − mu sign θ' with a true sign: integrated
    half swing by half swing (the sign fixed in each), and held for good at a turning point where
    |w2 sin θ| <= mu (gravity no longer overcomes dry friction)."""
    theta = np.empty(len(t))
    t0, y, done = 0.0, [float(y0[0]), float(y0[1])], 0
    pull = -w2 * math.sin(y[0])
    s = math.copysign(1.0, y[1]) if y[1] != 0 else (math.copysign(1.0, pull) if abs(pull) > mu
                                                    else 0.0)
    t_end = float(t[-1])
    while done < len(t):
        if s == 0.0:
            theta[done:] = y[0]
            break

        def rhs(_, z, s=s):
            return (z[1], -w2 * math.sin(z[0]) - mu * s)

        def turn(_, z, s=s):
            return z[1] * s
        turn.terminal, turn.direction = True, -1

        sol = solve_ivp(rhs, (t0, t_end), y, method="DOP853", rtol=RTOL, atol=ATOL,
                        dense_output=True, events=turn)
        if not sol.success:
            raise RuntimeError("solve_ivp: " + sol.message)
        upto = int(np.searchsorted(t, sol.t[-1], side="right"))
        if sol.status != 1:
            upto = len(t)
        theta[done:upto] = sol.sol(t[done:upto])[0]
        done = upto
        if sol.status != 1:
            break
        t0, y = float(sol.t_events[0][0]), [float(sol.y_events[0][0][0]), 0.0]
        pull = -w2 * math.sin(y[0])
        s = math.copysign(1.0, pull) if abs(pull) > mu else 0.0
    return theta


# ---- the four pendulums: their laws and the parameters an independent fit frees ---------------

def viscous_accel(w2, c):
    return lambda th, v: -w2 * math.sin(th) - c * v


def drag_accel(w2, c, d):
    return lambda th, v: -w2 * math.sin(th) - c * v - d * v * abs(v)


def arctan_coulomb_accel(w2, c, mu, v0):
    k = 2.0 / math.pi
    return lambda th, v: -w2 * math.sin(th) - c * v - mu * k * math.atan(v / v0)


def simulate(case, w2, coeffs, y0, t):
    """θ(t) of a case's truth law with ω₀² = w2 and friction `coeffs` (per J, the tool's order)."""
    law = case["law_form"]
    if law == "viscous":
        return integrate_smooth(viscous_accel(w2, coeffs[0]), y0, t)
    if law == "stick_slip":
        return integrate_stick_slip(w2, coeffs[0], y0, t)
    if law == "drag":
        return integrate_smooth(drag_accel(w2, coeffs[0], coeffs[1]), y0, t)
    if law == "arctan":
        return integrate_smooth(arctan_coulomb_accel(w2, coeffs[0], coeffs[1], case["v0"]), y0,
                                t)
    raise ValueError(law)


def energy_shares(case, w2, coeffs, y0, t_end):
    """The share of the energy each friction term dissipates over the record (per J)."""
    law = case["law_form"]
    t = np.linspace(0.0, t_end, 200001)
    if law == "stick_slip":
        return {"coulomb": 1.0}
    acc = {"viscous": viscous_accel, "drag": drag_accel,
           "arctan": lambda w, c, mu: arctan_coulomb_accel(w, c, mu, case["v0"])}[law](w2, *coeffs)

    def rhs(_, y):
        return (y[1], acc(y[0], y[1]))

    v = solve_ivp(rhs, (0.0, t_end), y0, method="DOP853", rtol=RTOL, atol=ATOL,
                  dense_output=True).sol(t)[1]
    dt = t[1] - t[0]
    terms = {"viscous": coeffs[0] * v * v}
    if law == "drag":
        terms["quadratic"] = coeffs[1] * np.abs(v) ** 3
    if law == "arctan":
        terms["coulomb"] = coeffs[1] * (2 / math.pi) * np.arctan(v / case["v0"]) * v
    total = {k: float(np.sum(x) * dt) for k, x in terms.items()}
    s = sum(total.values())
    return {k: x / s for k, x in total.items()}


# ---- writing the logs ---------------------------------------------------------------------------

def write(path, text, crlf=False):
    with open(path, "w", newline="", encoding="utf-8") as f:
        f.write(text.replace("\n", "\r\n") if crlf else text)


def arduino(workdir, rng):
    """Case 1: an Arduino's capture, degrees with 0.1° steps, millis() times."""
    period = 1.6
    w2 = (2 * math.pi / period) ** 2
    zeta = 0.0125                      # θ'' + 2 ζ ω₀ θ' + ω₀² sin θ = 0
    c = 2 * zeta * math.sqrt(w2)
    offset = 1.4                       # the sensor's zero: it reads 80.2° at rest
    sigma = math.radians(0.05)
    q = math.radians(0.1)
    gaps = 20 + np.floor(rng.random(2199) * 19)            # 20..38 ms, a loop with serial prints
    ms = np.concatenate([[0.0], np.cumsum(gaps)])
    t = ms * 1e-3
    y0 = [1.12, -0.95]                  # logging started just after the release from 1.2 rad
    case = dict(law_form="viscous")
    theta = simulate(case, w2, [c], y0, t)
    shown = np.round((np.degrees(theta + offset) + np.degrees(sigma) * rng.standard_normal(len(t)))
                     * 10) / 10
    millis0 = 8731
    lines = ["", "Pendulum logger v0.3 (ATmega328P, 16 MHz)", "IMU: sensor ready, 0.1 deg steps",
             "calibrating... done", "ms,angle_deg"]
    for k in range(len(t)):
        if k == 700:
            lines.append("W: loop overrun (38 ms)")
        if k == 1500:
            lines.append("i2c retry")
        lines.append(f"{millis0 + int(ms[k])},{shown[k]:.1f}")
    name = "arduino_deg.csv"
    write(os.path.join(workdir, name), "\n".join(lines) + "\n", crlf=True)
    return name, dict(
        case, expected_law="viscous", omega0_sq_per_s2=w2, coeffs=[c],
        friction_per_J={"viscous_per_s": c},
        truth_convention={"form": "theta'' + 2 zeta omega0 theta' + omega0^2 sin(theta) = 0",
                          "zeta": zeta, "period_small_s": period},
        gaussian_sigma_rad=sigma, step_rad=q, offset_rad=offset, y0=y0, t=t,
        theta=theta,
        options=["--time-column", "ms", "--time-unit", "ms", "--angle-column", "angle_deg",
                 "--angle-unit", "deg", "--skip-non-data"])


def as5600(workdir, rng):
    """Case 2: raw 12-bit counts across the counter's wrap, dry friction with sticking."""
    n_counts = 4096
    q = 2 * math.pi / n_counts
    period = 1.1
    w2 = (2 * math.pi / period) ** 2
    loss = 0.016                       # amplitude lost a half swing in linear theory: 2 Mc/(J ω₀²)
    mu = loss * w2 / 2
    rest_counts = n_counts - 20.3      # at rest the encoder reads about 4075.7
    offset = rest_counts * q
    sigma_counts = 0.4
    y0 = [0.93, 1.1]
    case = dict(law_form="stick_slip")
    # the record: up to 0.6 s after the pendulum sticks
    t_probe = np.arange(0, 6000) * 0.01
    th_probe = integrate_stick_slip(w2, mu, y0, t_probe)
    moving = np.nonzero(np.abs(np.diff(th_probe)) > 0)[0]
    n = min(6000, int(moving[-1]) + 2 + 60)
    t = t_probe[:n]
    theta = th_probe[:n]
    raw = np.round((theta + offset) / q + sigma_counts * rng.standard_normal(n)).astype(np.int64)
    raw %= n_counts
    lines = ["t_s,raw"] + [f"{t[k]:.2f},{raw[k]}" for k in range(n)]
    name = "as5600_counts.txt"
    write(os.path.join(workdir, name), "\n".join(lines) + "\n")
    stuck_at = float(t[int(moving[-1]) + 1])
    return name, dict(
        case, expected_law="coulomb", omega0_sq_per_s2=w2, coeffs=[mu],
        friction_per_J={"coulomb_per_s2": mu},
        truth_convention={"form": "theta'' = -omega0^2 sin(theta) - mu sign(theta'), a true sign: "
                                  "stuck for good at a turning point where "
                                  "|omega0^2 sin(theta)| <= mu; mu = loss omega0^2 / 2 with loss "
                                  "the amplitude a half swing loses in linear theory",
                          "amplitude_lost_per_half_swing_rad": loss, "mu_per_s2": mu,
                          "sticks_at_s": stuck_at, "period_small_s": period},
        gaussian_sigma_rad=sigma_counts * q, step_rad=q, offset_rad=offset, y0=y0, t=t,
        counts_per_rev=n_counts, theta=theta,
        options=["--time-column", "t_s", "--angle-column", "raw", "--angle-unit", "counts",
                 "--counts-per-rev", str(n_counts)])


def quadrature(workdir, rng):
    """Case 3: a German spreadsheet's export, radians of a 4000-count quadrature encoder."""
    n_counts = 4000
    q = 2 * math.pi / n_counts
    period = 0.85
    w2 = (2 * math.pi / period) ** 2
    # A foam ball on a light rod: point mass m at L = g/ω₀², drag ½ ρ C_d π r² (L θ')² at L.
    rho, cd, r, m = 1.2, 0.47, 0.06, 0.020  # a 12 cm polystyrene ball, 20 g
    length = G / w2
    j = m * length ** 2
    d = 0.5 * rho * cd * math.pi * r * r * length ** 3 / j
    b = 8.0e-5                         # the pivot's viscous torque, N m s
    c = b / j
    held = 1.41                        # the counter was zeroed with the pendulum held here
    counter_offset = -held
    y0 = [1.36, -1.05]
    t = np.arange(5600) / 200.0
    case = dict(law_form="drag")
    theta = simulate(case, w2, [c, d], y0, t)
    counts = np.floor((theta + counter_offset) / q).astype(np.int64)
    rad = counts * q
    lines = ["Zeit [s];Winkel [rad]"] + [f"{t[k]:.3f};{rad[k]:.6f}".replace(".", ",")
                                         for k in range(len(t))]
    name = "quadrature_semicolon.csv"
    write(os.path.join(workdir, name), "\n".join(lines) + "\n", crlf=True)
    return name, dict(
        case, expected_law="viscous+quadratic", omega0_sq_per_s2=w2, coeffs=[c, d],
        friction_per_J={"viscous_per_s": c, "quadratic_per_rad": d},
        truth_convention={"form": "J theta'' = -m g L sin(theta) - b theta' "
                                  "- 1/2 rho C_d pi r^2 L^3 theta'|theta'|, J = m L^2, "
                                  "L = g / omega0^2",
                          "m_kg": m, "L_m": length, "bob_radius_m": r, "rho_kg_per_m3": rho,
                          "C_d": cd, "b_N_m_s": b, "J_kg_m2": j, "g_m_per_s2": G,
                          "period_small_s": period},
        gaussian_sigma_rad=0.0, step_rad=q,
        # a counter that floors reads q/2 low on average: that is the offset a fit finds
        offset_rad=counter_offset - q / 2, counter_zero_rad=counter_offset, y0=y0, t=t,
        theta=theta,
        options=["--time-column", "Zeit [s]", "--angle-column", "Winkel [rad]", "--angle-unit",
                 "rad", "--delimiter", "semicolon", "--decimal", "comma"])


LVM_HEADER = ("LabVIEW Measurement\t\nWriter_Version\t2\nReader_Version\t2\nSeparator\tTab\n"
              "Decimal_Separator\t.\nMulti_Headings\tNo\nX_Columns\tNo\nTime_Pref\tRelative\n"
              "Operator\tlab\nDescription\tfree decay, long pendulum\nDate\t2024/06/11\n"
              "Time\t09:41:07.5\n***End_of_Header***\t\n\t\n")


def lvm(workdir, rng):
    """Case 4: LabVIEW, one header only, degrees of a 4096-count encoder, viscous + Coulomb."""
    n_counts = 4096
    q = 2 * math.pi / n_counts
    period = 2.3
    w2 = (2 * math.pi / period) ** 2
    j = 2.4e-3                         # kg m²
    quality = 90.0                     # Q: the viscous term is ω₀/Q θ'
    c = math.sqrt(w2) / quality
    mc = 5.6e-5                        # N m, regularised as Mc (2/π) arctan(θ'/v₀)
    v0 = 0.002
    mu = mc / j
    offset = 2.3
    y0 = [-0.62, 0.8]
    block, blocks, dx = 100, 55, 0.01
    t = np.arange(block * blocks) * dx
    case = dict(law_form="arctan", v0=v0)
    theta = simulate(case, w2, [c, mu], y0, t)
    counts = np.round((theta + offset) / q).astype(np.int64)
    deg = counts * 360.0 / n_counts
    text = LVM_HEADER + ("Channels\t2\t\t\nSamples\t100\t100\t\n"
                         "Date\t2024/06/11\t2024/06/11\t\nTime\t09:41:07.5\t09:41:07.5\t\n"
                         "Y_Unit_Label\tdeg\tV\t\nX_Dimension\tTime\tTime\t\n"
                         "X0\t0.0000000000000000E+0\t0.0000000000000000E+0\t\n"
                         f"Delta_X\t{dx}\t{dx}\t\n***End_of_Header***\t\t\t\n"
                         "X_Value\tAngle\tSupply\tComment\n")
    supply = 12.0 + 0.01 * np.round(3 * rng.standard_normal(len(t)))
    for k in range(len(t)):
        note = "\tblock appended" if k % block == 0 and k > 0 else ""
        text += f"\t{deg[k]:.6f}\t{supply[k]:.2f}{note}\n"
    name = "onehdr.lvm"
    write(os.path.join(workdir, name), text)
    return name, dict(
        case, expected_law="viscous+coulomb", omega0_sq_per_s2=w2, coeffs=[c, mu],
        friction_per_J={"viscous_per_s": c, "coulomb_per_s2": mu},
        truth_convention={"form": "J theta'' = -J omega0^2 sin(theta) - J omega0/Q theta' "
                                  "- Mc (2/pi) arctan(theta'/v0)",
                          "J_kg_m2": j, "Q": quality, "Mc_N_m": mc, "v0_rad_per_s": v0,
                          "period_small_s": period},
        gaussian_sigma_rad=0.0, step_rad=q, offset_rad=offset, y0=y0, t=t, theta=theta,
        options=["--lvm-angle", "#1", "--lvm-angle-unit", "deg", "--lvm-counts-per-rev",
                 str(n_counts)])


# ---- reading the logs back (what the independent fit sees: the files, not the arrays) ----------

def read_back(path, truth):
    """(t from the first sample, θ_measured rad) as the file holds them."""
    name = os.path.basename(path)
    with open(path, encoding="utf-8", newline="") as f:
        lines = [x.rstrip("\r\n") for x in f]
    t, a = [], []
    if name.endswith(".lvm"):
        ends = [k for k, x in enumerate(lines) if x.startswith("***End_of_Header***")]
        dx = float(next(x for x in lines if x.startswith("Delta_X")).split("\t")[1])
        for k, x in enumerate(lines[ends[1] + 2:]):
            if x.strip():
                t.append(k * dx)
                a.append(math.radians(float(x.split("\t")[1])))
        return np.array(t), np.array(a)
    sep = ";" if name == "quadrature_semicolon.csv" else ","
    for x in lines:
        cells = [cell.replace(",", ".") for cell in x.split(sep)] if sep == ";" else x.split(sep)
        try:
            time, angle = float(cells[0]), float(cells[1])
        except (ValueError, IndexError):
            continue  # text, the header row, firmware messages
        t.append(time)
        a.append(angle)
    t, a = np.array(t), np.array(a)
    if name == "arduino_deg.csv":
        t, a = t * 1e-3, np.radians(a)
    if "counts_per_rev" in truth:  # raw counts that wrap: unwrapped by a revolution
        a = np.unwrap(a * 2 * math.pi / truth["counts_per_rev"])
    return t - t[0], a


# ---- the independent fit ------------------------------------------------------------------------

def crossing_period(t, y, hysteresis):
    """The mean period of the first swings from the crossings of y through 0, and their mean
    amplitude."""
    state, crossings, peaks, peak = 0, [], [], 0.0
    for k in range(len(y)):
        if abs(y[k]) > abs(peak):
            peak = y[k]
        s = 1 if y[k] > hysteresis else (-1 if y[k] < -hysteresis else 0)
        if s and s != state:
            if state:
                j = k
                while j > 0 and np.sign(y[j - 1]) == s:
                    j -= 1
                j = max(j, 1)
                crossings.append(t[j - 1] + (t[j] - t[j - 1]) * (-y[j - 1]) / (y[j] - y[j - 1]))
                peaks.append(abs(peak))
                peak = 0.0
            state = s
    first = crossings[:7]
    return 2 * (first[-1] - first[0]) / (len(first) - 1), float(np.mean(peaks[1:7]))


def independent_fit(truth, t, measured):
    """Single shooting over the whole record: x = θ(0), θ'(0), offset, ω₀², friction per J."""
    centre = float(np.median(measured))
    period, amp = crossing_period(t, measured - centre, 4 * truth["step_rad"] + 1e-3)
    w2_start = (2 * math.pi / period * (1 + amp * amp / 16)) ** 2  # T ≈ T₀ (1 + A²/16)
    dt0 = t[5] - t[0]
    start = {"viscous": [0.05], "stick_slip": [0.1], "drag": [0.05, 0.02],
             "arctan": [0.05, 0.01]}[truth["law_form"]]
    x = np.array([measured[0] - centre, (measured[5] - measured[0]) / dt0, centre, w2_start]
                 + start)
    lower = [-np.inf, -np.inf, -np.inf, 0.0] + [0.0] * len(truth["coeffs"])

    def residual(p, n):
        return simulate(truth, p[3], list(p[4:]), [p[0], p[1]], t[:n]) + p[2] - measured[:n]

    span = 3 * period
    while True:
        n = int(np.searchsorted(t, span, side="right"))
        fit = least_squares(residual, x, args=(n,), bounds=(lower, np.inf), x_scale="jac",
                            diff_step=1e-7, xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=200)
        x = fit.x
        if n >= len(t):
            break
        span *= 2
    rms = float(np.sqrt(np.mean(fit.fun ** 2)))
    return dict(theta0_rad=x[0], omega_at_0_rad_per_s=x[1], offset_rad=x[2],
                omega0_sq_per_s2=x[3], coeffs=list(x[4:]), rms_residual_rad=rms,
                evaluations=int(fit.nfev), status=int(fit.status))


# ---- generate -----------------------------------------------------------------------------------

def stem(name):
    return name.rsplit(".", 1)[0]


def wrap(x):
    w = math.remainder(x, 2 * math.pi)
    return w + 2 * math.pi if w <= -math.pi else w


def generate(workdir):
    rng = np.random.default_rng(SEED)
    os.makedirs(workdir, exist_ok=True)
    truths = {}
    for make in (arduino, as5600, quadrature, lvm):
        name, tr = make(workdir, rng)
        t_file, measured = read_back(os.path.join(workdir, name), tr)
        noise = math.sqrt(tr["gaussian_sigma_rad"] ** 2 + tr["step_rad"] ** 2 / 12)
        error = measured - (tr["theta"] + tr["offset_rad"])
        error -= 2 * math.pi * np.round(np.mean(error) / (2 * math.pi))  # the unwrapped turn
        shares = energy_shares(tr, tr["omega0_sq_per_s2"], tr["coeffs"], tr["y0"],
                               float(tr["t"][-1]))
        fit = independent_fit(tr, t_file, measured)
        w2 = tr["omega0_sq_per_s2"]
        out = {
            "file": name, "options": tr["options"], "expected_law": tr["expected_law"],
            "omega0_sq_per_s2": w2, "friction_per_J": tr["friction_per_J"],
            "truth_convention": tr["truth_convention"], "energy_loss_share": shares,
            "angle_noise_rad": noise, "angle_noise_rad_in_file": float(np.std(error)),
            "gaussian_sigma_rad": tr["gaussian_sigma_rad"], "step_rad": tr["step_rad"],
            "offset_rad": wrap(tr["offset_rad"]), "theta_at_0_rad": tr["y0"][0],
            "omega_at_0_rad_per_s": tr["y0"][1], "samples": len(t_file),
            "duration_s": float(t_file[-1]),
            "final_amplitude_rad": float(np.max(np.abs(tr["theta"][-int(len(t_file) / 20):]))),
            "independent_omega0_sq_per_s2": fit["omega0_sq_per_s2"],
            "independent_fit": fit,
        }
        with open(os.path.join(workdir, stem(name) + ".truth.json"), "w") as f:
            json.dump(out, f, indent=2)
        truths[name] = out
        rel = (fit["omega0_sq_per_s2"] - w2) / w2
        print(f"{name}: {len(t_file)} samples, {t_file[-1]:.1f} s, truth omega0^2 {w2:.6g} 1/s^2, "
              f"independent fit {fit['omega0_sq_per_s2']:.6g} ({100 * rel:+.4f} %), friction "
              + ", ".join(f"{k} {v:.5g} (fit {fv:.5g})" for (k, v), fv in
                          zip(tr["friction_per_J"].items(), fit["coeffs"]))
              + f"; rms {fit['rms_residual_rad']:.3g} rad, noise {noise:.3g} rad; energy shares "
              + ", ".join(f"{k} {100 * v:.0f} %" for k, v in shares.items()))
    return truths


# ---- check --------------------------------------------------------------------------------------

def check(magpend, workdir, truths):
    failures, table = [], []
    for name, tr in truths.items():
        cmd = [magpend, "identify", os.path.join(workdir, name)] + tr["options"] + [
            "--json", "--out", os.path.join(workdir, stem(name) + ".out")]
        print("$ " + " ".join(f"'{c}'" if " " in c or "#" in c else c for c in cmd))
        try:
            run = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        except subprocess.TimeoutExpired:
            failures.append(f"{name}: magpend identify ran over 600 s")
            continue
        if run.returncode != 0:
            failures.append(f"{name}: magpend identify exited {run.returncode}: "
                            f"{run.stderr.strip()[-400:]}")
        try:
            got = json.loads(run.stdout)
            law, w2 = got["chosen_law"], float(got["omega0_sq_per_s2"]["value"])
            rms, noise = float(got["rms_residual_rad"]), float(got["noise_rad"])
            params = got["parameters"]
        except (ValueError, KeyError, TypeError) as e:
            failures.append(f"{name}: no usable JSON on stdout ({type(e).__name__}: {e})")
            continue
        true_w2, ind_w2, true_noise = (tr["omega0_sq_per_s2"], tr["independent_omega0_sq_per_s2"],
                                       tr["angle_noise_rad"])
        e_truth, e_ind = (w2 - true_w2) / true_w2, (w2 - ind_w2) / ind_w2
        table.append(f"{name:26s} {law + ' / ' + tr['expected_law']:44s} {100 * e_truth:+9.4f} "
                     f"{100 * e_ind:+9.4f} {rms / true_noise:8.3f} {noise / true_noise:8.3f}")
        print(f"{name}: chosen {law}, runner-up {got.get('runner_up_law')}, delta "
              f"{got.get('criterion')} {got.get('delta_bic')}")
        for k, v in params.items():
            true = tr["friction_per_J"].get(k, true_w2 if k == "omega0_sq_per_s2" else None)
            if isinstance(v, dict) and true is not None and v.get("value") is not None:
                print(f"  {k:24s} {v['value']:.6g}  truth {true:.6g} "
                      f"({100 * (v['value'] - true) / true:+.3f} %)  95 % {v.get('ci95')}")
            else:
                print(f"  {k:24s} {v.get('value') if isinstance(v, dict) else v}")
        for entry in got.get("laws", []):
            if isinstance(entry, dict):
                print(f"  law {entry.get('law')}: ok {entry.get('ok')}, BIC {entry.get('bic')}, "
                      f"residual/noise {entry.get('residual_to_noise')} {entry.get('problems')}")
        if got.get("ok") is not True:
            failures.append(f"{name}: ok is {got.get('ok')}")
        if law != tr["expected_law"]:
            failures.append(f"{name}: chose '{law}', the truth is '{tr['expected_law']}'")
        if not abs(e_truth) <= TOLERANCE:
            failures.append(f"{name}: omega0^2 {w2:.6g} is {100 * e_truth:+.3f} % off the truth "
                            f"{true_w2:.6g}")
        if not abs(e_ind) <= TOLERANCE:
            failures.append(f"{name}: omega0^2 {w2:.6g} is {100 * e_ind:+.3f} % off the "
                            f"independent fit's {ind_w2:.6g}")
        if not rms <= RESIDUAL_LIMIT * true_noise:
            failures.append(f"{name}: rms residual {rms:.3g} rad is {rms / true_noise:.2f} x the "
                            f"file's noise {true_noise:.3g} rad (limit {RESIDUAL_LIMIT})")
        for k, v in params.items():
            if isinstance(v, dict) and v.get("at_bound"):
                failures.append(f"{name}: parameter {k} of '{law}' is at a bound "
                                f"({v.get('value')})")
    print(f"{'case':26s} {'law chosen / expected':44s} {'w0^2 %':>9s} {'vs ind %':>9s} "
          f"{'rms/σ':>8s} {'σ̂/σ':>8s}")
    for row in table:
        print(row)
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
