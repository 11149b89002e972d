#!/bin/sh
# A stepped-sine log written by independent code (Python: its own protocol timing, a response known
# in closed form locked to a current that lags the protocol by 0.3 rad, floored encoder counts) is
# read through `logs:` as a user's log: each visit's f/2 amplitude, class, current lag and the
# hysteresis designed into it come back; the rig's own log read back through `logs:` gives the rig
# experiment's numbers exactly; a log shorter than the protocol is refused (exit 2).
#   stepped_sine_from_logs.sh MAGPEND SOURCE_DIR WORK_DIR
set -eu
bin=$1
src=$2
out=$3
rm -rf "$out"
mkdir -p "$out/specs"
python3 - "$out/specs/sweep.csv" "$out/specs/short.csv" <<'PY'
import math, sys
# The protocol of the spec below, computed here on its own: frequencies 1, 1.5, 2 Hz up and
# 1.5, 1 Hz down, each held 2 s, then read over 8 periods from the first phase zero.
freqs = [1.0, 1.5, 2.0, 1.5, 1.0]
amps = [0.2, 0.6, 0.9, 0.7, 0.3]  # f/2 amplitude per visit: levels 1 and 1.5 Hz differ
starts, t, phase = [], 0.0, 0.0
for f in freqs:
    starts.append((t, phase, f))
    w = 2 * math.pi * f
    zero = math.ceil((phase + w * 2.0) / (2 * math.pi) - 1e-12) * 2 * math.pi
    read = t + (zero - phase) / w
    t = read + 8 / f
    phase = zero + 2 * math.pi * 8
duration = t
lag, q = 0.3, 2 * math.pi / 4000
def visit(tt):
    k = 0
    while k + 1 < len(starts) and starts[k + 1][0] <= tt:
        k += 1
    return k
def write(path, end):
    with open(path, "w") as fh:
        fh.write("# magpend-log: 1\n# encoder_counts_per_rev: 4000\n# sample_rate_hz: 1000\n"
                 "# drive: recorded\nt_s,encoder_counts,i1_A,i2_A\n")
        n = 0
        while n / 1000 <= end:
            tt = n / 1000
            k = visit(tt)
            t0, p0, f = starts[k]
            ph = p0 + 2 * math.pi * f * (tt - t0) - lag
            th = amps[k] * math.sin(ph / 2) + 0.1 * math.cos(ph)
            fh.write("%.6f,%d,%.6f,%.6f\n" % (tt, math.floor(th / q), math.sin(ph), math.sin(ph)))
            n += 1
write(sys.argv[1], duration + 0.05)
write(sys.argv[2], duration / 2)
PY
spec() {  # id, logs
  cat > "$out/specs/$1.yaml" <<YAML
id: $1
title: "stepped sine from a log"
model: 1
parameters: {preset: paper, alpha_rad: pi/10}
drive: {kind: sine, amplitude_1_a: 1, amplitude_2_a: 1, frequency_hz: 1, phase_rad: 0}
analysis:
  kind: stepped_sine
  from: 1
  to: 2
  count: 3
  settle_s: 2
  sample_periods: 8
  max_period: 4
  initial_state: [0.57, 5.0]
  simulate: ["1"]
  $2
YAML
}
spec independent "logs: [{file: sweep.csv}]"
spec short "logs: [{file: short.csv}]"
spec rig "rig: {seed: 5, write_lvm: false}"
spec rig_back "logs: [{experiment: rig}]"
"$bin" run -q --out "$out" --threads 1 "$out/specs/independent.yaml" "$out/specs/rig.yaml"
"$bin" run -q --out "$out" --threads 1 "$out/specs/rig_back.yaml"
status=0
"$bin" run -q --out "$out" --threads 1 "$out/specs/short.yaml" || status=$?
[ "$status" -eq 2 ] || { echo "a log shorter than the protocol: exit $status, expected 2"; exit 1; }
python3 - "$out" <<'PY'
import csv, json, sys
out = sys.argv[1]
r = json.load(open(out + "/independent/result.json"))
assert r["status"] == "ok", r.get("message")
rows = [x for x in csv.DictReader(open(out + "/independent/data/sine_steps.csv")) if x["source"] == "0"]
amps = [0.2, 0.6, 0.9, 0.7, 0.3]
assert len(rows) == 5, rows
for x, a in zip(rows, amps):
    assert abs(float(x["theta_m_rad"]) - a) < 5e-3, (x, a)
    assert abs(float(x["lag_rad"]) - 0.3) < 5e-3, x
    assert int(float(x["period_code"])) == 2, x
h = r["agreement"]["hysteresis"]["experiment"]
assert h["compared_values"] == 2 and h["values_that_differ"] == 2, h
assert h["ranges"] == [[1.0, 1.5]], h
assert r["claims"][0]["verdict"] == "not computed", r["claims"]  # 2 compared values < 5
a = json.load(open(out + "/rig/result.json"))
b = json.load(open(out + "/rig_back/result.json"))
assert a["agreement"] == b["agreement"], "the logs source gives other agreement numbers"
assert b["analysis"]["summary"]["source"] == "logs"
c = json.load(open(out + "/short/result.json"))
assert "shorter than the protocol" in c["message"], c["message"]
PY
echo "stepped sine from logs: ok"
