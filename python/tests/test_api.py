"""The API's shape: views without copies, a user's own arrays calibrate like the trial's,
run_trial's comparison, render and sweep."""
import json
import subprocess
import sys
import os

import numpy as np
import pytest

import gyrorig


def test_recording_is_a_view_of_the_trial(paper_trial):
    rec = paper_trial.recording
    t = rec["t_s"]
    assert t.dtype == np.float64 and not t.flags.writeable
    assert t.base is not None and not t.flags.owndata
    # Two reads see the same memory: no copy is made per access.
    assert np.shares_memory(paper_trial.recording["pot_V"], rec["pot_V"])
    assert np.all(np.diff(t) > 0)


def test_user_arrays_calibrate_like_the_trial(paper_trial):
    cal = gyrorig.calibrate(paper_trial)
    params = paper_trial.truth_params
    assert "sensors" in params
    rec = paper_trial.recording
    gyros = {name: rec[name + "_V"] for name in cal.gyros}
    table = cal.to_dict()["potentiometer"] if "potentiometer" in cal.to_dict() else None
    assert table is not None
    mine = gyrorig.Recording(t_s=np.array(rec["t_s"]), pot_V=list(rec["pot_V"]), gyros=gyros,
                             rest_periods=[(0.0, 4.0)],
                             pot_slope_V_per_deg=table["slope_V_per_deg"],
                             pot_offset_V=table["offset_V"])
    assert len(mine) == len(rec["t_s"])
    lab = gyrorig.calibrate(mine, bootstrap_replicates=100)
    for name in gyros:
        a, b = lab[name].least_squares.value, cal[name].least_squares.value
        assert abs(a / b - 1) < 0.01, name
        assert lab[name].verdict == "no_datasheet"


def test_run_trial_compares_with_the_truth(paper_scene):
    r = gyrorig.run_trial(paper_scene, bootstrap_replicates=100)
    cmp = r.compare_with_truth
    assert set(cmp) == set(r.calibration.gyros)
    for name, c in cmp.items():
        ls = c["methods"]["least_squares"]
        assert ls["scale_V_per_dps"] == r.calibration[name].least_squares.value
        assert ls["error_V_per_dps"] == pytest.approx(
            ls["scale_V_per_dps"] - c["truth_scale_V_per_dps"], abs=1e-15)
        assert abs(ls["relative_error_pct"]) < 5
    assert "TrialResult" in repr(r)


def test_an_encoder_adds_its_methods_and_every_reference_at_once():
    # An encoder on the paper's rig: each method against it, and least squares over the pot and
    # the encoder at once, whose two weights are never negative, so it lies between the two.
    scene = gyrorig.load_scene(set={"sensors.encoder.lines_per_rev": 2500})
    r = gyrorig.run_trial(scene, bootstrap_replicates=100)
    for name, c in r.compare_with_truth.items():
        pot = c["methods"]["least_squares"]
        enc = c["encoder_methods"]["least_squares"]
        both = c["all_references_methods"]["least_squares"]
        lo, hi = sorted([pot["scale_V_per_dps"], enc["scale_V_per_dps"]])
        assert lo <= both["scale_V_per_dps"] <= hi, name
        width = both["ci95_hi_V_per_dps"] - both["ci95_lo_V_per_dps"]
        assert 0 < width < pot["ci95_hi_V_per_dps"] - pot["ci95_lo_V_per_dps"], name
    # A pot-only trial has no such entry.
    plain = gyrorig.run_trial(gyrorig.load_scene(), bootstrap_replicates=100)
    assert all("all_references_methods" not in c for c in plain.compare_with_truth.values())


def test_render_frames(paper_scene):
    try:
        frames = gyrorig.render(paper_scene, times_s=[5.0, 5.4])
    except RuntimeError as e:
        pytest.skip(f"no OpenGL: {e}")
    assert frames.dtype == np.uint8 and frames.ndim == 4 and frames.shape[0] == 2
    assert frames.shape[3] == 3
    assert frames.std() > 1  # something is drawn
    assert not np.array_equal(frames[0], frames[1])  # the arm moved


def test_sweep_rows(tmp_path):
    sweep = tmp_path / "cutoff.yaml"
    sweep.write_text(
        "sweep:\n  name: cutoff\n  description: two ZPLP edges\n"
        f"base: {gyrorig.default_scene_path()}\n"
        "seeds: 2\n"
        "grid:\n  calibrate.cutoff_Hz: [3, 4]\n"
        "objective: {minimize: least_squares.scale_err_pct}\n")
    rows = gyrorig.sweep(str(sweep), as_frame=False, threads=2)
    assert [r["case"] for r in rows] == [0, 1, 2, 3]
    assert [r["calibrate.cutoff_Hz"] for r in rows] == [3.0, 3.0, 4.0, 4.0]
    assert all(r["status"] == "ok" for r in rows)
    ls = [k for k in rows[0] if k.endswith("least_squares.scale_err_pct")]
    assert ls and all(abs(r[ls[0]]) < 5 for r in rows)
    try:
        import pandas  # noqa: F401
    except ImportError:
        return
    frame = gyrorig.sweep(str(sweep), threads=1)
    assert list(frame["case"]) == [0, 1, 2, 3]
    # The same numbers on one thread as on two.
    assert list(frame[ls[0]]) == [r[ls[0]] for r in rows]


def test_the_allocator_setting_is_taken_and_changes_no_number(tmp_path):
    # In a process of its own: the setting is the whole process's, as it is the command's.
    code = (
        "import gyrorig\n"
        "spec = {'sweep': {'name': 'a', 'description': 'b'},\n"
        f"        'base': {gyrorig.default_scene_path()!r}, 'seeds': 2,\n"
        "        'grid': {'sensors.board.gyro.axes.y.noise_density_dps_per_rtHz': [0.01, 0.02]}}\n"
        "before = gyrorig.sweep(spec, as_frame=False, threads=2)\n"
        "assert gyrorig.keep_freed_buffers_for_reuse() is True\n"
        "assert gyrorig.sweep(spec, as_frame=False, threads=2) == before\n"
        "print('ok')\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=os.environ, timeout=600)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "ok"


def test_sweep_from_a_dict_equals_the_file(tmp_path, monkeypatch):
    spec = {"sweep": {"name": "cutoff", "description": "two ZPLP edges"},
            "base": os.path.basename(gyrorig.default_scene_path()),
            "seeds": 1, "grid": {"calibrate.cutoff_Hz": [3, 4]}}
    # A relative base scene is under the working folder.
    monkeypatch.chdir(os.path.dirname(gyrorig.default_scene_path()))
    rows = gyrorig.sweep(spec, as_frame=False, threads=2)
    path = tmp_path / "cutoff.yaml"
    path.write_text(json.dumps(dict(spec, base=gyrorig.default_scene_path())))
    assert rows == gyrorig.sweep(str(path), as_frame=False, threads=2)
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.sweep(dict(spec, seeds=0))
    assert e.value.file == "<sweep dict>" and "seeds" in str(e.value)
    with pytest.raises(TypeError):
        gyrorig.sweep(42)

