"""The module gives the command line's numbers for the same scene and seed, to the last digit
the command line writes (it writes shortest round-trip numbers, so float(text) is the very
double it had)."""
import csv
import json
import subprocess

import numpy as np
import pytest

import gyrorig

SEED = 7
OVERRIDE = "rig.pivot.viscous_Nms_per_rad=0.0001"


@pytest.fixture(scope="module")
def cli_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "trial"
    scene = gyrorig.default_scene_path()
    subprocess.run([cli, "simulate", scene, "--out", str(out), "--seed", str(SEED), "--set", OVERRIDE,
                    "--no-figures"], check=True, capture_output=True)
    subprocess.run([cli, "calibrate", str(out), "--no-figures", "--quiet"], check=True,
                   capture_output=True)
    return out


@pytest.fixture(scope="module")
def py_trial():
    key, value = OVERRIDE.split("=")
    scene = gyrorig.load_scene(set={key: float(value)}, seed=SEED)
    return gyrorig.simulate(scene)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_recording_equals_recording_csv(cli_run, py_trial):
    header, rows = read_csv(cli_run / "recording.csv")
    rec = py_trial.recording
    assert list(rec) == header
    assert len(rows) == len(rec["t_s"]) > 1000
    for j, name in enumerate(header):
        written = np.array([float(r[j]) for r in rows])
        # Exact: shortest round-trip text parses back to the same double.
        assert np.array_equal(written, rec[name]), name


def test_calibration_equals_calibration_json(cli_run, py_trial):
    with open(cli_run / "calibration.json") as f:
        written = json.load(f)
    assert written.pop("figures") == []
    got = gyrorig.calibrate(py_trial).to_dict()
    assert got == written
    # And the attributes say what the dict says.
    cal = gyrorig.calibrate(py_trial)
    for name, g in written["gyros"].items():
        assert cal[name].least_squares.value == g["scale_V_per_dps"]["least_squares"]["value"]


def test_truth_params_equal_truth_json(cli_run, py_trial):
    with open(cli_run / "truth.json") as f:
        written = json.load(f)
    assert py_trial.truth_params == written
    constants = py_trial.constants
    assert constants and all(constants[k] == written[k] for k in constants)


def test_truth_equals_truth_csv_to_its_ten_digits(cli_run, py_trial):
    header, rows = read_csv(cli_run / "truth.csv")
    truth = py_trial.truth
    assert list(truth) == header
    for j, name in enumerate(header):
        written = np.array([float(r[j]) for r in rows])
        # truth.csv holds 10 significant digits (docs/formats.md); the module full precision.
        text = np.array([float(f"{v:.10g}") for v in truth[name]])
        assert np.array_equal(written, text), name
