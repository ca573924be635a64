# From which release angle? A larger swing means larger rates (more signal against the noise)
# but a longer, more nonlinear decay.
sweep:
  name: release_angle
  description: Release angle from -20 to -60 deg on the paper rig (IDG-300).
base: ../paper_idg300.yaml
seeds: 5
grid:
  trial.release_deg: {from: -20, to: -60, count: 5}
objective: {minimize: least_squares.scale_err_pct}
