# The paper's conclusions as a validation suite (gyrorig validate scenes/suites/paper.yaml;
# keys and criteria: docs/validate.md). Each case is its scene released at the paper's -40 deg
# over 20 seeds of the sensors' noise (the sweep's seeds), judged against the truth:
#   - the IDG-300 comes out in spec with its datasheet's polarity;
#   - the IDG-500 comes out near 0.83 mV/(deg/s), inverted and out of spec (the board's
#     half-scale, inverted output the paper found);
#   - the histogram mode (the paper's estimate) lies within its 95 % interval of the truth as
#     often as an honest interval should: coverage at least 0.85 over 20 seeds (three misses
#     or fewer; an honest interval misses four or more in 1.6 % of suites) and its NEES inside
#     the chi-square 95 % band.
# Limits are the measured worst case over the 20 seeds with a margin (measured on the scenes
# as shipped, 2026-12: IDG-300 |least-squares error| <= 0.63 %, |histogram error| <= 1.16 %,
# |ZB error| <= 0.04 mV; IDG-500 least squares -0.835 ... -0.826 mV/(deg/s), errors 0.64 % and
# 1.12 %, |ZB error| <= 0.14 mV; histogram coverage 0.90 and 0.95, NEES 1.54 and 0.92).
suite:
  name: paper
  description: >-
    The paper's conclusions: the IDG-300 in spec, the IDG-500's 0.83 mV/(deg/s) inverted and
    out of spec, the histogram mode within its 95 % interval of the truth.
cases:
  - name: idg300_in_spec
    scene: ../paper_idg300.yaml
    seeds: 20
    expect:
      verdict: in_spec
      polarity: normal
      least_squares.scale_err_pct: {abs_max: 1.0}
      histogram_mode.scale_err_pct: {abs_max: 2.0}
      histogram_mode.covers: {rate_min: 0.85}
      histogram_mode.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  - name: idg500_inverted
    scene: ../paper_idg500.yaml
    set: {trial.release_deg: -40}
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_V_per_dps: {min: -0.00085, max: -0.00081}
      least_squares.scale_err_pct: {abs_max: 1.0}
      histogram_mode.scale_err_pct: {abs_max: 2.0}
      histogram_mode.covers: {rate_min: 0.85}
      histogram_mode.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
