"""docs/python.md's code, run as written (its ```python blocks, in order, as one script, with
matplotlib's Agg backend), and the numbers it prints checked."""
import contextlib
import io
import os
import re

import numpy as np

DOC = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "python.md")


def code_blocks(text):
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def test_walkthrough_runs_and_its_numbers_hold(tmp_path, monkeypatch):
    blocks = code_blocks(open(DOC).read())
    assert len(blocks) >= 5
    monkeypatch.chdir(tmp_path)
    names = {}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        for block in blocks:
            exec(compile(block, DOC, "exec"), names)
    printed = out.getvalue()
    # Simulated: the paper rig's logger rate and a swing of tens of degrees per second.
    assert names["trial"].sample_rate_Hz > 0
    assert 0.5 < names["trial"].constants["omega_n_rad_s"] < 20
    # One seed's least-squares Kc within 2 % of the as-built truth.
    assert abs(names["kc_error_pct"]) < 2.0
    # Fifty seeds: unbiased within a few tenths of a percent, and the 95 % intervals cover
    # the truth about as often as they should.
    errors = names["errors_pct"]
    assert errors.shape == (50,) and len(set(errors)) == 50
    assert abs(errors.mean()) < 0.5 and errors.std(ddof=1) < 1.0
    assert sum(names["covered"]) >= 40
    assert "50 seeds: Kc error" in printed and "InputError at rig.pivot" in printed
    # The user's-arrays calibration agrees with the trial's.
    lab_kc = re.search(r"GyroCalibration lab_gyro_y: Kc = ([0-9.e+-]+)", printed)
    assert lab_kc and abs(float(lab_kc.group(1)) / names["g"].least_squares.value - 1) < 0.01
    # The digital gyro's Kc is the analog one through the map (linear estimators, same seed:
    # equal to float rounding), and its ZB is in deg/s.
    d = names["d"]
    assert d.output_unit == "dps" and not hasattr(d, "zero_bias_V")
    assert abs(d.least_squares.value * 0.002 / float(lab_kc.group(1)) - 1) < 1e-9
    assert "(deg/s)/(deg/s), ZB = " in printed
    # The figures exist and show something.
    import matplotlib.image
    for png in ["python_theta_gyro.png", "python_kc_error_hist.png"]:
        image = matplotlib.image.imread(tmp_path / png)
        assert image.shape[0] > 300 and np.std(image) > 0.05, png
    if os.environ.get("GYRORIG_DOC_FIGURES"):  # regenerate docs/figures/ from this run
        import shutil
        for png in ["python_theta_gyro.png", "python_kc_error_hist.png"]:
            shutil.copy(tmp_path / png, os.environ["GYRORIG_DOC_FIGURES"])
