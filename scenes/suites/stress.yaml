# The stress suite (gyrorig validate scenes/suites/stress.yaml; keys and criteria:
# docs/validate.md): the paper's IDG-500 rig (paper_idg500.yaml, released at -40 deg) with one
# thing made worse per case, each over the same 20 seeds as paper.yaml's idg500_inverted, and
# what the calibration must still get right. The cases are issue 11's: noise x10, the gyro's
# output filter at 20 Hz and at 10 Hz (first and second order), an 8-bit ADC, 5 deg of
# misalignment, 2 deg of level error (about either axis), Coulomb-dominated damping, 1e4 ppm of
# clock drift, a swing that saturates the gyro, a logger at 50 Hz; and `reference`, the rig
# unstressed, to compare with.
#
# Every case checks the paper's conclusion (inverted, out of spec on every seed), the scale
# error of least squares (the verdict's estimate), of the histogram mode (the paper's) and of
# the integrated form (total least squares tracks least squares within 0.03 % on this rig: not
# judged apart), ZB, and the honesty of each method's 95 % interval: coverage of the truth at
# least 0.9 over the 20 seeds (issue 11's bar for the filter and saturation cases, and for every
# other effect: where the estimate cannot be corrected its interval must widen) and the NEES
# inside its chi-square 95 % band ([0.480, 1.708] for 20 seeds: an interval too tight lies above
# it, one too wide below, and issue 11 asks for intervals as tight as honesty allows). The truth
# is truth.json's scale along the pivot axis at zero rate, the DC scale. So the cases calibrate
# with calibrate.zero_rate_scale: true, which corrects every Kc for the gyro's cubic bend to the
# slope at zero rate (docs/calibrate.md; the default since 2026-12-24, written out here; off,
# Kc is the slope of the line through the swing, +0.14 % above it: reference_line_slope). The
# cases share their seeds, so the largest error, the static pot table's (+-0.6 %), is the same
# in every case: each case's comment gives its own effect as the mean over the seeds of its
# error minus the reference's.
#
# Limits are the measured worst case over the 20 seeds plus 30 %, rounded up to 0.1 % (ZB: plus
# 50 %, at least 0.5 mV), the way paper.yaml's are. Measured 2026-12-16 12:35 UTC with the
# binary built at 12:34 UTC; scripts/measure_suite.py scenes/suites/stress.yaml prints every
# number and the suite's table.
#
# Expected failures: criteria that genuinely fail, 7 cases of them. Each sits in a case of its
# own, `<case>_known_failure` (known_failure: true, the same trials as the case above it),
# holding only those criteria, so that the case above still checks everything else and a fixed
# defect shows as an unexpected pass (exit status 0 all the same: the summary line and
# tests/app_cmd_validate_test.cpp tell). Their causes, each case's comment saying which:
# - The logger's clock drift (clock_drift_1e4ppm): the logger's clock is the recording's only
#   time base, so the pot's rate reads 1 % high against the gyro and every Kc is 1 % low, and
#   nothing in the recording can show it; no interval covers. An outside time base corrects it:
#   `gyrorig calibrate DIR --camera` times the logger by the frames' clock and puts every time
#   on it (docs/calibrate.md "The logger's clock, timed by the camera": on this case's trial,
#   every pot method within 0.01 % of the exact clock's Kc, tests/app_camera_stage_test.cpp).
#   A validation suite draws no frames, so here it stays a known failure.
# - The line slope (reference_line_slope, the default until 2026-12-24): least squares' interval is
#   too tight for the DC scale by the cubic's share.
# - Intervals too wide (NEES below the band, every one covering): the histogram's when the
#   rest's samples stop dithering the ADC (the 20 Hz single pole, the 10 Hz filter, the 8-bit
#   ADC: ZB's no-dither bound is for a zero-rate output anywhere between two codes, and the
#   seeds share one close to a code; the wandering bias of noise x10 and the 20 Hz second order
#   are inside the band since 2026-12-25, when the histogram's replicates stopped drawing the
#   swing's bias distance from ZB as well), the integrated form's on 8-bit
#   samples as least squares', and a few less explained ones. Issue 20 re-measured the
#   histogram and integrated numbers of three cases after each method got its own bend
#   correction; the other cases' comments keep the 2026-12-16 numbers, whose least-squares
#   parts are unchanged and whose histogram and integrated parts moved a little (reference:
#   histogram +0.83 -> +0.68 % at most, integrated NEES 0.72 -> 0.80); measure_suite.py
#   prints today's.
suite:
  name: stress
  description: >-
    The paper's IDG-500 rig with one thing made worse per case (noise, the gyro's output
    filter, ADC, misalignment, level, damping, clock drift, saturation, logger rate): the
    conclusion, each method's error and the honesty of its interval, expected failures
    included.
cases:
  # --- reference ------------------------------------------------------------------------------
  # The paper's rig unstressed: what every case below is compared with, seed by seed. Expected:
  # every method within its interval of the truth as often as an honest interval is, the paper's
  # conclusion (inverted, out of spec) on every seed.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.46 ... +0.35 %, coverage 1.00,
  # NEES 0.94, interval 0.96 % wide; histogram -0.53 ... +0.83 %, coverage 1.00, NEES 0.56,
  # interval 1.72 % wide; integrated -0.39 ... +0.26 %, coverage 1.00, NEES 0.72, interval 0.90
  # % wide; |ZB error| <= 0.14 mV.
  - name: reference
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.6}
      histogram_mode.scale_err_pct: {abs_max: 1.1}
      integrated.scale_err_pct: {abs_max: 0.6}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # --- reference_line_slope -------------------------------------------------------------------
  # The reference with Kc the slope of the line through the swing (the default until 2026-12-24)
  # (calibrate.zero_rate_scale: false, written out): the gyro's 1 % FS cubic bend makes it
  # steeper than the scale at zero rate, the truth. Expected: every method high by about 0.14 %, least squares' interval
  # missing the truth too often (below); the conclusion unchanged.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.42 ... +0.64 %, coverage 0.85,
  # NEES 2.01 (too tight), interval 0.95 % wide; histogram -0.47 ... +1.12 %, coverage 0.95,
  # NEES 0.92, interval 1.72 % wide; integrated -0.36 ... +0.47 %, coverage 0.95, NEES 1.57,
  # interval 0.89 % wide; |ZB error| <= 0.14 mV.
  - name: reference_line_slope
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      calibrate.zero_rate_scale: false
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.9}
      histogram_mode.scale_err_pct: {abs_max: 1.5}
      integrated.scale_err_pct: {abs_max: 0.7}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      histogram_mode.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # Known failure: least squares coverage 0.80, least squares NEES 2.22 and integrated NEES 1.77
  # (too tight; 2026-12-23, the truth at the swing's temperature). Why: without
  # calibrate.zero_rate_scale Kc is the slope of the line through the swing, +0.14 % above the
  # scale at zero rate the truth is (the gyro's cubic nonlinearity), and its interval does not
  # carry the difference; the same case with nonlinearity_pct_fs: 0 gave least squares coverage
  # 0.90, least squares NEES 1.40 (2026-12-16). The truth's label moving to the swing's
  # temperature (+0.03 % on every error here) took integrated NEES from 1.57 to 1.77.
  - name: reference_line_slope_known_failure
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      calibrate.zero_rate_scale: false
    seeds: 20
    known_failure: true
    expect:
      least_squares.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
  # --- noise_x10 ------------------------------------------------------------------------------
  # Every noise of the gyro (white, flicker, rate random walk) and of the pot (wiper, op-amp)
  # ten times the scene's. Expected: the estimates barely move (the static pot table's error is
  # the larger term), the intervals widen where the noise enters (the histogram's: the bias
  # drifts away from the rest's ZB during the swing) and stay honest.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.47 ... +0.42 %, coverage 1.00,
  # NEES 0.89, interval 1.03 % wide, +0.01 % against the reference; histogram -0.32 ... +0.78 %,
  # coverage 1.00, NEES 0.25 (too wide), interval 2.51 % wide, +0.10 % against the reference;
  # integrated -0.39 ... +0.29 %, coverage 1.00, NEES 0.60, interval 0.99 % wide, +0.02 %
  # against the reference; |ZB error| <= 0.13 mV. The histogram's NEES was a known failure
  # until 2026-12-25: its replicates drew, as one ZB offset, the RMS distance of the swing's bias
  # from ZB, which the tenfold wander makes large, while every Kc(t) they recount already holds
  # that distance (docs/calibrate.md, "The histogram's interval"). Drawing ZB's own standard
  # error alone, its NEES was 0.51, inside the band (0.48-1.71), though still on the wide side.
  # With the integrator at 1e-7 instead of 1e-6 (2026-12-25; the truth moves by 0.004 deg at
  # most) it is 0.32 on the same seeds, a known failure again (below): the histogram's mode is
  # a bin's count, so a trajectory moved by 1e-5 of its amplitude redraws it, and 0.51 and
  # 0.32 are two draws of a NEES whose interval is known to be too wide (SE / sd 1.16-1.27 on
  # the exact-protractor scenes, docs/calibrate.md).
  - name: noise_x10
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: 0.1
      sensors.board.gyro.axes.y.bias_instability_dps: 0.3
      sensors.board.gyro.axes.y.rate_random_walk_dps_per_rts: 0.03
      sensors.potentiometer.wiper_noise_V_per_rtHz: 2.0e-05
      sensors.opamp.input_noise_V_per_rtHz: 2.0e-07
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.7}
      histogram_mode.scale_err_pct: {abs_max: 1.1}
      integrated.scale_err_pct: {abs_max: 0.6}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # Known failure: histogram NEES 0.32 (too wide), above.
  - name: noise_x10_known_failure
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: 0.1
      sensors.board.gyro.axes.y.bias_instability_dps: 0.3
      sensors.board.gyro.axes.y.rate_random_walk_dps_per_rts: 0.03
      sensors.potentiometer.wiper_noise_V_per_rtHz: 2.0e-05
      sensors.opamp.input_noise_V_per_rtHz: 2.0e-07
      calibrate.zero_rate_scale: true
    seeds: 20
    known_failure: true
    expect:
      histogram_mode.nees: {chi2_band: 0.95}
  # --- gyro_filter_20hz_first_order -----------------------------------------------------------
  # The gyro's output through a single-pole low-pass at 20 Hz instead of the IDG-500's 140 Hz
  # second order: 2.2 deg of phase and a gain of 0.99928 at the 0.76 Hz swing. The calibration
  # measures the delay, corrects Kc to the middle of the gains a filter of that phase can have
  # ([cos(phase), 1], assuming no peaking: calib/output_filter.hpp) and widens the interval over
  # that range; a single pole's gain is the range's low end, so Kc stays low by about half the
  # range. Expected (issue 11): every interval covers the DC scale in at least 90 % of the
  # seeds, NEES in its band.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.50 ... +0.32 %, coverage 1.00,
  # NEES 0.82, interval 1.01 % wide, -0.04 % against the reference; histogram -0.45 ... +0.65 %,
  # coverage 1.00, NEES 0.41 (too wide), interval 2.21 % wide, +0.08 % against the reference;
  # integrated -0.43 ... +0.23 %, coverage 1.00, NEES 0.66, interval 0.95 % wide, -0.03 %
  # against the reference; |ZB error| <= 0.21 mV.
  - name: gyro_filter_20hz_first_order
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.lpf.order: 1
      sensors.board.gyro.axes.y.lpf.corner_Hz: 20
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.7}
      histogram_mode.scale_err_pct: {abs_max: 0.9}
      integrated.scale_err_pct: {abs_max: 0.6}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # Known failure: histogram NEES 0.41 (too wide). Why: the output filter takes the gyro's rest
  # noise below what dithers the logger's 0.8 mV code (the rest's samples sit on one code: ZB's
  # std_V is 0 or nearly), so ZB's standard error is the no-dither bound (0.15 mV against
  # 0.03-0.05 in the reference), the one for a zero-rate output anywhere between two codes, and
  # the histogram's Kc(t) = (V - ZB)/w carries it: its interval is 2.21 % wide against the
  # reference's 1.72 %, while the seeds share this scene's zero-rate output, close to a code, so
  # the errors do not grow. Right for the worst code position, too wide for this one; tightening
  # it needs ZB from the swing (the fits' own bias) or a dithered rest.
  - name: gyro_filter_20hz_first_order_known_failure
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.lpf.order: 1
      sensors.board.gyro.axes.y.lpf.corner_Hz: 20
      calibrate.zero_rate_scale: true
    seeds: 20
    known_failure: true
    expect:
      histogram_mode.nees: {chi2_band: 0.95}
  # --- gyro_filter_20hz_second_order ----------------------------------------------------------
  # A second-order Butterworth at 20 Hz: 3.1 deg of phase but a gain of 1 - 1e-6, the range's
  # high end, so the corrected Kc is high by about half the range. Expected as for the single
  # pole: coverage at least 0.9, NEES in its band.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.40 ... +0.41 %, coverage 1.00,
  # NEES 0.86, interval 1.08 % wide, +0.06 % against the reference; histogram -0.33 ... +0.96 %,
  # coverage 1.00, NEES 0.42 (too wide), interval 2.22 % wide, +0.15 % against the reference;
  # integrated -0.33 ... +0.31 %, coverage 1.00, NEES 0.64, interval 1.02 % wide, +0.06 %
  # against the reference; |ZB error| <= 0.22 mV. The histogram's NEES was a known failure until
  # 2026-12-25 and is 0.48 since, just inside the band's 0.4795: its replicates no longer draw the
  # swing's bias distance from ZB on top of ZB's own standard error (docs/calibrate.md, "The
  # histogram's interval"). Still wide: the output filter takes the gyro's rest noise below what
  # dithers the logger's 0.8 mV code (the rest's samples sit on one code), so ZB's standard
  # error is the no-dither bound (0.15 mV against 0.03-0.05 in the reference), right for a
  # zero-rate output anywhere between two codes, too wide for this scene's, close to a code.
  - name: gyro_filter_20hz_second_order
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.lpf.order: 2
      sensors.board.gyro.axes.y.lpf.corner_Hz: 20
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.6}
      histogram_mode.scale_err_pct: {abs_max: 1.3}
      integrated.scale_err_pct: {abs_max: 0.5}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # --- gyro_filter_10hz_first_order -----------------------------------------------------------
  # A single pole at 10 Hz: 4.3 deg of phase, gain 0.99713 (uncorrected, Kc 0.29 % low: the
  # defect issue 11 found from outside, 0.38 % low with an interval of +-0.015 %). Expected:
  # coverage at least 0.9, NEES in its band.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.61 ... +0.21 %, coverage 1.00,
  # NEES 0.68, interval 1.21 % wide, -0.15 % against the reference; histogram -0.63 ... +0.77 %,
  # coverage 1.00, NEES 0.39 (too wide), interval 2.33 % wide, +0.00 % against the reference;
  # integrated -0.54 ... +0.12 %, coverage 1.00, NEES 0.66, interval 1.14 % wide, -0.14 %
  # against the reference; |ZB error| <= 0.22 mV.
  - name: gyro_filter_10hz_first_order
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.lpf.order: 1
      sensors.board.gyro.axes.y.lpf.corner_Hz: 10
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.8}
      histogram_mode.scale_err_pct: {abs_max: 1.1}
      integrated.scale_err_pct: {abs_max: 0.7}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # Known failure: histogram NEES 0.39 (too wide). Why: the output filter takes the gyro's rest
  # noise below what dithers the logger's 0.8 mV code (the rest's samples sit on one code: ZB's
  # std_V is 0 or nearly), so ZB's standard error is the no-dither bound (0.15 mV against
  # 0.03-0.05 in the reference), the one for a zero-rate output anywhere between two codes, and
  # the histogram's Kc(t) = (V - ZB)/w carries it: its interval is 2.33 % wide against the
  # reference's 1.72 %, while the seeds share this scene's zero-rate output, close to a code, so
  # the errors do not grow. Right for the worst code position, too wide for this one; tightening
  # it needs ZB from the swing (the fits' own bias) or a dithered rest.
  - name: gyro_filter_10hz_first_order_known_failure
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.lpf.order: 1
      sensors.board.gyro.axes.y.lpf.corner_Hz: 10
      calibrate.zero_rate_scale: true
    seeds: 20
    known_failure: true
    expect:
      histogram_mode.nees: {chi2_band: 0.95}
  # --- gyro_filter_10hz_second_order ----------------------------------------------------------
  # A second-order Butterworth at 10 Hz: 6.2 deg of phase, gain 1 - 2e-5: the corrected Kc is
  # high by half the widest range of the four. Expected: coverage at least 0.9, NEES in its
  # band.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.20 ... +0.63 %, coverage 1.00,
  # NEES 1.01, interval 1.50 % wide, +0.26 % against the reference; histogram (issue 20, the
  # bend taken off its Kc(t)) -0.26 ... +1.01 %, coverage 1.00, NEES 0.45 (too wide), interval
  # 2.70 % wide, +0.25 % against the reference; integrated (issue 20, its own bend correction)
  # -0.13 ... +0.58 %, coverage 1.00, NEES 0.96, interval 1.43 % wide, +0.26 % against the
  # reference; |ZB error| <= 0.22 mV.
  - name: gyro_filter_10hz_second_order
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.lpf.order: 2
      sensors.board.gyro.axes.y.lpf.corner_Hz: 10
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.9}
      histogram_mode.scale_err_pct: {abs_max: 1.3}
      integrated.scale_err_pct: {abs_max: 0.8}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # Histogram NEES 0.49 since truth.json labels the scale at the swing's temperature (issue 20),
  # at the band's lower edge (0.48): the interval is still wide for this filter (its gain range at
  # this phase is as wide as for the 10 Hz single pole, which the interval must cover, while a
  # second-order Butterworth loses nearly nothing), no longer beyond the band; it was a known
  # failure at NEES 0.45 while the label was the 25 degC scale.
  # --- adc_8bit -------------------------------------------------------------------------------
  # An 8-bit logger: one code is 12.9 mV, 15.5 deg/s of this gyro. The rest's noise (0.1 mV) no
  # longer dithers the samples, so ZB is the nearest code's, up to half a code (6.4 mV) off; the
  # calibration adds that bound to ZB's uncertainty as a uniform error, and the histogram's
  # Kc(t) = (V - ZB)/w carries it. The scene's zero-rate output lies about 0.05 code from a
  # code, and the seeds share it, so ZB is off by only 0.7 mV in every seed. Least squares and
  # the integrated form fit their own bias; the swing dithers its own samples. Expected: the
  # estimates within their intervals, ZB within a code.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.45 ... +0.48 %, coverage 1.00,
  # NEES 0.44 (too wide), interval 1.47 % wide, -0.02 % against the reference; histogram -0.76
  # ... +1.13 %, coverage 1.00, NEES 0.04 (too wide), interval 13.32 % wide, +0.46 % against the
  # reference; integrated (issue 20, its own bend correction) -0.48 ... +0.27 %, coverage 1.00,
  # NEES 0.48 (too wide), interval 1.35 % wide, -0.15 % against the reference; |ZB error| <=
  # 0.70 mV.
  - name: adc_8bit
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.logger.adc_bits: 8
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.7}
      histogram_mode.scale_err_pct: {abs_max: 1.5}
      integrated.scale_err_pct: {abs_max: 0.7}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      zero_bias_err_mV: {abs_max: 1.1}
  # Known failure: least squares NEES 0.44 (too wide), histogram NEES 0.04 (too wide),
  # integrated NEES 0.48 (too wide, at the band's edge 0.480; 0.52 while the line's bend
  # correction left it 0.02 % of the bend low, before issue 20). Why: the
  # zero-rate correction fits V on w and w^3 (0.9 correlated over a swing) on 8-bit samples: the
  # least-squares interval widens to 1.47 % (the reference's: 0.96 %) while the error does not
  # grow (its spread against the reference's, seed by seed: 0.08 %). ZB's no-dither bound (half
  # a code, 6.4 mV) makes the histogram's interval 13.32 % wide (the reference's: 1.72 %), while
  # this scene's zero-rate output sits 0.05 code from a code in every seed: right for the worst
  # code position, far too wide for this one.
  - name: adc_8bit_known_failure
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.logger.adc_bits: 8
      calibrate.zero_rate_scale: true
    seeds: 20
    known_failure: true
    expect:
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
  # --- misaligned_5deg ------------------------------------------------------------------------
  # The chip turned 5 deg about the board's x on its pads (misalignment [5, 0.5, -0.4] instead
  # of [-0.3, 0.5, -0.4]): its Y axis is 5 deg off the pivot. The pendulum turns about the pivot
  # only, so the gyro reads w cos(5 deg): the scale a calibration on this rig can find is the
  # one along the pivot (truth.json's pivot_scale_V_per_dps, -0.8261 against the chip's -0.83;
  # the truth the errors are taken against), and a one-axis swing cannot tell the chip's own
  # sensitivity apart. Expected: as the reference, against the pivot-axis scale.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.46 ... +0.38 %, coverage 1.00,
  # NEES 0.96, interval 0.95 % wide, +0.01 % against the reference; histogram -0.51 ... +0.71 %,
  # coverage 1.00, NEES 0.59, interval 1.72 % wide, +0.06 % against the reference; integrated
  # -0.40 ... +0.29 %, coverage 1.00, NEES 0.73, interval 0.89 % wide, +0.01 % against the
  # reference; |ZB error| <= 0.14 mV.
  - name: misaligned_5deg
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      "sensors.board.gyro.misalignment_deg[0]": 5
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.7}
      histogram_mode.scale_err_pct: {abs_max: 1}
      integrated.scale_err_pct: {abs_max: 0.6}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # --- level_error_pivot_2deg -----------------------------------------------------------------
  # The platform 2 deg off level about x: the pivot axis tilts, leaving g cos(2 deg) in the
  # swing plane (omega_n 0.03 % lower). The gyro still turns about the pivot, with the arm.
  # Expected: as the reference.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.47 ... +0.36 %, coverage 1.00,
  # NEES 0.95, interval 0.95 % wide, +0.00 % against the reference; histogram (issue 20, the
  # bend taken off its Kc(t)) -0.59 ... +0.76 %, coverage 1.00, NEES 0.73, interval 1.74 % wide,
  # -0.01 % against the reference (NEES 0.48, too wide, before issue 20: a known failure);
  # integrated -0.41 ... +0.27 %, coverage 1.00, NEES 0.74, interval 0.89 % wide, +0.00 %
  # against the reference; |ZB error| <= 0.14 mV.
  - name: level_error_pivot_2deg
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      rig.environment.tilt_x_deg: 2
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.7}
      histogram_mode.scale_err_pct: {abs_max: 0.8}
      integrated.scale_err_pct: {abs_max: 0.6}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # --- level_error_swing_2deg -----------------------------------------------------------------
  # The platform 2 deg off level in the swing plane: the arm rests at -2 deg, so the stopper's
  # -40 deg gives a 38 deg swing (peak 176 deg/s against 185), and the protractor's angles are
  # the platform's. The calibration finds the equilibrium and uses only rates: expected as the
  # reference.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.48 ... +0.41 %, coverage 1.00,
  # NEES 1.07, interval 1.01 % wide, +0.01 % against the reference; histogram -0.60 ... +0.90 %,
  # coverage 1.00, NEES 0.77, interval 1.73 % wide, +0.05 % against the reference; integrated
  # -0.42 ... +0.32 %, coverage 1.00, NEES 0.86, interval 0.96 % wide, +0.01 % against the
  # reference; |ZB error| <= 0.14 mV.
  - name: level_error_swing_2deg
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      rig.environment.tilt_z_deg: 2
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.7}
      histogram_mode.scale_err_pct: {abs_max: 1.2}
      integrated.scale_err_pct: {abs_max: 0.6}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # --- coulomb_damping ------------------------------------------------------------------------
  # Coulomb-dominated damping: 0.01 N m of dry friction (ten times the scene's), a viscous term
  # about a tenth of the scene's, no air drag. The swing decays linearly (dry friction takes 4
  # times the viscous loss per cycle at 40 deg, more as the swing dies) and stops after 59 s
  # instead of 73 s. Kc does not depend on the damping (only the pendulum identification's zeta,
  # which assumes viscous damping, does; not judged). Expected: as the reference.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.28 ... +0.23 %, coverage 1.00,
  # NEES 0.50, interval 0.88 % wide, -0.01 % against the reference; histogram -0.55 ... +0.67 %,
  # coverage 1.00, NEES 0.61, interval 1.61 % wide, +0.01 % against the reference; integrated
  # -0.22 ... +0.18 %, coverage 1.00, NEES 0.39 (too wide), interval 0.78 % wide, -0.01 %
  # against the reference; |ZB error| <= 0.14 mV.
  - name: coulomb_damping
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      rig.pivot.coulomb_Nm: 0.01
      rig.pivot.viscous_Nms_per_rad: 0.001
      rig.pivot.air_drag_Nms2_per_rad2: 0
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.4}
      histogram_mode.scale_err_pct: {abs_max: 0.9}
      integrated.scale_err_pct: {abs_max: 0.3}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # Integrated NEES 0.50 since truth.json labels the scale at the swing's temperature (issue 20),
  # at the band's lower edge (0.48): the errors on this swing still come out smaller than the
  # reference's while the interval is nearly as wide (why the static table's error weighs less
  # here is not established); it was a known failure at NEES 0.39 on 2026-12-16.
  # --- clock_drift_1e4ppm ---------------------------------------------------------------------
  # The logger's clock 1e4 ppm slow: each true sample period is 1 % longer than the time column
  # says. The pot's rate, differentiated in logged time, reads 1 % high against the gyro, so
  # every Kc comes out 1 % low. Nothing in the recording can show it (the logger's clock is its
  # only time base; the pendulum's period is measured, not known). Expected: every seed low by
  # about 1 % (checked), the conclusion unchanged, and the intervals missing the truth (below).
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -1.46 ... -0.63 %, coverage 0.00,
  # NEES 16.39 (too tight), interval 0.96 % wide, -0.99 % against the reference; histogram -1.41
  # ... -0.10 %, coverage 0.40, NEES 5.07 (too tight), interval 1.71 % wide, -0.94 % against the
  # reference; integrated -1.40 ... -0.72 %, coverage 0.00, NEES 19.75 (too tight), interval
  # 0.89 % wide, -0.99 % against the reference; |ZB error| <= 0.14 mV.
  - name: clock_drift_1e4ppm
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.logger.clock_drift_ppm: 10000
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {min: -1.9, max: 0}
      histogram_mode.scale_err_pct: {abs_max: 1.9}
      integrated.scale_err_pct: {min: -1.9, max: 0}
      zero_bias_err_mV: {abs_max: 0.5}
  # Known failure: least squares coverage 0.00, histogram coverage 0.40, integrated coverage
  # 0.00, least squares NEES 16.39 (too tight), histogram NEES 5.07 (too tight), integrated NEES
  # 19.75 (too tight). Why: without frames the calibration cannot see the logger's clock drift
  # (see the top): it neither corrects Kc, widens its interval nor says the result is
  # unreliable. With the camera's frames it does (`calibrate --camera`).
  - name: clock_drift_1e4ppm_known_failure
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.logger.clock_drift_ppm: 10000
      calibrate.zero_rate_scale: true
    seeds: 20
    known_failure: true
    expect:
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
  # --- saturated_100dps -----------------------------------------------------------------------
  # A gyro that saturates at 100 deg/s while the swing peaks at 185 deg/s (the issue's clipped
  # gyro: before clipping was detected least squares gave the IDG-300 a Kc 15 % low and no
  # warning). The calibration finds the flat tops and fits only the swing after the last clipped
  # sample, below about 22 deg of amplitude. Expected (issue 11): coverage at least 0.9 on the
  # shorter swing, NEES in its band, the conclusion unchanged.
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.77 ... +0.87 %, coverage 0.90,
  # NEES 1.24, interval 1.41 % wide, +0.01 % against the reference; histogram -0.63 ... +0.65 %,
  # coverage 1.00, NEES 0.52, interval 2.07 % wide, +0.07 % against the reference; integrated
  # -0.77 ... +0.83 %, coverage 0.95, NEES 1.03, interval 1.48 % wide, +0.03 % against the
  # reference; |ZB error| <= 0.14 mV.
  # Re-measured 2026-12-25 with the integrator at 1e-7 (the truth moves by 0.004 deg at most):
  # least squares -0.73 ... +0.89 %, histogram -0.50 ... +0.91 %, integrated -0.73 ... +0.87 %;
  # the same seeds at 1e-6 gave the histogram 0.71 at worst: on this short swing a 20-seed
  # worst case is itself a draw. The histogram's limit is set again by the rule above
  # (0.91 x 1.3, rounded up: 1.2); the others hold.
  - name: saturated_100dps
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.board.gyro.axes.y.saturation_dps: 100
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 1.2}
      histogram_mode.scale_err_pct: {abs_max: 1.2}
      integrated.scale_err_pct: {abs_max: 1.1}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
  # --- logger_50hz ----------------------------------------------------------------------------
  # A logger at 50 Hz instead of 200: a quarter of the samples; the ZPLP (4 Hz / 8 Hz at 60 dB)
  # has 47 taps instead of 183 and the gyro's 140 Hz filter lies above the Nyquist frequency
  # (its noise aliases; the swing is at 0.76 Hz). Expected: as the reference.
  # Re-measured 2026-12-23 (the truth at the swing's temperature): histogram -0.51 ... +0.82 %,
  # whose limit is set again by the rule above (0.82 x 1.3, rounded up: 1.1).
  # Measured (2026-12-16 12:35 UTC, 20 seeds): least squares -0.46 ... +0.37 %, coverage 1.00,
  # NEES 0.92, interval 0.96 % wide, +0.00 % against the reference; histogram -0.54 ... +0.60 %,
  # coverage 1.00, NEES 0.69, interval 1.62 % wide, +0.03 % against the reference; integrated
  # -0.39 ... +0.27 %, coverage 1.00, NEES 0.69, interval 0.89 % wide, +0.00 % against the
  # reference; |ZB error| <= 0.15 mV.
  - name: logger_50hz
    scene: ../paper_idg500.yaml
    set:
      trial.release_deg: -40
      sensors.logger.sample_rate_Hz: 50
      calibrate.zero_rate_scale: true
    seeds: 20
    expect:
      verdict: out_of_spec
      polarity: inverted
      least_squares.scale_err_pct: {abs_max: 0.6}
      histogram_mode.scale_err_pct: {abs_max: 1.1}
      integrated.scale_err_pct: {abs_max: 0.6}
      least_squares.covers: {rate_min: 0.9}
      histogram_mode.covers: {rate_min: 0.9}
      integrated.covers: {rate_min: 0.9}
      least_squares.nees: {chi2_band: 0.95}
      histogram_mode.nees: {chi2_band: 0.95}
      integrated.nees: {chi2_band: 0.95}
      zero_bias_err_mV: {abs_max: 0.5}
