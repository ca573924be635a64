# The IDG-300 board of scenes/rate_table_idg300.yaml calibrated on the rate table the way a
# lab would for a certificate: every one of the six mountings (each board axis up and down
# the table's axis), each stepped through +-10 ... +-300 deg/s (20 steps, IEEE Std 952's
# rate-transfer test) and repeated three times. The x and y mountings give each gyro's scale
# factor, bias, nonlinearity and repeatability, both signs combined; every mounting gives the
# cross-axis slopes of the gyros not along the table, and the z mountings (the IDG-300 has no
# z gyro) give the X and Y gyros' sensitivity to a rate about z: the matrix's third column.
# The steps alternate the smallest and largest |rate| left, and each pair's sign order flips
# from one pair to the next (+-, -+): the gyro's bias drift over the trial then does not
# follow |rate| or the sign, so it reads neither as asymmetry nor as scale. Steps rising in
# |rate| made the asymmetry's rms error 3.5 times larger over 50 seeds (docs/campaigns.md).
campaign:
  name: rate_table_idg300
  description: The IDG-300 board at six mountings on the rate table, 20 steps, 3 repeats.
base: ../rate_table_idg300.yaml
seed: 1
repeats: 3
sessions:
  - {name: x_up, rig: rate_table, mounting: x, steps: &steps [
      {rate_dps: 10, ramp_s: 2, dwell_s: 10}, {rate_dps: -10, ramp_s: 2, dwell_s: 10},
      {rate_dps: -300, ramp_s: 2, dwell_s: 10}, {rate_dps: 300, ramp_s: 2, dwell_s: 10},
      {rate_dps: 20, ramp_s: 2, dwell_s: 10}, {rate_dps: -20, ramp_s: 2, dwell_s: 10},
      {rate_dps: -250, ramp_s: 2, dwell_s: 10}, {rate_dps: 250, ramp_s: 2, dwell_s: 10},
      {rate_dps: 30, ramp_s: 2, dwell_s: 10}, {rate_dps: -30, ramp_s: 2, dwell_s: 10},
      {rate_dps: -200, ramp_s: 2, dwell_s: 10}, {rate_dps: 200, ramp_s: 2, dwell_s: 10},
      {rate_dps: 50, ramp_s: 2, dwell_s: 10}, {rate_dps: -50, ramp_s: 2, dwell_s: 10},
      {rate_dps: -150, ramp_s: 2, dwell_s: 10}, {rate_dps: 150, ramp_s: 2, dwell_s: 10},
      {rate_dps: 75, ramp_s: 2, dwell_s: 10}, {rate_dps: -75, ramp_s: 2, dwell_s: 10},
      {rate_dps: -100, ramp_s: 2, dwell_s: 10}, {rate_dps: 100, ramp_s: 2, dwell_s: 10}]}
  - {name: x_down, rig: rate_table, mounting: -x, steps: *steps}
  - {name: y_up, rig: rate_table, mounting: y, steps: *steps}
  - {name: y_down, rig: rate_table, mounting: -y, steps: *steps}
  - {name: z_up, rig: rate_table, mounting: z, steps: *steps}
  - {name: z_down, rig: rate_table, mounting: -z, steps: *steps}
