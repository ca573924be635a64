# The rig itself varied per trial: release angle, pivot damping and friction, and a dead
# weight at the end of the arm, so an estimator meets many swings, not one; with the camera's
# frames of the first two seconds (from 0.5 s before release), for optical trackers.
dataset:
  name: rig_variation
  description: Pendulum designs and releases drawn per trial, the IDG-300 board as built.
base: ../paper_dead_weights.yaml
trials: 50
seed: 21
params:
  trial.release_deg: {uniform: [-60, -20]}
  rig.pivot.viscous_Nms_per_rad: {log_uniform: [0.003, 0.03]}
  rig.pivot.coulomb_Nm: {uniform: [0.0, 0.002]}
  rig.dead_weights[0].mass_kg: {uniform: [0.05, 0.4]}
include: [recording, truth, frames]
frames: {count: 30, fps: 15}
truth_rate_Hz: 1000
split: {train: 0.7, val: 0.15, test: 0.15}
