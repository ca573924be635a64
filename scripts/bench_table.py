#!/usr/bin/env python3
"""Issue 23's figures (and issue 21's campaign) beside their targets, from one scripts/bench.sh run.

Usage: bench_table.py RESULTS_DIR

RESULTS_DIR holds bench_<name>.json (Google Benchmark's --benchmark_out) and process.txt
(`key value` lines of the whole-process runs; `scipy_missing REASON` when the scipy peer could
not run). A ratio is only ever of two figures of the same run, since the machine's load moves
both. A figure that was not measured (a filtered benchmark, an absent peer) gets a line saying
which and why instead of a number. Exit status 2 on a results folder it cannot read.
"""
import json
import os
import statistics
import sys

# (row, how the figure is computed, target, "min" if the figure must reach the target, "max"
# if it must stay under it, unit).
ROWS = [
    ("sweep, whole process with figures and report", "sweep_process", 40.0, "min", "cases/s"),
    ("sweep, in-process engine (sensor-only, 2 threads)", "sweep_engine", 80.0, "min", "cases/s"),
    ("rig sweep, in-process (physics per case, 2 threads)", "rig_sweep", 20.0, "min", "cases/s"),
    ("physics against its 1-DOF limit (60 s swing, CPU)", "physics_ratio", 5.0, "max", "x"),
    ("a trial (simulate + calibrate) against a scipy script", "scipy_ratio", 0.1, "max", "x"),
    ("a trial as two processes against its compute in memory", "trial_ratio", 1.5, "max", "x"),
    ("render, whole process, 640x480 frames", "render_process", 100.0, "min", "frames/s"),
    # Issue 21's: scenes/campaigns/rate_table_idg300.yaml, simulated, calibrated, certified.
    ("campaign of 6 mountings x 20 steps, whole process", "campaign_process", 10.0, "max", "s"),
]


class Missing(Exception):
    """A figure that this run did not measure, with the reason."""


def fail(message):
    print(f"bench_table: {message}", file=sys.stderr)
    sys.exit(2)


def load(results_dir):
    if not os.path.isdir(results_dir):
        fail(f"{results_dir}: not a folder")
    runs = {}
    for name in sorted(os.listdir(results_dir)):
        if not (name.startswith("bench_") and name.endswith(".json")):
            continue
        path = os.path.join(results_dir, name)
        try:
            with open(path, encoding="utf-8") as f:
                entries = json.load(f)["benchmarks"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            fail(f"{path}: not Google Benchmark JSON ({e})")
        runs[name[: -len(".json")]] = entries
    process = {}
    path = os.path.join(results_dir, "process.txt")
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                key, _, value = line.strip().partition(" ")
                if not key or not value:
                    fail(f"{path}:{number}: expected `key value`, got {line.strip()!r}")
                if key in process:
                    fail(f"{path}:{number}: {key} given twice")
                process[key] = value
    return runs, process


def bench_value(runs, program, benchmark, field):
    """The median over repetitions of `field` of program's `benchmark` (name up to its
    arguments, e.g. BM_Swing60s/7), in seconds for the times."""
    if program not in runs:
        raise Missing(f"{program} did not run (not built, or it failed)")
    wanted = benchmark.split("/")
    entries = [e for e in runs[program]
               if e.get("run_name", e.get("name", "")).split("/")[: len(wanted)] == wanted
               and field in e]
    # The repetitions themselves, or their medians when only aggregates were reported
    # (--benchmark_report_aggregates_only=true).
    chosen = [e for e in entries if e.get("run_type", "iteration") == "iteration"]
    if not chosen:
        chosen = [e for e in entries if e.get("aggregate_name") == "median"]
    # bench_sim registers BM_Swing60s/7 twice (alone and in its range): the first only.
    if chosen:
        chosen = [e for e in chosen if e.get("family_index") == chosen[0].get("family_index")]
    values = []
    for e in chosen:
        value = float(e[field])
        if field in ("real_time", "cpu_time"):
            value *= {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[e.get("time_unit", "ns")]
        values.append(value)
    if not values:
        raise Missing(f"{program} has no {benchmark} (filtered out by --benchmark_filter?)")
    return statistics.median(values)


def process_value(process, key):
    if key not in process:
        raise Missing(f"process.txt has no {key}: the whole-process run did not happen")
    try:
        value = float(process[key])
    except ValueError:
        raise Missing(f"process.txt's {key} is not a number: {process[key]!r}")
    if not value > 0:
        raise Missing(f"process.txt's {key} is {process[key]}, not a positive figure")
    return value


def figure(kind, runs, process):
    """(figure, what it was measured against) for one row."""
    if kind == "sweep_process":
        cases, ms = process_value(process, "sweep_cases"), process_value(process, "sweep_ms")
        return cases / (ms / 1e3), f"{cases:.0f} cases in {ms / 1e3:.2f} s"
    if kind in ("sweep_engine", "rig_sweep"):
        name = "BM_SensorOnlySweep/2" if kind == "sweep_engine" else "BM_RigSweep/2"
        rate = bench_value(runs, "bench_sweep", name, "cases_per_s")
        # The CPU a case costs does not move with the machine's load; the wall-clock rate does.
        cpu_ms = bench_value(runs, "bench_sweep", name, "cpu_ms_per_case")
        return rate, f"{cpu_ms:.1f} ms of CPU a case: {2e3 / cpu_ms:.0f} cases/s on 2 idle cores"
    if kind == "physics_ratio":
        simbody = bench_value(runs, "bench_sim", "BM_Swing60s/7", "cpu_time")
        limit = bench_value(runs, "bench_one_dof", "BM_OneDofRk4", "cpu_time")
        return simbody / limit, f"Simbody {simbody * 1e3:.1f} ms / 1-DOF RK4 {limit * 1e3:.1f} ms"
    if kind == "scipy_ratio":
        if "scipy_missing" in process:
            raise Missing(process["scipy_missing"])
        trial, scipy = process_value(process, "trial_ms"), process_value(process, "scipy_ms")
        return trial / scipy, f"gyrorig {trial:.0f} ms / scipy {scipy:.0f} ms"
    if kind == "trial_ratio":
        trial = process_value(process, "trial_ms")
        memory = bench_value(runs, "bench_trial", "BM_TrialInMemory", "real_time")
        return trial / 1e3 / memory, f"{trial:.0f} ms / in memory {memory * 1e3:.0f} ms"
    if kind == "campaign_process":
        ms = process_value(process, "campaign_ms")
        return ms / 1e3, f"18 trials of 250 s at 2000 Hz in {ms / 1e3:.2f} s"
    frames, ms = process_value(process, "render_frames"), process_value(process, "render_ms")
    return frames / (ms / 1e3), f"{frames:.0f} frames in {ms / 1e3:.2f} s"


def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    return f"machine: {os.cpu_count()} cores (nproc), {model}, load average {load} (1, 5, 15 min)"


def main(argv):
    if len(argv) != 2:
        fail("usage: bench_table.py RESULTS_DIR")
    runs, process = load(argv[1])
    lines, missing = [], []
    for label, kind, target, sense, unit in ROWS:
        try:
            value, basis = figure(kind, runs, process)
        except Missing as why:
            missing.append(f"cannot compare {label}: {why}")
            continue
        meets = value >= target if sense == "min" else value <= target
        bound = ">=" if sense == "min" else "<="
        lines.append(f"| {label} | {value:.3g} {unit} | {bound} {target:g} {unit} | "
                     f"{value / target:.2f} | {'meets' if meets else 'MISSES'} | {basis} |")
    print("| figure | measured | target | measured / target | verdict | measured as |")
    print("|---|---|---|---|---|---|")
    print("\n".join(lines))
    for line in missing:
        print(line)
    print(machine())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
