# Which rig and sensor parameters drive the least-squares interval's width? Sobol indices on
# Saltelli's scheme: count 16 base rows, 3 parameters -> 16 x 5 = 80 design points.
sweep:
  name: sensitivity_sobol
  description: Sobol indices of the LS interval width (pivot damping, gyro noise, logger drift).
base: ../paper_idg300.yaml
seeds: 1
sample:
  method: sobol
  count: 16
  params:
    rig.pivot.viscous_Nms_per_rad: {log_uniform: [0.003, 0.03]}
    sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: {log_uniform: [0.005, 0.05]}
    sensors.logger.clock_drift_ppm: {uniform: [0, 100]}
objective: {minimize: least_squares.ci95_width_pct}
