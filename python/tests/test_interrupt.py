"""Ctrl-C during a long call raises KeyboardInterrupt soon, not when the work is done; the
module then still works. Run in a child interpreter so the signal cannot reach pytest."""
import subprocess
import sys
import textwrap

CHILD = textwrap.dedent("""
    import os, signal, threading, time
    import gyrorig
    sweep = os.path.join(os.environ["TMP_DIR"], "long.yaml")
    open(sweep, "w").write(
        "sweep:\\n  name: long\\n  description: many cases\\n"
        "base: " + gyrorig.default_scene_path() + "\\n"
        "seeds: 200\\n"
        "grid:\\n  calibrate.cutoff_Hz: [3, 4]\\n")
    threading.Timer(0.8, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    start = time.monotonic()
    try:
        gyrorig.sweep(sweep, threads=1, as_frame=False)
        print("finished", time.monotonic() - start)
    except KeyboardInterrupt:
        print("interrupted", time.monotonic() - start)
    # The flag is per call: the next call runs normally.
    trial = gyrorig.simulate(gyrorig.load_scene())
    print("after", len(trial.recording["t_s"]))
""")


def test_ctrl_c_stops_a_sweep(tmp_path):
    env = {**__import__("os").environ, "TMP_DIR": str(tmp_path)}
    out = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True,
                         env=env, timeout=300)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.split("\n")
    word, seconds = lines[0].split()
    assert word == "interrupted", out.stdout
    # 400 cases take tens of seconds; the interrupt lands within a case or two of 0.8 s.
    assert float(seconds) < 5.0
    assert lines[1].startswith("after ") and int(lines[1].split()[1]) > 1000
