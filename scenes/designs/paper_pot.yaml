# The paper's rig (scenes/paper_idg300.yaml: the IDG-300 board, the pot read against a hand-set
# protractor, 0.25 deg per hold, 5 passes) redesigned within what the lab can change without new
# parts: the release angle, the static table's passes, and whether Kc is reported at zero rate.
# The constraints: the gyro's range, a swing of at most 2 minutes, at most 10 minutes on the rig
# (the static holds, the rest and the swing), and a swing within 1 deg of the table's angles:
# beyond them the pot is read through its fit extrapolated, where no recording shows its shape,
# a bias no line of the budget carries (`gyrorig calibrate` notes the same 1 deg). docs/design.md
# gives the outcome and why.
design:
  name: paper_pot
  description: The paper's IDG-300 rig with its pot, redesigned under the gyro's range and a 2-minute swing.
base: ../paper_idg300.yaml
seed: 1
variables:
  trial.release_deg: {min: -70, max: -20, step: 1}
  sensors.pot_static.trials: {min: 3, max: 60, integer: true}
  calibrate.zero_rate_scale: {choices: [false, true]}
constraints:
  peak_rate_fraction: {max: 0.8}      # of the IDG-300's 500 deg/s
  swing_s: {max: 120}
  time_on_rig_s: {max: 600}
  swing_beyond_table_deg: {max: 1}    # as calibrate's note
objective:
  minimize: expected_rms_error_pct
search:
  global: {algorithm: GN_DIRECT_L, evaluations: 40}
  local: {algorithm: LN_NELDERMEAD, evaluations: 20}
confirm: {top: 3, seeds: 100}
