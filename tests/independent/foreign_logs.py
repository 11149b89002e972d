#!/usr/bin/env python3
"""Logs as other software writes them, from a known truth, without magpend's code.

A damped pendulum (theta'' = -w0^2 sin(theta) - c theta', w0 = 2 pi rad/s, c = 0.3 /s, theta(0)
= 0.6 rad) is integrated here by a classical Runge-Kutta method (0.5 ms steps; every sample time
is a whole number of milliseconds, so every sample falls on a step), then written as:

  arduino_as5600.txt   an Arduino's serial output captured by a terminal: boot messages and a
                       blank line before the header row "ms,raw", a firmware warning among the
                       data, millis() times (irregular, 20-38 ms apart) and the raw counts of a
                       12-bit magnetic encoder (4096 a revolution, rounded, its zero at 1234);
  daq_degrees.csv      a DAQ program's export: three lines of preamble, a quoted header row, 100 Hz,
                       the angle in degrees as a 0.1-degree sensor gives it, two current columns;
  excel_semicolon.csv  a spreadsheet's export on a German system: ';' between columns, ',' as the
                       decimal point, 200 Hz, the angle in radians of a 1000-line quadrature
                       encoder read x4 (4000 counts a revolution) printed to 6 decimals;
  no_time.txt          whitespace-separated columns without a header row or a time column (250 Hz
                       declared): the angle in degrees of a 4096-count encoder printed to 4
                       decimals, and a current;
  append.lvm           LabVIEW appending with one header only: X_Columns No, Samples 100, three
                       blocks of 100 rows under the one segment header (500 Hz);
  append_x.lvm         the same with X_Columns One, each block's X values starting again at 0;
  truncated.lvm        a segment whose header says 250 samples, cut short after 180 rows, the last
                       row without its current cells.

Each log has a truth file NAME.truth.csv: the time (s) and the angle (rad) that each data row
stands for, unquantised, in the file's own frame (the encoder's zero included). tests/io's
table_log_test.cpp and lvm_test.cpp read the logs committed beside this script
(tests/independent/foreign_logs/); the ctest test Independent.ForeignLogsAreTheGeneratorsOutput
runs this script again and compares.

  foreign_logs.py OUTDIR
"""

import math
import os
import random
import sys

W0 = 2 * math.pi
DAMPING = 0.3
THETA0 = 0.6
STEP_S = 5e-4


def pendulum(t_end_ms):
    """theta at every whole millisecond from 0 to t_end_ms (RK4, 0.5 ms steps)."""
    def f(th, om):
        return om, -W0 * W0 * math.sin(th) - DAMPING * om

    th, om = THETA0, 0.0
    out = [th]
    for _ in range(t_end_ms):
        for _ in range(2):
            k1 = f(th, om)
            k2 = f(th + 0.5 * STEP_S * k1[0], om + 0.5 * STEP_S * k1[1])
            k3 = f(th + 0.5 * STEP_S * k2[0], om + 0.5 * STEP_S * k2[1])
            k4 = f(th + STEP_S * k3[0], om + STEP_S * k3[1])
            th += STEP_S / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            om += STEP_S / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        out.append(th)
    return out


THETA = pendulum(12000)


def theta_at(ms):
    return THETA[ms]


def write(path, text, crlf=False):
    with open(path, "w", newline="") as f:
        f.write(text.replace("\n", "\r\n") if crlf else text)


def truth(path, rows):
    write(path, "t_s,theta_rad\n" + "".join(f"{t:.6f},{th:.12f}\n" for t, th in rows))


def current(t, amp, f_hz, phase):
    return amp * math.sin(2 * math.pi * f_hz * t + phase)


def arduino(out):
    rng = random.Random(34)
    n_counts, zero = 4096, 1234
    ms, t0 = 0, 5123  # millis() when logging starts
    lines = ["AS5600 magnetic encoder v1.2", "magnet detected: yes", "", "ms,raw"]
    rows = []
    for k in range(320):
        if k == 150:
            lines.append("WARN: magnet weak (AGC=128)")
        if k == 260:
            lines.append("# re-sync")
        th = zero * 2 * math.pi / n_counts + theta_at(ms)
        counts = round(th * n_counts / (2 * math.pi))
        lines.append(f"{t0 + ms},{counts}")
        rows.append(((t0 + ms) * 1e-3, th))
        ms += 20 + int(rng.random() * 19)  # 20..38 ms
    write(os.path.join(out, "arduino_as5600.txt"), "\n".join(lines) + "\n", crlf=True)
    truth(os.path.join(out, "arduino_as5600.truth.csv"), rows)


def daq(out):
    lines = ["Exported by LabLogger 2.3", "Date: 2024-03-01 14:02:11", "Rate: 100 Hz",
             '"Time [s]","Angle [deg]","Coil 1 [A]","Coil 2 [A]"']
    rows = []
    for k in range(300):
        ms = 10 * k
        t = ms * 1e-3
        deg = math.degrees(theta_at(ms))
        shown = round(deg * 10) / 10
        lines.append(f"{t:.3f},{shown:.1f},{current(t, 0.12, 0.5, 0):.4f},"
                     f"{current(t, 0.12, 0.5, 1.0):.4f}")
        rows.append((t, theta_at(ms)))
    write(os.path.join(out, "daq_degrees.csv"), "\n".join(lines) + "\n")
    truth(os.path.join(out, "daq_degrees.truth.csv"), rows)


def excel(out):
    n_counts = 4000
    lines = ["Zeit;Winkel"]
    rows = []
    for k in range(400):
        ms = 5 * k
        t = ms * 1e-3
        counts = round(theta_at(ms) * n_counts / (2 * math.pi))
        rad = counts * 2 * math.pi / n_counts
        lines.append(f"{t:.3f};{rad:.6f}".replace(".", ","))
        rows.append((t, theta_at(ms)))
    write(os.path.join(out, "excel_semicolon.csv"), "\n".join(lines) + "\n", crlf=True)
    truth(os.path.join(out, "excel_semicolon.truth.csv"), rows)


def no_time(out):
    n_counts = 4096
    lines = []
    rows = []
    for k in range(400):
        ms = 4 * k
        t = ms * 1e-3
        counts = round(theta_at(ms) * n_counts / (2 * math.pi))
        deg = counts * 360 / n_counts
        lines.append(f"  {deg:9.4f}   {current(t, 0.2, 1.0, 0):7.4f}")
        rows.append((t, theta_at(ms)))
    write(os.path.join(out, "no_time.txt"), "\n".join(lines) + "\n")
    truth(os.path.join(out, "no_time.truth.csv"), rows)


LVM_HEADER = ("LabVIEW Measurement\t\nWriter_Version\t2\nReader_Version\t2\nSeparator\tTab\n"
              "Decimal_Separator\t.\nMulti_Headings\tNo\nX_Columns\t{x}\nTime_Pref\tRelative\n"
              "Operator\tlab\nDate\t2024/03/01\nTime\t14:02:11.25\n***End_of_Header***\t\n\t\n")


def lvm_segment_header(samples, dx):
    n = str(samples)
    return ("Channels\t3\t\t\t\nSamples\t" + "\t".join([n] * 3) + "\t\n"
            "Date\t2024/03/01\t2024/03/01\t2024/03/01\t\n"
            "Time\t14:02:11.25\t14:02:11.25\t14:02:11.25\t\n"
            "Y_Unit_Label\tcounts\tA\tA\t\nX_Dimension\tTime\tTime\tTime\t\n"
            "X0\t0.0000000000000000E+0\t0.0000000000000000E+0\t0.0000000000000000E+0\t\n"
            f"Delta_X\t{dx}\t{dx}\t{dx}\t\n***End_of_Header***\t\t\t\t\n")


def lvm_counts(ms):
    return round((-3 + theta_at(ms) / (2 * math.pi)) * 4000)  # the counter's zero 3 turns away


def lvm_append(out, x_columns, name):
    dx_ms, block, blocks = 2, 100, 3
    text = LVM_HEADER.format(x=x_columns) + lvm_segment_header(block, "0.002")
    text += ("X_Value\tAngle\tI1\tI2\tComment\n" if x_columns == "No" else
             "X_Value\tAngle\tI1\tI2\tComment\n")
    rows = []
    for k in range(block * blocks):
        ms = dx_ms * k
        t = ms * 1e-3
        x = "" if x_columns == "No" else f"{(k % block) * dx_ms * 1e-3:.6f}"
        text += (f"{x}\t{lvm_counts(ms)}\t{current(t, 0.1, 2.0, 0):.5f}\t"
                 f"{current(t, 0.1, 2.0, 0.5):.5f}\n")
        rows.append((t, (-3 + theta_at(ms) / (2 * math.pi)) * 2 * math.pi))
    write(os.path.join(out, name + ".lvm"), text)
    truth(os.path.join(out, name + ".truth.csv"), rows)


def lvm_truncated(out):
    text = LVM_HEADER.format(x="One") + lvm_segment_header(250, "0.004")
    text += "X_Value\tAngle\tI1\tI2\tComment\n"
    rows = []
    for k in range(180):
        ms = 4 * k
        t = ms * 1e-3
        if k == 179:  # the write stopped inside the row
            text += f"{t:.6f}\t{lvm_counts(ms)}"
            break
        text += (f"{t:.6f}\t{lvm_counts(ms)}\t{current(t, 0.1, 2.0, 0):.5f}\t"
                 f"{current(t, 0.1, 2.0, 0.5):.5f}\n")
        rows.append((t, (-3 + theta_at(ms) / (2 * math.pi)) * 2 * math.pi))
    write(os.path.join(out, "truncated.lvm"), text)
    truth(os.path.join(out, "truncated.truth.csv"), rows)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    arduino(out)
    daq(out)
    excel(out)
    no_time(out)
    lvm_append(out, "No", "append")
    lvm_append(out, "One", "append_x")
    lvm_truncated(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
