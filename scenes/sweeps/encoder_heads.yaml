# One read head or two? The paper's IDG-300 rig with its 2500-line encoder and 20 arcsec of
# eccentricity (paper_idg300_encoder.yaml), Kc at zero rate against the encoder. One head
# reads the disc's offset as a scale error of Kc (-0.0097 % at phase 0 over the +-40 deg
# swing), which no fit of one swing tells from Kc; two heads half a turn apart cancel it
# (docs/sensors.md, "Encoder"). The release spreads over -41 ... -39 deg, as a hand's does, so
# the counts' quantisation differs between cases and is spread, not one fixed error as on
# one physics; seeds are common, so seed j of both head counts sees the same noise.
sweep:
  name: encoder_heads
  description: >-
    One read head against two diametrically opposite ones on the paper's IDG-300 rig's
    encoder, released over -41 ... -39 deg, Kc at zero rate against the encoder.
base: ../paper_idg300_encoder.yaml
seeds: {count: 5, common: true}
grid:
  trial.release_deg: {from: -41, to: -39, count: 10}
  sensors.encoder.read_heads: [1, 2]
  calibrate.zero_rate_scale: [true]
objective: {minimize: encoder.least_squares.scale_err_pct}
