"""gyrorig.validate runs a suite as the command line does: the same pass/fail table on the
shipped paper suite, and a bad suite file refused with its file, line and key."""
import os
import subprocess

import pytest

import gyrorig


def paper_suite():
    return os.path.join(os.path.dirname(gyrorig.default_scene_path()), "suites", "paper.yaml")


def without_times(table):
    # The last line ends with the wall time, the one thing two runs do not share.
    lines = table.rstrip("\n").split("\n")
    return lines[:-1] + [lines[-1].rsplit(" (", 1)[0]]


def test_the_paper_suite_passes_with_the_command_lines_table(cli):
    outcome = gyrorig.validate(paper_suite(), threads=2)
    assert outcome["passed"] and outcome["failed_cases"] == 0
    assert [c["name"] for c in outcome["cases"]] == [
        "idg300_in_spec", "idg500_inverted", "idg300_xr_in_spec", "idg500_xr_in_spec"]
    assert all(c["verdict"] == "pass" and c["seeds"] == 20 for c in outcome["cases"])
    assert sum(len(c["criteria"]) for c in outcome["cases"]) == 30
    assert outcome["junit_xml"].startswith("<?xml")
    cli_out = subprocess.run([cli, "validate", paper_suite(), "--threads", "1"],
                             capture_output=True, text=True)
    assert cli_out.returncode == 0, cli_out.stderr
    assert without_times(outcome["table"]) == without_times(cli_out.stdout)


def test_a_failing_case_is_reported(tmp_path):
    suite = tmp_path / "s.yaml"
    suite.write_text(
        "suite: {name: t}\ncases:\n  - name: built\n"
        f"    scene: {gyrorig.default_scene_path()}\n"
        "    set: {trial.max_duration_s: 20, calibrate.bootstrap_replicates: 50}\n"
        "    seeds: 2\n    expect:\n      verdict: out_of_spec\n")
    outcome = gyrorig.validate(str(suite))
    assert not outcome["passed"]
    (case,) = outcome["cases"]
    assert case["verdict"] == "FAIL"
    (criterion,) = case["criteria"]
    assert criterion["criterion"] == "verdict" and not criterion["passed"]


def test_a_bad_suite_names_file_line_and_key(tmp_path):
    suite = tmp_path / "bad.yaml"
    suite.write_text("suite: {name: t}\ncases:\n  - name: c\n"
                     f"    scene: {gyrorig.default_scene_path()}\n"
                     "    seeds: 2\n    expect:\n      least_squares.no_such_metric: {abs_max: 1}\n")
    with pytest.raises(gyrorig.InputError) as e:
        gyrorig.validate(str(suite))
    assert e.value.file == str(suite) and e.value.line == 7
    assert "no_such_metric" in str(e.value)
    with pytest.raises(gyrorig.InputError):
        gyrorig.validate(str(suite), threads=-1)
