# The paper's rig with the IDG-500 board: its inverted, low Y output (-0.83 mV/(deg/s)) and the
# X output drawn per trial around the measured board, noise within the datasheet's spread.
dataset:
  name: paper_idg500_tolerances
  description: IDG-500 boards like the paper's, drawn around its measured sensitivities.
base: ../paper_idg500.yaml
trials: 100
seed: 13
params:
  sensors.board.gyro.axes.y.scale_V_per_dps: {normal: [-0.00083, 0.00004]}
  sensors.board.gyro.axes.y.zero_rate_V: {uniform: [1.22, 1.31]}
  sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: {log_uniform: [0.005, 0.05]}
  sensors.board.gyro.axes.x.scale_V_per_dps: {normal: [0.00197, 0.0001]}
include: [recording, truth]
split: {train: 0.8, val: 0.1, test: 0.1}
