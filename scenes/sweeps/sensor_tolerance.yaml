# A sampled sensor-tolerance study: the gyro's noise, its as-built scale and zero-rate output
# drawn from their datasheet spreads (Latin hypercube), the physics shared by every case.
sweep:
  name: sensor_tolerance
  description: IDG-300 Y axis tolerances, Latin hypercube, on the paper rig.
base: ../paper_idg300.yaml
seeds: 2
sample:
  method: lhs
  count: 20
  seed: 3
  params:
    sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: {uniform: [0.005, 0.05]}
    sensors.board.gyro.axes.y.scale_V_per_dps: {normal: [0.002, 0.0001]}
    sensors.board.gyro.axes.y.zero_rate_V: {normal: [1.5, 0.05]}
objective: {minimize: least_squares.scale_err_pct}
