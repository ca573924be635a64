# What the bearing's viscous loss does: less damping swings longer (more samples), more
# damping makes the swing short and the decay steep.
sweep:
  name: pivot_damping
  description: Pivot viscous damping over a decade and a half on the paper rig (IDG-300).
base: ../paper_idg300.yaml
seeds: 3
grid:
  rig.pivot.viscous_Nms_per_rad: [0.002, 0.005, 0.011, 0.02, 0.04]
objective: {minimize: least_squares.ci95_width_pct}
