"""Bad input from Python raises gyrorig.InputError (a ValueError) naming the place, and never
crashes the interpreter."""
import math

import numpy as np
import pytest

import gyrorig


def test_input_error_is_a_value_error():
    assert issubclass(gyrorig.InputError, ValueError)


def test_unknown_scene_key_names_the_key():
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.load_scene(set={"rig.pivot.no_such_key": 1})
    assert e.value.key is not None and "no_such_key" in e.value.key
    assert "no_such_key" in str(e.value)


def test_scene_value_of_the_wrong_type():
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.load_scene(set={"rig.pivot.viscous_Nms_per_rad": "sticky"})
    assert e.value.key == "rig.pivot.viscous_Nms_per_rad"


def test_scene_nan_is_refused():
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.load_scene(set={"rig.pivot.viscous_Nms_per_rad": math.nan})
    assert e.value.key == "rig.pivot.viscous_Nms_per_rad"


def test_scene_file_error_has_file_and_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = open(gyrorig.default_scene_path()).read()
    bad.write_text(text + "\nnot_a_section: 1\n")
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.load_scene(str(bad))
    assert e.value.file == str(bad)
    assert e.value.line == text.count("\n") + 2
    assert e.value.key == "not_a_section"


def test_missing_scene_file():
    with pytest.raises(gyrorig.InputError):
        gyrorig.load_scene("/nonexistent/scene.yaml")


@pytest.mark.parametrize("seed", [-1, 1.5, "7", True])
def test_bad_seed(seed):
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.load_scene(seed=seed)
    assert e.value.key == "seed"


@pytest.mark.parametrize("options, key", [
    ({"cutoff_hz": 4.0}, "calibrate(cutoff_hz)"),
    ({"cutoff_Hz": -1.0}, "calibrate(cutoff_Hz)"),
    ({"cutoff_Hz": math.nan}, "calibrate(cutoff_Hz)"),
    ({"cutoff_Hz": "4"}, "calibrate(cutoff_Hz)"),
    ({"bootstrap_replicates": 3}, "calibrate(bootstrap_replicates)"),
    ({"compensate_delay": 1}, "calibrate(compensate_delay)"),
])
def test_bad_calibrate_options(paper_trial, options, key):
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.calibrate(paper_trial, **options)
    assert e.value.key == key
    assert key.split("(")[1].rstrip(")") in str(e.value)


def lab_arrays(trial):
    rec = trial.recording
    return dict(t_s=rec["t_s"], pot_V=rec["pot_V"],
                gyros={"lab_gyro_y": rec["idg300_gyro_y_V"]}, rest_periods=[(0.0, 4.0)],
                pot_slope_V_per_deg=0.0123, pot_offset_V=1.65)


def test_arrays_of_different_lengths(paper_trial):
    a = lab_arrays(paper_trial)
    a["pot_V"] = a["pot_V"][:-1]
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.Recording(**a)
    assert "one value per sample" in str(e.value)


def test_nan_in_an_array(paper_trial):
    a = lab_arrays(paper_trial)
    g = np.array(a["gyros"]["lab_gyro_y"])
    g[10] = np.nan
    a["gyros"] = {"lab_gyro_y": g}
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.Recording(**a)
    assert e.value.key == "Recording(gyros[lab_gyro_y])"
    assert "element 10" in str(e.value)


def test_wrong_types_in_a_recording(paper_trial):
    a = lab_arrays(paper_trial)
    a["pot_V"] = "volts"
    with pytest.raises(gyrorig.InputError):
        gyrorig.Recording(**a)
    a = lab_arrays(paper_trial)
    a["rest_periods"] = [(0.0,)]
    with pytest.raises(gyrorig.InputError):
        gyrorig.Recording(**a)
    with pytest.raises(gyrorig.InputError):
        gyrorig.calibrate("recording.csv")


def test_empty_recording():
    empty = gyrorig.Recording(t_s=[], pot_V=[], gyros={"g": []}, rest_periods=[(0, 1)],
                              pot_slope_V_per_deg=0.01, pot_offset_V=1.0)
    assert len(empty) == 0
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.calibrate(empty)
    assert "fewer than 3 rows" in str(e.value)


def test_interpreter_survives_and_still_works(paper_trial):
    # After every error above, the module still computes.
    assert gyrorig.calibrate(paper_trial).gyros


@pytest.mark.parametrize("drop, key", [
    ("rest_periods", "Recording(rest_periods)"),
    ("t_s", "Recording(sample_rate_Hz)"),
    ("pot_offset_V", "Recording(pot_static)"),
])
def test_a_recording_says_what_it_lacks(paper_trial, drop, key):
    a = lab_arrays(paper_trial)
    del a[drop]
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.Recording(**a)
    assert e.value.key == key


@pytest.mark.parametrize("call", [lambda: gyrorig.load_scene(123),
                                  lambda: gyrorig.simulate("scene.yaml"),
                                  lambda: gyrorig.validate(["paper.yaml"])])
def test_an_argument_of_the_wrong_python_type_is_a_type_error(call):
    with pytest.raises(TypeError) as e:
        call()
    assert "The following argument types are supported" in str(e.value)



def test_render_refuses_more_frames_than_memory_before_allocating():
    # 100 000 frames of 640 x 480 are 85.8 GiB: an InputError naming the key, not numpy's
    # MemoryError, and at once (nothing is simulated or allocated first).
    scene = gyrorig.load_scene()
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.render(scene, times_s=[3.0] * 100000)
    assert e.value.key == "render(times_s)"
    assert "100000 frames of 640 x 480 x 3 bytes needs about 85.8 GiB at once" in str(e.value)
