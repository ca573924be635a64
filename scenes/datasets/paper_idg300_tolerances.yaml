# The paper's rig with the IDG-300 board, each trial's gyro as built within the datasheet's
# tolerances: sensitivity, zero-rate output and noise drawn per trial.
dataset:
  name: paper_idg300_tolerances
  description: IDG-300 gyros drawn within datasheet tolerances on the paper's pendulum.
base: ../paper_idg300.yaml
trials: 100
seed: 12
params:
  sensors.board.gyro.axes.y.scale_V_per_dps: {normal: [0.002, 0.0001]}
  sensors.board.gyro.axes.y.zero_rate_V: {uniform: [1.45, 1.55]}
  sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: {log_uniform: [0.005, 0.05]}
include: [recording, truth]
truth_rate_Hz: 200
split: {train: 0.8, val: 0.1, test: 0.1}
