#!/usr/bin/python3
"""A lab's own calibrator, written for gyrorig's tests of `gyrorig validate --calibrator`.

Reads only what a logger has (recording.csv, recording.json, pot_static.csv in the folder
given as the one argument) and writes calibration.json in gyrorig's layout. The method is
least squares on the integrated form, to stay clear of differentiating the noisy pot:

  the pot's static table gives the angle (a line fitted to angle_deg against pot_V);
  ZB is the mean gyro output at rest before the release;
  over the swing, the integral of (V - ZB) dt = Kc * (theta - theta_0) + c0 + c1 * t,
  c0 and c1 taking up ZB's small error (a drift that grows with t);
  the 95 % interval from batch means: the same fit in 10 consecutive blocks, the standard
  error their spread / sqrt(10), Student's t with 9 degrees of freedom.

The verdict and polarity follow the datasheet values in recording.json as gyrorig's do: in
spec when the whole interval of |Kc| lies within nominal +- tolerance, out of spec when
wholly outside, inconclusive otherwise; inverted when Kc's sign differs from the nominal's.
"""
import json
import sys

import numpy as np

T95_DOF9 = 2.2621571627409915
BLOCKS = 10
SWING_S = 40.0  # the part of the swing used, from the release


def fit_kc(t, dtheta, integral):
    a = np.column_stack([dtheta, np.ones_like(t), t])
    coef, *_ = np.linalg.lstsq(a, integral, rcond=None)
    return coef[0]


def main(folder):
    meta = json.load(open(f"{folder}/recording.json"))
    data = np.genfromtxt(f"{folder}/recording.csv", delimiter=",", names=True)
    table = np.genfromtxt(f"{folder}/pot_static.csv", delimiter=",", names=True)
    gyro = next(c for c in meta["channels"] if c["kind"] == "gyro" and c.get("calibrate"))
    pot = next(c for c in meta["channels"] if c["kind"] == "potentiometer")
    slope, offset = np.polyfit(table["pot_V"], table["angle_deg"], 1)
    t = data["t_s"]
    v = data[gyro["column"].replace(".", "_")]
    theta = offset + slope * data[pot["column"]]
    release = meta["release_t_s"]
    rest_end = meta["rest_periods"][0]["end_s"]
    zb = float(np.mean(v[t < rest_end]))
    swing = (t >= release) & (t <= release + SWING_S)
    ts, vs, ths = t[swing], v[swing], theta[swing]
    dt = np.diff(ts, prepend=ts[0])
    integral = np.cumsum((vs - zb) * dt)
    dtheta = ths - ths[0]
    kc = fit_kc(ts, dtheta, integral)
    parts = np.array_split(np.arange(ts.size), BLOCKS)
    kcs = [fit_kc(ts[p], dtheta[p], integral[p]) for p in parts]
    se = float(np.std(kcs, ddof=1) / np.sqrt(BLOCKS))
    lo, hi = kc - T95_DOF9 * se, kc + T95_DOF9 * se
    nominal = gyro["nominal_scale_V_per_dps"] * gyro.get("pivot_axis_sign", 1)
    tol = gyro["scale_tolerance_pct"] / 100.0
    band = (abs(nominal) * (1 - tol), abs(nominal) * (1 + tol))
    mag_lo, mag_hi = sorted((abs(lo), abs(hi)))
    if band[0] <= mag_lo and mag_hi <= band[1]:
        verdict = "in_spec"
    elif mag_hi < band[0] or mag_lo > band[1]:
        verdict = "out_of_spec"
    else:
        verdict = "inconclusive"
    out = {
        "format": "gyrorig-calibration/1",
        "gyros": {
            gyro["name"]: {
                "scale_V_per_dps": {
                    "least_squares": {"value": kc, "ci95": [lo, hi], "std_error": se,
                                      "uncertainty": "batch means over 10 blocks"}
                },
                "zero_bias_V": {"value": zb},
                "polarity": "normal" if (kc > 0) == (nominal > 0) else "inverted",
                "verdict": verdict,
            }
        },
    }
    with open(f"{folder}/calibration.json", "w") as f:
        json.dump(out, f, indent=1)
    print(f"least_squares.py: Kc = {kc * 1e3:.4f} mV/(deg/s) +- {T95_DOF9 * se * 1e3:.4f}",
          file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1])
