"""Shared fixtures: the module from the build tree (PYTHONPATH, set by ctest) and the
command line (GYRORIG_CLI), so the tests compare the two on the same scene and seed."""
import os
import shutil

import pytest

import gyrorig


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GYRORIG_CLI") or shutil.which("gyrorig")
    if not path:
        pytest.skip("the gyrorig command is not built (set GYRORIG_CLI)")
    return path


@pytest.fixture(scope="session")
def paper_scene():
    return gyrorig.load_scene()


@pytest.fixture(scope="session")
def paper_trial(paper_scene):
    return gyrorig.simulate(paper_scene)
