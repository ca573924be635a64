# The Y gyro of scenes/rate_table_idg300.yaml by both of the rate table's methods: the scene's
# 12 rate steps (+-10 ... +-300 deg/s) up and down the table's axis, and the position method,
# 3 whole turns out and back at 120 deg/s, up and down. The steps give the line and the
# figures beyond it; the turns give a scale factor that the table's rate error does not reach,
# since the table's encoder ends each move on its whole turns (docs/campaigns.md, "The
# position method in a campaign").
campaign:
  name: rate_table_turns_idg300
  description: The IDG-300's Y gyro on the rate table, by rate steps and by whole turns, 3 repeats.
base: ../rate_table_idg300.yaml
seed: 1
repeats: 3
sessions:
  - {name: y_up, rig: rate_table, mounting: y}
  - {name: y_down, rig: rate_table, mounting: -y}
  - {name: y_turns, rig: rate_table, mounting: y, turns: 3, turn_rate_dps: 120, turn_ramp_s: 2}
  - {name: y_turns_down, rig: rate_table, mounting: -y, turns: 3, turn_rate_dps: 120, turn_ramp_s: 2}
