"""The Python module's costs (docs/performance.md "From Python"): import time, a trial through
Python against the same trial in C++ (bench_trial's BM_TrialInMemory, when built), simulate
and calibrate apart, and two trials on two threads against one after the other.

PYTHONPATH=build/release/python /usr/bin/python3 bench/python_overhead.py [RUNS]"""
import os
import statistics
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

start = time.perf_counter()
import gyrorig  # noqa: E402

import_ms = (time.perf_counter() - start) * 1e3
runs = int(sys.argv[1]) if len(sys.argv) > 1 else 7


def median_ms(fn, n=runs):
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


scene = gyrorig.load_scene()
trial = gyrorig.simulate(scene)
rows = [
    ("import gyrorig (the module and its shared libraries; numpy loads at the first array)", import_ms),
    ("run_trial(scene, cache=False): physics, sensors, calibration, comparison",
     median_ms(lambda: gyrorig.run_trial(scene, cache=False))),
    ("simulate(scene, cache=False)", median_ms(lambda: gyrorig.simulate(scene, cache=False))),
    ("simulate(scene), physics cached", median_ms(lambda: gyrorig.simulate(scene))),
    ("calibrate(trial)", median_ms(lambda: gyrorig.calibrate(trial))),
    ("trial.recording (views)", median_ms(lambda: trial.recording, 50)),
    ("trial.truth (a copy in degrees)", median_ms(lambda: trial.truth, 20)),
]


def two(pool_size):
    with ThreadPoolExecutor(max_workers=pool_size) as pool:
        list(pool.map(lambda _: gyrorig.run_trial(scene, cache=False), range(2)))


rows.append(("two run_trial one after the other", median_ms(lambda: two(1), 3)))
rows.append(("two run_trial on two threads", median_ms(lambda: two(2), 3)))
# CPU seconds per wall second while two threads run: above 1 only if both compute at once,
# which they cannot while one holds the GIL (a loaded machine lowers it too).
wall0, cpu0 = time.perf_counter(), time.process_time()
two(2)
rows.append(("CPU/wall while two threads run (x1000)",
             1e3 * (time.process_time() - cpu0) / (time.perf_counter() - wall0)))

bench = os.path.join(os.path.dirname(gyrorig.__file__), "..", "bench", "bench_trial")
if os.path.exists(bench):
    out = subprocess.run([bench, "--benchmark_filter=BM_TrialInMemory$",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true",
                          "--benchmark_format=csv"], capture_output=True, text=True).stdout
    for line in out.splitlines():
        if "_median" in line:
            rows.append(("C++ BM_TrialInMemory (median of 5)", float(line.split(",")[2])))

for what, ms in rows:
    print(f"| {what} | {ms:.1f} ms |")
