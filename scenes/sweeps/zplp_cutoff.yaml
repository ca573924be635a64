# What the ZPLP cut-off does to the histogram mode and the least-squares fit: the calibration
# options sweep like scene keys (calibrate.*), on one shared physics and recording per seed.
sweep:
  name: zplp_cutoff
  description: ZPLP pass-band edge on the paper rig (IDG-300).
base: ../paper_idg300.yaml
seeds: 5
grid:
  calibrate.cutoff_Hz: [1.5, 2, 3, 4, 6]
objective: {minimize: histogram_mode.scale_err_pct}
