"""A digital gyro's recording from numpy arrays (issue 21, item 6): the gyro in its own deg/s
beside the analog pot. The same simulated swing is given twice, the gyro in V and as
(V - a) / b, and every number of the second must be the first's through that map, under names
that say deg/s, never V; what a digital recording cannot mean is refused, naming the argument."""
import math

import numpy as np
import pytest

import gyrorig

OFFSET_V, V_PER_DPS = 1.35, 0.002  # the map from V to the gyro's deg/s


def pair(trial, **extra):
    """The trial's swing as an analog and as a digital recording, with the trial's own pot line."""
    cal = gyrorig.calibrate(trial)
    pot = cal.to_dict()["potentiometer"]
    rec = trial.recording
    volts = {name: np.array(rec[name + "_V"]) for name in cal.gyros}
    common = dict(t_s=rec["t_s"], pot_V=rec["pot_V"], rest_periods=[(0.0, 4.0)],
                  pot_slope_V_per_deg=pot["slope_V_per_deg"], pot_offset_V=pot["offset_V"])
    analog = gyrorig.Recording(gyros=volts, **common)
    dps = {name: (v - OFFSET_V) / V_PER_DPS for name, v in volts.items()}
    digital = gyrorig.Recording(gyros_dps=dps, **common, **extra)
    return analog, digital


def volt_keys(j, at=""):
    """Every key under j with a V token: a unit a digital gyro's number does not have."""
    found = []
    if isinstance(j, list):
        for e in j:
            found += volt_keys(e, at + "[]")
    if isinstance(j, dict):
        for key, value in j.items():
            tokens = key.split("_")
            if any(t in ("V", "V2", "Vs") for t in tokens) or (key == "unit" and value == "V"):
                found.append(at + "." + key)
            found += volt_keys(value, at + "." + key)
    return found


def test_a_digital_gyros_numbers_are_the_analog_ones_through_its_scale(paper_trial):
    analog, digital = pair(paper_trial)
    assert "deg/s" in repr(digital)
    a = gyrorig.calibrate(analog, bootstrap_replicates=100, seed=7)
    b = gyrorig.calibrate(digital, bootstrap_replicates=100, seed=7)
    for name, ga in a.gyros.items():
        gb = b[name]
        assert (ga.output_unit, gb.output_unit) == ("V", "dps")
        assert gb.scale_unit == "(deg/s)/(deg/s)" and "(deg/s)/(deg/s)" in repr(gb)
        # Every estimator is linear in the gyro's output and the bootstrap draws the same
        # resamples (same seed), so the map is exact up to float rounding of (V - a) / b
        # (1e-13 measured by the command line's twin test); the anharmonic fit steps its
        # parameters by fixed amounts, so it stops elsewhere inside its tolerance (3.5e-10 of
        # Kc, 3.3e-8 of its standard error measured there).
        for method in ga.methods:
            ea, eb = getattr(ga, method), getattr(gb, method)
            if math.isnan(ea.value):
                assert math.isnan(eb.value), method
                continue
            loose = method == "anharmonic"
            for k, tol in (("value", 1e-8 if loose else 1e-9),
                           ("std_error", 1e-6 if loose else 1e-9)):
                want = getattr(ea, k) / V_PER_DPS
                assert getattr(eb, k) == pytest.approx(want, rel=tol), (name, method, k)
        zb = gb.zero_bias_dps
        assert zb.value == pytest.approx((ga.zero_bias_V.value - OFFSET_V) / V_PER_DPS, abs=1e-9)
        assert zb.std_error == pytest.approx(ga.zero_bias_V.std_error / V_PER_DPS, rel=1e-9)
        assert gb.delay_s == pytest.approx(ga.delay_s, abs=1e-12)
        # The name in the other unit is absent, not a number in the wrong unit.
        assert not hasattr(gb, "zero_bias_V") and not hasattr(ga, "zero_bias_dps")
        with pytest.raises(AttributeError, match="zero_bias_dps"):
            gb.zero_bias_V
    j = b.to_dict()
    assert j["output_unit"] == "dps" and "output_unit" not in a.to_dict()
    for name in a.gyros:
        assert volt_keys(j["gyros"][name]) == []
        assert "scale_dps_per_dps" in j["gyros"][name]
        assert j["gyros"][name]["scale_dps_per_dps"]["least_squares"]["value"] == \
            b[name].least_squares.value


def test_a_digital_gyros_step_reaches_its_budget(paper_trial):
    _, unknown = pair(paper_trial)
    _, stepped = pair(paper_trial, gyro_lsb_dps=0.05)
    lines = {}
    for key, rec in (("unknown", unknown), ("stepped", stepped)):
        j = gyrorig.calibrate(rec, bootstrap_replicates=100).to_dict()
        budget = next(iter(j["gyros"].values()))["uncertainty_budget"]
        lines[key] = {ln["source"]: ln for ln in budget["lines"]}
    # The gyro's quantisation line is its step / sqrt(12) when the step is given, 0 when not.
    stepped, unknown = lines["stepped"]["gyro_quantisation"], lines["unknown"]["gyro_quantisation"]
    assert stepped["unit"] == "deg/s"
    assert stepped["standard_uncertainty"] == pytest.approx(0.05 / math.sqrt(12), rel=1e-12)
    assert unknown["standard_uncertainty"] == 0.0
    assert stepped["contribution_dps_per_dps"] > 0.0


def digital_args(trial):
    rec = trial.recording
    g = (np.array(rec["idg300_gyro_y_V"]) - OFFSET_V) / V_PER_DPS
    return dict(t_s=rec["t_s"], pot_V=rec["pot_V"], gyros_dps={"lab_gyro_y": g},
                rest_periods=[(0.0, 4.0)], pot_slope_V_per_deg=0.0123, pot_offset_V=1.65)


@pytest.mark.parametrize("change, key", [
    ({"gyros": {"g": [1.0]}}, "Recording(gyros_dps)"),
    ({"gyros_dps": None}, "Recording(gyros)"),
    ({"gyros_dps": {}}, "Recording(gyros_dps)"),
    ({"nominal_scale_V_per_dps": 0.002}, "Recording(nominal_scale_V_per_dps)"),
    ({"nominal_zero_rate_V": 1.5}, "Recording(nominal_zero_rate_V)"),
    ({"gyro_lsb_dps": -1.0}, "Recording(gyro_lsb_dps)"),
    ({"gyro_lsb_dps": math.inf}, "Recording(gyro_lsb_dps)"),
])
def test_what_a_digital_recording_cannot_mean_is_refused(paper_trial, change, key):
    a = digital_args(paper_trial)
    a.update(change)
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.Recording(**a)
    assert e.value.key == key


def test_an_analog_gyro_has_no_digital_step(paper_trial):
    a = digital_args(paper_trial)
    a["gyros"] = {"g": a.pop("gyros_dps")["lab_gyro_y"] * V_PER_DPS + OFFSET_V}
    a["gyro_lsb_dps"] = 0.01
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.Recording(**a)
    assert e.value.key == "Recording(gyro_lsb_dps)"


def test_a_nan_in_a_digital_gyro_names_its_sample(paper_trial):
    a = digital_args(paper_trial)
    a["gyros_dps"]["lab_gyro_y"][10] = np.nan
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.Recording(**a)
    assert e.value.key == "Recording(gyros_dps[lab_gyro_y])"
    assert "element 10" in str(e.value)
