# The campaign of rate_table_idg300.yaml in the same time on the table, as three times the
# pairs: each trial runs the same 20 steps (+-10 ... +-300 deg/s, the same order) three times
# over, each step a 1 s ramp and a 3 s dwell (rig.settle_s = 1 s at each end leaves a 1 s
# stable window) instead of a 2 s ramp and a 10 s dwell: 60 steps of 4 s, 240 s a trial as
# there. The bias instability limits the asymmetry and the nonlinearity: a pair's even part
# (y+ + y-) / 2 compares the bias at two times, and flicker makes that difference the same
# whatever the step's length, so what averages it down is the number of pairs, not their
# length. Over 50 seeds it takes the asymmetry's rms from 53 and 60 ppm to 41 and 44 and
# the nonlinearity's from 27 and 35 ppm FS to 16 and 21 (docs/campaigns.md, "Asymmetry
# within 50 ppm"); the white noise, averaged over 60 s of stable windows instead of 160, does
# not cost the line's scale (rms 11 ppm against 14-15).
campaign:
  name: rate_table_idg300_short_dwells
  description: The IDG-300 board at six mountings on the rate table, 3 x 20 short steps, 3 repeats.
base: ../rate_table_idg300.yaml
seed: 1
repeats: 3
sessions:
  - {name: x_up, rig: rate_table, mounting: x, steps: &steps [
      {rate_dps: 10, ramp_s: 1, dwell_s: 3}, {rate_dps: -10, ramp_s: 1, dwell_s: 3},
      {rate_dps: -300, ramp_s: 1, dwell_s: 3}, {rate_dps: 300, ramp_s: 1, dwell_s: 3},
      {rate_dps: 20, ramp_s: 1, dwell_s: 3}, {rate_dps: -20, ramp_s: 1, dwell_s: 3},
      {rate_dps: -250, ramp_s: 1, dwell_s: 3}, {rate_dps: 250, ramp_s: 1, dwell_s: 3},
      {rate_dps: 30, ramp_s: 1, dwell_s: 3}, {rate_dps: -30, ramp_s: 1, dwell_s: 3},
      {rate_dps: -200, ramp_s: 1, dwell_s: 3}, {rate_dps: 200, ramp_s: 1, dwell_s: 3},
      {rate_dps: 50, ramp_s: 1, dwell_s: 3}, {rate_dps: -50, ramp_s: 1, dwell_s: 3},
      {rate_dps: -150, ramp_s: 1, dwell_s: 3}, {rate_dps: 150, ramp_s: 1, dwell_s: 3},
      {rate_dps: 75, ramp_s: 1, dwell_s: 3}, {rate_dps: -75, ramp_s: 1, dwell_s: 3},
      {rate_dps: -100, ramp_s: 1, dwell_s: 3}, {rate_dps: 100, ramp_s: 1, dwell_s: 3},
      {rate_dps: 10, ramp_s: 1, dwell_s: 3}, {rate_dps: -10, ramp_s: 1, dwell_s: 3},
      {rate_dps: -300, ramp_s: 1, dwell_s: 3}, {rate_dps: 300, ramp_s: 1, dwell_s: 3},
      {rate_dps: 20, ramp_s: 1, dwell_s: 3}, {rate_dps: -20, ramp_s: 1, dwell_s: 3},
      {rate_dps: -250, ramp_s: 1, dwell_s: 3}, {rate_dps: 250, ramp_s: 1, dwell_s: 3},
      {rate_dps: 30, ramp_s: 1, dwell_s: 3}, {rate_dps: -30, ramp_s: 1, dwell_s: 3},
      {rate_dps: -200, ramp_s: 1, dwell_s: 3}, {rate_dps: 200, ramp_s: 1, dwell_s: 3},
      {rate_dps: 50, ramp_s: 1, dwell_s: 3}, {rate_dps: -50, ramp_s: 1, dwell_s: 3},
      {rate_dps: -150, ramp_s: 1, dwell_s: 3}, {rate_dps: 150, ramp_s: 1, dwell_s: 3},
      {rate_dps: 75, ramp_s: 1, dwell_s: 3}, {rate_dps: -75, ramp_s: 1, dwell_s: 3},
      {rate_dps: -100, ramp_s: 1, dwell_s: 3}, {rate_dps: 100, ramp_s: 1, dwell_s: 3},
      {rate_dps: 10, ramp_s: 1, dwell_s: 3}, {rate_dps: -10, ramp_s: 1, dwell_s: 3},
      {rate_dps: -300, ramp_s: 1, dwell_s: 3}, {rate_dps: 300, ramp_s: 1, dwell_s: 3},
      {rate_dps: 20, ramp_s: 1, dwell_s: 3}, {rate_dps: -20, ramp_s: 1, dwell_s: 3},
      {rate_dps: -250, ramp_s: 1, dwell_s: 3}, {rate_dps: 250, ramp_s: 1, dwell_s: 3},
      {rate_dps: 30, ramp_s: 1, dwell_s: 3}, {rate_dps: -30, ramp_s: 1, dwell_s: 3},
      {rate_dps: -200, ramp_s: 1, dwell_s: 3}, {rate_dps: 200, ramp_s: 1, dwell_s: 3},
      {rate_dps: 50, ramp_s: 1, dwell_s: 3}, {rate_dps: -50, ramp_s: 1, dwell_s: 3},
      {rate_dps: -150, ramp_s: 1, dwell_s: 3}, {rate_dps: 150, ramp_s: 1, dwell_s: 3},
      {rate_dps: 75, ramp_s: 1, dwell_s: 3}, {rate_dps: -75, ramp_s: 1, dwell_s: 3},
      {rate_dps: -100, ramp_s: 1, dwell_s: 3}, {rate_dps: 100, ramp_s: 1, dwell_s: 3}]}
  - {name: x_down, rig: rate_table, mounting: -x, steps: *steps}
  - {name: y_up, rig: rate_table, mounting: y, steps: *steps}
  - {name: y_down, rig: rate_table, mounting: -y, steps: *steps}
  - {name: z_up, rig: rate_table, mounting: z, steps: *steps}
  - {name: z_down, rig: rate_table, mounting: -z, steps: *steps}
