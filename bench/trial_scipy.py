#!/usr/bin/env python3
"""The numpy/scipy peer of one gyrorig trial (issue 23, "a trial at a tenth of a scipy script").

Usage: trial_scipy.py --out DIR [--scene YAML] [--replicates N]

What `gyrorig simulate --no-figures` + `gyrorig calibrate --no-figures` do on
scenes/paper_idg300.yaml, written as a numpy/scipy user would, vectorised (no Python loop over
samples; the loops are over the ~110 slip phases and the 9 x 5 static holds):

- the rig as a 1-DOF compound pendulum, its inertia and centre of mass from the scene's parts
  (bar, bob, board, bracket), I theta'' = -m g d sin(theta) - c theta' - k theta' |theta'|
  - T_c sign(theta'), by scipy.integrate.solve_ivp (RK45, rtol the scene's
  integrator_accuracy, 1e-7 in the paper scenes) in slip phases ended by an event where
  theta' = 0, sticking when gravity cannot break away; held 5 s at the stopper; stopped at
  the first turning point within 0.5 deg of rest; sampled at 2 kHz from the dense output;
- the sensors at 2 kHz: the potentiometer (travel, mounting offset, a bow of its linearity,
  wiper noise) through the op-amp stage (gain, offsets, noise, rails, a 200 Hz RC); the
  IDG-300's two axes (misalignment, scale, zero rate, white noise, a flicker bank of 9
  Gauss-Markov processes on a 10 ms grid, rate random walk, g-sensitivity, cubic
  nonlinearity, rails, 140 Hz RC); the ADXL330's three axes (50 Hz RC);
- the logger at 200 Hz: a 20 ppm clock, channel skew, Catmull-Rom interpolation, 12-bit ADC;
- recording.csv, truth.csv (200 Hz) and pot_static.csv written, recording.csv read back;
- the static pot calibration (5 trials x 9 angles x 2 s, the angle set by hand to 0.25 deg),
  a cubic fit, the angle by Newton on its inverse, the rate by five-point differences;
- the ZPLP (Kaiser FIR, 4/8 Hz, 60 dB: 183 taps) by scipy.signal.filtfilt on the rate and the
  gyro; ZB the mean over the rest before the release; pointwise Kc where |rate| > 20 deg/s,
  its Freedman-Diaconis histogram and grouped-data mode; least squares V = Kc w + ZB;
- a moving-block bootstrap of both (400 replicates, blocks of 365 samples, as gyrorig's
  calibration.json reports for this scene), vectorised across the replicates;
- calibration.json with those estimates and intervals.

What it does not do, so it is lighter than gyrorig's trial: Simbody (the 1-DOF reduction is
exact for this rig, bench/bench_one_dof.cpp), the IMU's full 3-D kinematics, scale and bias
temperature terms, cross-axis terms; the delay estimate and compensation, Deming, the
integrated and anharmonic forms, the residual and nonlinearity analyses, the output filter's
gain, the pendulum identification, the uncertainty budget and verdict, manifests, fsync and
atomic publishing. Its numbers are comparable (Kc within 1 % of the as-built 1.9 mV/(deg/s): 1.892
by least squares, 1.885 by the mode), not the same bytes: its noise streams and sensor
models are simpler.
"""
import argparse
import json
import os
import sys

import numpy as np
import yaml
from scipy import integrate, signal

FS_INTERNAL_HZ = 2000.0
G_M_S2 = 9.81


def mass_properties(rig):
    """Mass, centre-of-mass distance below the pivot and inertia about it, from the parts."""
    arm, bob, imu = rig["arm"], rig["bob"], rig["imu"]
    length = arm["length_m"] + arm["overhang_m"]
    m_bar = arm["density_kg_m3"] * length * arm["width_m"] * arm["thickness_m"]
    d_bar = arm["length_m"] - length / 2
    parts = [(m_bar, d_bar, m_bar * (length**2 + arm["width_m"] ** 2) / 12)]
    parts.append((bob["mass_kg"], bob["distance_m"], bob["mass_kg"] * bob["radius_m"] ** 2 / 2))
    for mass, sx, sy in ((imu["mass_kg"], imu["size_x_m"], imu["size_y_m"]),
                         (imu["bracket_mass_kg"], imu["bracket_size_x_m"], imu["bracket_size_y_m"])):
        parts.append((mass, imu["distance_m"], mass * (sx**2 + sy**2) / 12))
    m = sum(p[0] for p in parts)
    d = sum(p[0] * p[1] for p in parts) / m
    inertia = sum(p[2] + p[0] * p[1] ** 2 for p in parts)
    return m, d, inertia


def swing(scene):
    """theta, omega, alpha at 2 kHz: rest at the stopper, then slip phases to the stop rule."""
    rig, trial = scene["rig"], scene["trial"]
    m, d, inertia = mass_properties(rig)
    piv = rig["pivot"]
    mgd, c, k, tc = m * G_M_S2 * d, piv["viscous_Nms_per_rad"], piv["air_drag_Nms2_per_rad2"], piv["coulomb_Nm"]
    stop_rad = np.radians(trial["stop_amplitude_deg"])
    rtol = trial["integrator_accuracy"]
    t0, t_max = trial["rest_s"], trial["rest_s"] + trial["max_duration_s"]
    t_grid = [np.arange(0.0, t0, 1 / FS_INTERNAL_HZ)]
    th_grid, w_grid, a_grid = [np.full(t_grid[0].size, np.radians(trial["release_deg"]))], [np.zeros(t_grid[0].size)], [np.zeros(t_grid[0].size)]
    t, th = t0, np.radians(trial["release_deg"])
    while t < t_max:
        slip = -np.sign(np.sin(th))  # gravity's pull; sticks if it cannot beat T_c
        if mgd * abs(np.sin(th)) <= tc:
            break

        def rhs(_t, y, slip=slip):
            return [y[1], (-mgd * np.sin(y[0]) - c * y[1] - k * y[1] * abs(y[1]) - tc * slip) / inertia]

        def turned(_t, y, slip=slip):
            return y[1] * slip if _t > t else slip

        turned.terminal, turned.direction = True, -1
        sol = integrate.solve_ivp(rhs, (t, t_max), [th, 0.0], rtol=rtol, atol=1e-9,
                                  dense_output=True, events=turned)
        t_end = sol.t[-1]
        grid = np.arange(np.ceil(t * FS_INTERNAL_HZ), np.floor(t_end * FS_INTERNAL_HZ) + 1) / FS_INTERNAL_HZ
        grid = grid[(grid >= t) & (grid < t_end)]
        y = sol.sol(grid)
        t_grid.append(grid)
        th_grid.append(y[0])
        w_grid.append(y[1])
        a_grid.append((-mgd * np.sin(y[0]) - c * y[1] - k * y[1] * np.abs(y[1]) - tc * slip) / inertia)
        t, th = t_end, sol.y[0, -1]
        if sol.status != 1 or abs(th) < stop_rad:
            break
    return (np.concatenate(t_grid), np.concatenate(th_grid), np.concatenate(w_grid),
            np.concatenate(a_grid), d)


def rc(x, corner_Hz, fs):
    b, a = signal.butter(1, corner_Hz, fs=fs)
    return signal.lfilter(b, a, x, zi=signal.lfilter_zi(b, a) * x[0])[0]


def gauss_markov_bank(rng, n_grid, sigma, tau_min, tau_max, dt):
    """Flicker as 9 first-order Gauss-Markov processes, log-spaced in time constant."""
    out = np.zeros(n_grid)
    for tau in np.geomspace(tau_min, tau_max, 9):
        phi = np.exp(-dt / tau)
        drive = rng.standard_normal(n_grid) * sigma / 3 * np.sqrt(1 - phi * phi)
        out += signal.lfilter([1.0], [1.0, -phi], drive)
    return out


def sensors(scene, t, th, w, a, imu_d, rng):
    """The seven logged voltages at 2 kHz."""
    s = scene["sensors"]
    pot, amp, board = s["potentiometer"], s["opamp"], s["board"]
    fs, n = FS_INTERNAL_HZ, t.size
    deg = np.degrees(th)
    frac = 0.5 + (deg + pot["mounting_offset_deg"]) / pot["electrical_travel_deg"]
    frac = frac + pot["linearity_pct"] / 100 * 4 * (frac - 0.5) ** 2 * np.sign(frac - 0.5) * (frac - 0.5)
    wiper = pot["supply_V"] * frac + pot["wiper_noise_V_per_rtHz"] * np.sqrt(fs / 2) * rng.standard_normal(n)
    vin = wiper - amp["reference_V"] + amp["input_offset_V"] + amp["input_noise_V_per_rtHz"] * np.sqrt(fs / 2) * rng.standard_normal(n)
    pot_V = rc(np.clip(amp["gain"] * vin + amp["output_offset_V"], amp["rail_low_V"], amp["rail_high_V"]), 200.0, fs)
    mis = np.radians(board["gyro"]["misalignment_deg"])
    f_tan = imu_d * a + G_M_S2 * np.sin(th)
    f_rad = imu_d * w * w + G_M_S2 * np.cos(th)
    out = {"pot_V": pot_V}
    n_slow = int(t[-1] / 0.01) + 2
    t_slow = np.arange(n_slow) * 0.01
    for axis, cross in (("x", mis[2]), ("y", 1.0)):
        spec = board["gyro"]["axes"][axis]
        rate_dps = np.degrees(w) * cross
        slow = gauss_markov_bank(rng, n_slow, 0.03, 0.1, 1000.0, 0.01)
        slow += np.cumsum(rng.standard_normal(n_slow)) * 0.003 * np.sqrt(0.01)
        sensed = (rate_dps + np.interp(t, t_slow, slow) + 0.1 * f_tan / G_M_S2
                  + 0.03 * np.sqrt(fs / 2) * rng.standard_normal(n))
        sensed += 0.01 * 500.0 * (sensed / 500.0) ** 3
        v = spec.get("zero_rate_V", 1.5) + spec.get("scale_V_per_dps", 0.002) * sensed
        out[f"idg300_gyro_{axis}_V"] = rc(np.clip(v, 0.0, board["supply_V"]), 140.0, fs)
    for axis, f in (("x", f_tan), ("y", 0.0 * f_rad), ("z", f_rad)):
        spec = board["accel"]["axes"][axis]
        v = spec["zero_g_V"] + spec["scale_V_per_g"] * (f / G_M_S2 + 280e-6 * np.sqrt(fs / 2) * rng.standard_normal(n))
        out[f"idg300_accel_{axis}_V"] = rc(v, 50.0, fs)
    return out


def logger(scene, t, channels):
    """200 Hz samples at a drifting clock, each channel a little later, Catmull-Rom, 12 bits."""
    lg = scene["sensors"]["logger"]
    rate, vref, bits = lg["sample_rate_Hz"], lg["vref_V"], lg["adc_bits"]
    n_log = int(t[-1] * rate / (1 + lg["clock_drift_ppm"] * 1e-6)) - 1
    t_log = np.arange(n_log) / rate
    out = {"t_s": t_log}
    for j, (name, x) in enumerate(channels.items()):
        pos = (t_log * (1 + lg["clock_drift_ppm"] * 1e-6) + j * lg["channel_skew_s"]) * FS_INTERNAL_HZ
        i = np.clip(np.floor(pos).astype(np.int64), 1, t.size - 3)
        u = pos - i
        p0, p1, p2, p3 = x[i - 1], x[i], x[i + 1], x[i + 2]
        v = p1 + 0.5 * u * (p2 - p0 + u * (2 * p0 - 5 * p1 + 4 * p2 - p3 + u * (3 * (p1 - p2) + p3 - p0)))
        code = np.clip(np.round(v / vref * 2**bits), 0, 2**bits - 1)
        out[name] = code * vref / 2**bits
    return out


def pot_static(scene, rng):
    """Five trials over -40..40 deg: the mean and spread of the pot over each 2 s hold."""
    ps, pot, amp = scene["sensors"]["pot_static"], scene["sensors"]["potentiometer"], scene["sensors"]["opamp"]
    angles = np.arange(ps["angle_min_deg"], ps["angle_max_deg"] + 1e-9, ps["angle_step_deg"])
    rows = []
    n_hold = int(ps["hold_s"] * 200)
    for trial in range(1, ps["trials"] + 1):
        set_deg = angles + ps["angle_setting_std_deg"] * rng.standard_normal(angles.size)
        frac = 0.5 + (set_deg + pot["mounting_offset_deg"]) / pot["electrical_travel_deg"]
        v = amp["gain"] * (pot["supply_V"] * frac - amp["reference_V"] + amp["input_offset_V"]) + amp["output_offset_V"]
        held = v[:, None] + 3e-4 * rng.standard_normal((angles.size, n_hold))
        held = np.round(held / 3.3 * 4096) * 3.3 / 4096
        rows += [(trial, a, m, sd) for a, m, sd in zip(angles, held.mean(1), held.std(1))]
    return np.array(rows)


def write_csv(path, header, columns):
    np.savetxt(path, np.column_stack(columns), delimiter=",", header=",".join(header),
               comments="", fmt="%.17g")


def zplp_taps(fs, fp=4.0, fstop=8.0, att_dB=60.0):
    beta = 0.1102 * (att_dB - 8.7)
    order = int(np.ceil((att_dB - 7.95) / (2.285 * 2 * np.pi * (fstop - fp) / fs)))
    order += order % 2
    taps = signal.firwin(order + 1, (fp + fstop) / 2, window=("kaiser", beta), fs=fs)
    return taps / taps.sum()


def five_point_derivative(x, h):
    d = np.gradient(x, h, edge_order=2)
    d[2:-2] = (x[:-4] - 8 * x[1:-3] + 8 * x[3:-1] - x[4:]) / (12 * h)
    return d


def histogram_mode(kc):
    q1, med, q3 = np.percentile(kc, [25, 50, 75])
    iqr = q3 - q1
    lo, hi = max(kc.min(), med - 5 * iqr), min(kc.max(), med + 5 * iqr)
    width = 2 * iqr * kc.size ** (-1 / 3)
    bins = int(min(400, max(1, np.ceil((hi - lo) / width))))
    counts, edges = np.histogram(kc, bins=bins, range=(lo, hi))
    return grouped_mode(counts, edges[0], edges[1] - edges[0]), counts, edges


def grouped_mode(counts, lo, width):
    """The grouped-data mode of each row of counts (or of one histogram)."""
    c = np.atleast_2d(counts).astype(float)
    j = c.argmax(1)
    f0 = c[np.arange(c.shape[0]), j]
    fm = np.where(j > 0, c[np.arange(c.shape[0]), np.maximum(j - 1, 0)], 0.0)
    fp = np.where(j < c.shape[1] - 1, c[np.arange(c.shape[0]), np.minimum(j + 1, c.shape[1] - 1)], 0.0)
    den = (f0 - fm) + (f0 - fp)
    mode = lo + width * (j + np.where(den > 0, (f0 - fm) / np.where(den > 0, den, 1), 0.5))
    return mode if np.ndim(counts) > 1 else float(mode[0])


def calibrate(rec, static, replicates, rng):
    fs = 200.0
    fit = np.polyfit(static[:, 1], static[:, 2], 3)
    v_pot = rec["pot_V"]
    theta = (v_pot - fit[3]) / fit[2]
    dfit = np.polyder(fit)
    for _ in range(6):  # Newton on the cubic's inverse, every sample at once
        theta -= (np.polyval(fit, theta) - v_pot) / np.polyval(dfit, theta)
    rate = five_point_derivative(theta, 1 / fs)
    taps = zplp_taps(fs)
    rate_f = signal.filtfilt(taps, [1.0], rate, padtype="odd", padlen=3 * taps.size)
    gyro = rec["idg300_gyro_y_V"]
    gyro_f = signal.filtfilt(taps, [1.0], gyro, padtype="odd", padlen=3 * taps.size)
    rest = rec["t_s"] < 4.5
    zb = gyro[rest].mean()
    fast = np.abs(rate_f) > 20.0
    idx = np.flatnonzero(fast)
    sw = slice(max(idx[0], taps.size), min(idx[-1] + 1, rate.size - taps.size))
    w, v, used = rate_f[sw], gyro_f[sw], fast[sw]
    kc_pw = (v - zb) / np.where(used, w, 1.0)
    mode, counts, edges = histogram_mode(kc_pw[used])
    X = np.column_stack([w, np.ones_like(w)])
    (ls_slope, ls_zb), *_ = np.linalg.lstsq(X, v, rcond=None)
    # The moving-block bootstrap, every replicate at once.
    n, L = w.size, 365
    starts = rng.integers(0, n - L + 1, size=(replicates, n // L))
    take = (starts[:, :, None] + np.arange(L)).reshape(replicates, -1)
    wb, vb, ub, kb = w[take], v[take], used[take], kc_pw[take]
    wm = wb.mean(1, keepdims=True)
    ls_reps = ((wb - wm) * (vb - vb.mean(1, keepdims=True))).sum(1) / ((wb - wm) ** 2).sum(1)
    lo, width = edges[0], edges[1] - edges[0]
    pos = np.floor((kb - lo) / width)
    ok = ub & (pos >= 0) & (pos < counts.size)
    flat = (np.arange(replicates)[:, None] * counts.size + pos.astype(np.int64))[ok]
    rep_counts = np.bincount(flat, minlength=replicates * counts.size).reshape(replicates, -1)
    mode_reps = grouped_mode(rep_counts, lo, width)

    def estimate(value, reps):
        se = float(np.std(reps, ddof=1))
        return {"value": float(value), "std_error": se, "ci95": [value - 1.96 * se, value + 1.96 * se]}

    return {"format": "trial-scipy-calibration/1", "gyros": {"idg300_gyro_y": {
        "column": "idg300_gyro_y_V",
        "bootstrap": {"replicates": replicates, "block_length_samples": L},
        "zero_bias_V": {"value": float(zb), "n_samples": int(rest.sum())},
        "histogram": {"counts": counts.tolist(), "edges_V_per_dps": edges.tolist(),
                      "mode_V_per_dps": mode, "samples": int(used.sum())},
        "scale_V_per_dps": {"histogram_mode": estimate(mode, mode_reps),
                            "least_squares": {**estimate(ls_slope, ls_reps), "zero_bias_V": float(ls_zb)}},
    }}, "pot_fit": {"coefficients_V_per_deg_k": fit[::-1].tolist()}}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="output folder (made if absent)")
    ap.add_argument("--scene", default=os.path.join(here, "..", "scenes", "paper_idg300.yaml"))
    ap.add_argument("--replicates", type=int, default=400)
    args = ap.parse_args()
    with open(args.scene, encoding="utf-8") as f:
        scene = yaml.safe_load(f)
    rng = np.random.default_rng(scene.get("seed", 1))
    os.makedirs(args.out, exist_ok=True)
    t, th, w, a, imu_d = swing(scene)
    channels = sensors(scene, t, th, w, a, 0.30 if imu_d else 0.0, rng)
    rec = logger(scene, t, channels)
    names = list(rec)
    write_csv(os.path.join(args.out, "recording.csv"), names, [rec[k] for k in names])
    step = int(FS_INTERNAL_HZ / 200)
    write_csv(os.path.join(args.out, "truth.csv"), ["t_s", "theta_deg", "omega_dps", "alpha_dps2"],
              [t[::step], np.degrees(th[::step]), np.degrees(w[::step]), np.degrees(a[::step])])
    static = pot_static(scene, rng)
    write_csv(os.path.join(args.out, "pot_static.csv"), ["trial", "angle_deg", "pot_V", "pot_std_V"],
              static.T)
    # The calibration reads the files back, as `gyrorig calibrate DIR` does.
    back = np.loadtxt(os.path.join(args.out, "recording.csv"), delimiter=",", skiprows=1)
    rec = {k: back[:, j] for j, k in enumerate(names)}
    static = np.loadtxt(os.path.join(args.out, "pot_static.csv"), delimiter=",", skiprows=1)
    result = calibrate(rec, static, args.replicates, rng)
    with open(os.path.join(args.out, "calibration.json"), "w", encoding="utf-8") as f:
        json.dump(result, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
