# The IDG-500 board of the paper on the compound pendulum, in both of its planes: XR (the X
# gyro along the pivot, scenes/paper_idg500_xr.yaml) and YR (the Y gyro, paper_idg500.yaml),
# each released from three angles and repeated three times. Each session's Kc per method (the
# paper's histogram mode among them) and their combination per gyro go into the certificate,
# beside the rate table's campaign on the same kind of board.
campaign:
  name: pendulum_idg500
  description: The IDG-500 board on the pendulum, XR and YR planes, 3 release angles, 3 repeats.
base: ../paper_idg500.yaml
seed: 1
repeats: 3
sessions:
  - {name: xr, rig: pendulum, scene: ../paper_idg500_xr.yaml, release_deg: [-30, -40, -50]}
  - {name: yr, rig: pendulum, scene: ../paper_idg500.yaml, release_deg: [-30, -40, -50]}
# Every Kc is the gyro's scale at zero rate (docs/calibrate.md, "The cubic bend"), the figure
# the table's certificate gives as c1 and the truth labels: the line's slope over a swing sits
# about 0.15 % above it on these boards, more than the combined interval.
calibrate: {zero_rate_scale: true}
