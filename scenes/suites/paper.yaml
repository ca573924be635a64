# The paper's conclusions as a validation suite (gyrorig validate scenes/suites/paper.yaml;
# keys and criteria: docs/validate.md). Each case is its scene released at the paper's -40 deg
# over 20 seeds of the sensors' noise (the sweep's seeds), judged against the truth, for both
# boards in both of the paper's planes (YR: board in the Z-X plane, gyro Y on the pivot,
# paper_idg300.yaml and paper_idg500.yaml; XR: board in the Y-Z plane, gyro X on the pivot,
# paper_idg300_xr.yaml and paper_idg500_xr.yaml):
#   - the IDG-300 comes out in spec with its datasheet's polarity, on both axes;
#   - the IDG-500's Y axis comes out near 0.83 mV/(deg/s), inverted and out of spec (the
#     board's half-scale, inverted output the paper found);
#   - the IDG-500's X axis comes out in spec and normal: the paper prints only the YR axis
#     (Table 1; "Z-X plane (YR axis) is explained throughout"), so this is the scene's
#     assumed as-built X (1.97 mV/(deg/s), as in paper_idg500.yaml), not a paper result;
#   - the histogram mode (the paper's estimate) lies within its 95 % interval of the truth as
#     often as an honest interval should: coverage at least 0.85 over 20 seeds (three misses
#     or fewer; an honest interval misses four or more in 1.6 % of suites) and its NEES inside
#     the chi-square 95 % band.
# The XR and YR cases of a board share the potentiometer's noise seed by seed (the streams are
# seeded by scene seed and sensor name, and the pot is "pot" in both), so their errors are
# correlated: the XR cases check the X channel's path, not fresh evidence of honesty.
# Limits are the measured worst case over the 20 seeds with a margin (measured on the scenes
# as shipped, 2026-12-25, after the histogram's interval stopped drawing the swing's bias twice:
# IDG-300 |least-squares error| <= 0.43 %, |histogram error| <= 0.85 %, |ZB error| <= 0.038 mV;
# IDG-500 least squares -0.833 ... -0.826 mV/(deg/s), errors 0.43 % and 0.71 %, |ZB error| <=
# 0.14 mV; histogram coverage 0.95 and 1.00, NEES 0.93 and 0.70. XR: IDG-300 errors 0.43 % and
# 0.78 %, |ZB error| <= 0.028 mV; IDG-500 errors 0.43 % and 0.92 %, |ZB error| <= 0.029 mV;
# histogram coverage 1.00 and 0.95, NEES 0.93 and 0.94). The limits were set on the older,
# larger errors (2026-12: up to 0.64 % and 1.16 %) and are kept.
suite:
  name: paper
  description: >-
    The paper's conclusions: the IDG-300 in spec on both axes, the IDG-500's YR 0.83
    mV/(deg/s) inverted and out of spec (its XR axis in spec, as the scene assumes), the
    histogram mode within its 95 % interval of the truth.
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
  - name: idg300_xr_in_spec
    scene: ../paper_idg300_xr.yaml
    seeds: 20
    expect:
      verdict: in_spec
      polarity: normal
      least_squares.scale_err_pct: {abs_max: 1.0}
      histogram_mode.scale_err_pct: {abs_max: 2.0}
      histogram_mode.covers: {rate_min: 0.85}
      histogram_mode.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # Normal and in spec, not inverted: the scene keeps paper_idg500.yaml's as-built X axis.
  - name: idg500_xr_in_spec
    scene: ../paper_idg500_xr.yaml
    seeds: 20
    expect:
      verdict: in_spec
      polarity: normal
      least_squares.scale_err_pct: {abs_max: 1.0}
      histogram_mode.scale_err_pct: {abs_max: 2.0}
      histogram_mode.covers: {rate_min: 0.85}
      histogram_mode.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
