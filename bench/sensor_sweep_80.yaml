# scripts/bench.sh's whole-process sweep (issue 23: "a sensor-only sweep of 80 cases"): the
# IDG-300 gyro's noise density at 8 values x 10 seeds on the paper rig, one physics shared by
# every case, timed as `gyrorig sweep` with its figures and report.
sweep:
  name: bench_sensor_only
  description: IDG-300 Y axis noise density x 10 seeds on the paper rig (80 cases).
base: ../scenes/paper_idg300.yaml
seeds: 10
grid:
  sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: {from: 0.005, to: 0.05, count: 8}
