"""bench/trial_scipy.py, the scipy peer of a trial, does the trial it claims: its files, the
columns of recording.csv, a Kc within 1 % of the paper scene's as-built 1.9 mV/(deg/s) by both
estimates, with their bootstrap intervals around them. Nothing is timed."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bench", "trial_scipy.py")
AS_BUILT_KC_V_PER_DPS = 0.0019


def interpreter():
    """This python3 if it has numpy, scipy and yaml, else Debian's (setup.sh installs them there)."""
    for py in (sys.executable, "/usr/bin/python3"):
        if os.path.exists(py) and subprocess.run([py, "-c", "import numpy, scipy, yaml"],
                                                 capture_output=True).returncode == 0:
            return py
    return None


@unittest.skipIf(interpreter() is None, "no python3 with numpy, scipy and yaml")
class TrialScipy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.dir.name, "trial")
        subprocess.run([interpreter(), SCRIPT, "--out", cls.out, "--replicates", "50"], check=True)
        with open(os.path.join(cls.out, "calibration.json"), encoding="utf-8") as f:
            cls.gyro = json.load(f)["gyros"]["idg300_gyro_y"]

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_writes_the_trial_files(self):
        self.assertEqual(sorted(os.listdir(self.out)),
                         ["calibration.json", "pot_static.csv", "recording.csv", "truth.csv"])
        with open(os.path.join(self.out, "recording.csv"), encoding="utf-8") as f:
            self.assertEqual(f.readline().strip(), "t_s,pot_V,idg300_gyro_x_V,idg300_gyro_y_V,"
                             "idg300_accel_x_V,idg300_accel_y_V,idg300_accel_z_V")
            rows = sum(1 for _ in f)
        # The swing lasts about 73 s after the 5 s rest, logged at 200 Hz.
        self.assertGreater(rows, 200 * 70)
        self.assertLess(rows, 200 * 90)

    def test_both_estimates_find_the_as_built_scale_with_their_intervals(self):
        for method in ("histogram_mode", "least_squares"):
            e = self.gyro["scale_V_per_dps"][method]
            self.assertAlmostEqual(e["value"] / AS_BUILT_KC_V_PER_DPS, 1.0, delta=0.01, msg=method)
            self.assertGreater(e["std_error"], 0.0, msg=method)
            self.assertLess(e["ci95"][0], e["value"], msg=method)
            self.assertGreater(e["ci95"][1], e["value"], msg=method)
        self.assertEqual(self.gyro["bootstrap"]["replicates"], 50)


if __name__ == "__main__":
    unittest.main()
