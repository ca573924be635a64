# The paper's IDG-300 rig with an optical encoder on the axle as the angle reference
# (scenes/paper_idg300_encoder.yaml: 2500 lines x4, 20 arcsec of eccentricity), redesigned:
# the release angle, the encoder's lines per revolution and its eccentricity among the grades
# a lab could buy (a 60 arcsec kit disc, the 20 arcsec one fitted, a 5 arcsec centred one),
# one read head or two opposite ones, whether Kc is reported at zero rate, and the logger's
# rate. The Kc judged is the one against the encoder (reference: encoder). The constraints
# are paper_pot.yaml's: the gyro's range, a swing of at most 2 minutes and at most 10 minutes
# on the rig (the pot's static table is still recorded). No constraint on
# swing_beyond_table_deg: the encoder's Kc does not read the pot's table. docs/design.md gives
# the outcome and why.
design:
  name: encoder
  description: The paper's IDG-300 rig against an optical encoder, redesigned under the gyro's range and a 2-minute swing.
base: ../paper_idg300_encoder.yaml
seed: 1
reference: encoder
variables:
  trial.release_deg: {min: -70, max: -20, step: 1}
  sensors.encoder.lines_per_rev: {choices: [500, 1000, 2500, 5000]}
  sensors.encoder.eccentricity_arcsec: {choices: [60, 20, 5]}
  sensors.encoder.read_heads: {choices: [1, 2]}  # 2: diametrically opposite, eccentricity cancels
  calibrate.zero_rate_scale: {choices: [false, true]}
  sensors.logger.sample_rate_Hz: {choices: [100, 200, 500, 1000]}
constraints:
  peak_rate_fraction: {max: 0.8}      # of the IDG-300's 500 deg/s
  swing_s: {max: 120}
  time_on_rig_s: {max: 600}
objective:
  minimize: expected_rms_error_pct
search:
  global: {algorithm: GN_DIRECT_L, evaluations: 40}
  local: {algorithm: LN_NELDERMEAD, evaluations: 20}
confirm: {top: 3, seeds: 100}
