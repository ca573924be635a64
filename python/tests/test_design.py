"""gyrorig.design: what design.json holds, from a path or a dict, the same as the command
writes, and bad input refused with its file, line and key."""
import json
import subprocess

import pytest

import gyrorig


def quick_design():
    # A 20 s swing with 50 bootstrap replicates: a prediction in tens of milliseconds.
    return {
        "design": {"name": "quick"},
        "base": gyrorig.default_scene_path(),
        "set": {"trial.max_duration_s": 20, "calibrate.bootstrap_replicates": 50},
        "variables": {"sensors.pot_static.trials": {"min": 3, "max": 12, "integer": True}},
        "objective": {"minimize": "combined_uncertainty_pct"},
        "search": {"global": {"algorithm": "GN_DIRECT_L", "evaluations": 6},
                   "local": {"algorithm": "LN_NELDERMEAD", "evaluations": 4}},
        "confirm": {"top": 2, "seeds": 4},
    }


def test_design_equals_the_commands_design_json(cli, tmp_path):
    spec = quick_design()
    path = tmp_path / "d.yaml"
    path.write_text(json.dumps(spec))  # JSON is YAML
    subprocess.run([cli, "design", str(path), "--out", str(tmp_path / "out"), "--no-figures"],
                   check=True, capture_output=True)
    written = json.loads((tmp_path / "out" / "design.json").read_text())
    assert gyrorig.design(str(path)) == written
    assert gyrorig.design(spec, threads=1) == written
    assert written["optimum"]["variables"] == {"sensors.pot_static.trials": "12"}


def test_design_refuses_an_algorithm_nlopt_does_not_have():
    spec = quick_design()
    spec["search"]["global"]["algorithm"] = "GN_NOT_THERE"
    with pytest.raises(gyrorig.InputError, match=r"<design dict>:\d+: search.global.algorithm: "
                                                  r"'GN_NOT_THERE' is not an NLopt algorithm"):
        gyrorig.design(spec)
    with pytest.raises(TypeError, match="a path or a dict"):
        gyrorig.design(3)
