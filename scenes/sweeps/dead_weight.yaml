# How heavy a dead weight, and where on the arm, for the tightest Kc? The front block of
# paper_dead_weights.yaml (the back one stays 0.10 kg at 0.49 m), its mass against its place.
sweep:
  name: dead_weight
  description: Front dead weight mass x position on the paper rig (IDG-300).
base: ../paper_dead_weights.yaml
seeds: 3
grid:
  rig.dead_weights[0].mass_kg: [0.05, 0.1, 0.2, 0.4]
  rig.dead_weights[0].distance_m: {from: 0.30, to: 0.49, count: 3}
objective: {minimize: least_squares.ci95_width_pct}
