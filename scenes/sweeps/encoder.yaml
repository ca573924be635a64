# How good must the encoder be? The paper's IDG-300 rig with an incremental encoder on the
# axle (paper_idg300_encoder.yaml), its line count against its eccentricity, every Kc at zero
# rate (calibrate.zero_rate_scale) and judged against the encoder (the objective is
# encoder.least_squares; results.csv carries every <channel>.encoder.<method>.* beside the
# pot's). Common seeds: seed j of every point sees the same sensor noise, so the ranking's
# differences are the encoder's alone (docs/sweeps.md).
sweep:
  name: encoder
  description: >-
    The encoder's lines per revolution against its once-per-turn eccentricity, on the paper's
    IDG-300 rig, Kc at zero rate against the encoder.
base: ../paper_idg300_encoder.yaml
seeds: {count: 10, common: true}
grid:
  sensors.encoder.lines_per_rev: [100, 500, 2500]
  sensors.encoder.eccentricity_arcsec: [0, 20, 60]
  calibrate.zero_rate_scale: [true]
objective: {minimize: encoder.least_squares.scale_err_pct}
