# Which static reference for the pot, and how good must it be? The tilt rig (the paper's
# IDG-300 rig whose board's accelerometer can set the static table's angles) with the
# protractor alone, the accelerometer alone or both, each at the paper's 0.25 deg protractor
# error, 0.05 deg and a perfect one; every Kc at zero rate (calibrate.zero_rate_scale), the
# scale the truth labels, so the ranking is of the references and not of the gyro's bend.
# results.csv also carries <channel>.anharmonic.*: the self-calibration that uses no reference.
sweep:
  name: references
  description: >-
    The pot's static reference (protractor, accelerometer or both) against the protractor's
    setting error, on the tilt rig (IDG-300), Kc at zero rate.
base: ../paper_idg300_tilt.yaml
seeds: 10
grid:
  sensors.pot_static.accelerometer.reference: [protractor, accelerometer, both]
  sensors.pot_static.angle_setting_std_deg: [0.25, 0.05, 0]
  calibrate.zero_rate_scale: [true]
objective: {minimize: least_squares.scale_err_pct}
