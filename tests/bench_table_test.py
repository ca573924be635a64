"""scripts/bench_table.py on made-up results: each figure beside its target, a ratio only of
figures of the same run, a line naming what could not be compared and why. Nothing is timed:
the figures are written here."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts", "bench_table.py")


def entry(name, family, real_ms, cpu_ms, **counters):
    e = {"name": name, "run_name": name, "run_type": "iteration", "family_index": family,
         "repetitions": 1, "real_time": real_ms, "cpu_time": cpu_ms, "time_unit": "ms"}
    e.update(counters)
    return e


BENCHES = {
    "bench_sweep": [
        entry("BM_SensorOnlySweep/1/iterations:1/real_time", 0, 7000, 7000, cases_per_s=28.0),
        entry("BM_SensorOnlySweep/2/iterations:1/real_time", 0, 2000, 2000, cases_per_s=100.0,
              cpu_ms_per_case=25.0),
        entry("BM_RigSweep/2/iterations:1/real_time", 1, 4000, 4000, cases_per_s=12.5,
              cpu_ms_per_case=160.0),
    ],
    # BM_Swing60s/7 alone (family 0), then again inside its range (family 1) at another time.
    "bench_sim": [entry("BM_Swing60s/7", 0, 130, 120), entry("BM_Swing60s/7", 1, 999, 999)],
    "bench_one_dof": [entry("BM_OneDofRk4", 0, 13, 12)],
    "bench_trial": [entry("BM_TrialInMemory", 0, 160, 158)],
}
PROCESS = {"sweep_ms": "1600", "sweep_cases": "80", "render_ms": "2000", "render_frames": "300",
           "trial_ms": "200", "scipy_ms": "2500", "campaign_ms": "12500"}


class BenchTable(unittest.TestCase):
    def run_table(self, benches=None, process=None, raw_process=None):
        with tempfile.TemporaryDirectory() as d:
            for name, entries in (BENCHES if benches is None else benches).items():
                with open(os.path.join(d, name + ".json"), "w", encoding="utf-8") as f:
                    json.dump({"context": {}, "benchmarks": entries}, f)
            text = raw_process
            if text is None:
                text = "".join(f"{k} {v}\n" for k, v in (PROCESS if process is None else process).items())
            with open(os.path.join(d, "process.txt"), "w", encoding="utf-8") as f:
                f.write(text)
            r = subprocess.run([sys.executable, SCRIPT, d], capture_output=True, text=True)
        return r

    def row(self, out, label):
        rows = [line for line in out.splitlines() if line.startswith(f"| {label}")]
        self.assertEqual(len(rows), 1, out)
        return [cell.strip() for cell in rows[0].strip("|").split("|")]

    def test_every_figure_beside_its_target(self):
        r = self.run_table()
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.row(r.stdout, "sweep, whole process")[1:5],
                         ["50 cases/s", ">= 40 cases/s", "1.25", "meets"])
        self.assertEqual(self.row(r.stdout, "sweep, in-process engine")[1:6],
                         ["100 cases/s", ">= 80 cases/s", "1.25", "meets",
                          "25.0 ms of CPU a case: 80 cases/s on 2 idle cores"])
        self.assertEqual(self.row(r.stdout, "rig sweep")[1:6],
                         ["12.5 cases/s", ">= 20 cases/s", "0.62", "MISSES",
                          "160.0 ms of CPU a case: 12 cases/s on 2 idle cores"])
        # CPU time over CPU time, the first BM_Swing60s/7 only: 120 / 12.
        self.assertEqual(self.row(r.stdout, "physics against its 1-DOF limit")[1:5],
                         ["10 x", "<= 5 x", "2.00", "MISSES"])
        self.assertEqual(self.row(r.stdout, "a trial (simulate + calibrate) against a scipy")[1:5],
                         ["0.08 x", "<= 0.1 x", "0.80", "meets"])
        self.assertEqual(self.row(r.stdout, "a trial as two processes")[1:5],
                         ["1.25 x", "<= 1.5 x", "0.83", "meets"])
        self.assertEqual(self.row(r.stdout, "render, whole process")[1:5],
                         ["150 frames/s", ">= 100 frames/s", "1.50", "meets"])
        self.assertEqual(self.row(r.stdout, "campaign of 6 mountings")[1:6],
                         ["12.5 s", "<= 10 s", "1.25", "MISSES",
                          "18 trials of 250 s at 2000 Hz in 12.50 s"])
        self.assertNotIn("cannot compare", r.stdout)
        self.assertRegex(r.stdout, r"machine: \d+ cores \(nproc\), .*, load average ")

    def test_an_absent_peer_is_named_with_its_reason(self):
        process = dict(PROCESS)
        del process["scipy_ms"]
        process["scipy_missing"] = "the repository has no scipy script of the trial (bench/trial_scipy.py)"
        benches = {k: v for k, v in BENCHES.items() if k != "bench_one_dof"}
        r = self.run_table(benches=benches, process=process)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("cannot compare a trial (simulate + calibrate) against a scipy script: the "
                      "repository has no scipy script of the trial (bench/trial_scipy.py)", r.stdout)
        self.assertIn("cannot compare physics against its 1-DOF limit (60 s swing, CPU): "
                      "bench_one_dof did not run", r.stdout)
        self.assertNotIn("| physics", r.stdout)
        self.assertIn("| sweep, whole process", r.stdout)

    def test_a_filtered_benchmark_is_named(self):
        benches = dict(BENCHES)
        benches["bench_sweep"] = [BENCHES["bench_sweep"][0]]
        r = self.run_table(benches=benches)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("cannot compare rig sweep, in-process (physics per case, 2 threads): "
                      "bench_sweep has no BM_RigSweep/2", r.stdout)

    def test_aggregates_only_give_their_median(self):
        med = entry("BM_OneDofRk4_median", 0, 24, 24)
        med.update(run_name="BM_OneDofRk4", run_type="aggregate", aggregate_name="median")
        mean = dict(med, aggregate_name="mean", cpu_time=1000)
        benches = dict(BENCHES, bench_one_dof=[mean, med])
        r = self.run_table(benches=benches)
        self.assertEqual(self.row(r.stdout, "physics against")[1], "5 x")

    def test_a_broken_results_file_is_refused_naming_file_and_line(self):
        r = self.run_table(raw_process="sweep_ms 1600\nsweep_ms 1700\n")
        self.assertEqual(r.returncode, 2)
        self.assertRegex(r.stderr, r"process\.txt:2: sweep_ms given twice")
        self.assertEqual(r.stdout, "")
        r = self.run_table(raw_process="sweep_ms\n")
        self.assertEqual(r.returncode, 2)
        self.assertRegex(r.stderr, r"process\.txt:1: expected `key value`")

    def test_a_non_finite_or_zero_figure_is_not_compared(self):
        r = self.run_table(process=dict(PROCESS, render_ms="nan", sweep_ms="0"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("cannot compare render, whole process, 640x480 frames: process.txt's "
                      "render_ms is nan", r.stdout)
        self.assertIn("cannot compare sweep, whole process with figures and report: process.txt's "
                      "sweep_ms is 0", r.stdout)


if __name__ == "__main__":
    unittest.main()
