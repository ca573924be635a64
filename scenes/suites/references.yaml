# Issue 20's targets for the references as a validation suite (gyrorig validate
# scenes/suites/references.yaml; keys and criteria: docs/validate.md). Each case is the paper's
# IDG-300 rig over 20 seeds of the sensors' noise, judged against truth.json's scale at the
# swing's temperature: the default (every Kc at zero rate) and the line's slope through the
# swing (calibrate.zero_rate_scale: false) with the paper's protractor, a 0.05 deg one and an
# exact one, and the accelerometer as the static reference (paper_idg300_tilt.yaml). The targets
# say coverage 0.93-0.97 over 100 seeds; over 20 an honest interval misses three or more in
# 7.5 % of suites, so the criterion is coverage at least 0.85 and the NEES inside its chi-square
# 95 % band ([0.480, 1.708]). Limits on |error| are the measured worst case over the 20 seeds
# plus 30 %, rounded up to 0.01 % (scripts/measure_suite.py scenes/suites/references.yaml prints
# every number). The encoder rig (paper_idg300_encoder.yaml) is judged on its encoder.* metrics,
# the same methods against the encoder (docs/validate.md): 20 seeds at zero rate, worst |error|
# 0.0192 %, coverage 0.95, NEES 1.02; the line 0.136 %, coverage 0.00, NEES 452 (measured
# 2026-12-24 with `gyrorig validate`; over 100 seeds, monte_carlo_seeds, the zero-rate interval
# covered 0.91: the 20″ eccentricity's −0.0095 % is a bias no fit of one swing sees; 0.97 since
# every interval carries the stated eccentricity as the encoder's scale uncertainty). Its
# all_references.* metrics are least squares over the pot and the encoder at once (docs/
# calibrate.md, "Every reference at once"): worst |error| 0.0188 %, coverage 1.00, NEES 0.614
# over the same 20 seeds (2026-12-24, `gyrorig validate`; over 100 seeds coverage 0.96).
# With two read heads (encoder_two_heads) the eccentricity cancels: worst |error| 0.0127 %,
# coverage 1.00, NEES 0.500 (0.488 before the bootstrap's runs became whole periods,
# 2026-12-25), at the band's lower edge. That is these 20 seeds: their spread is 0.0067 %
# against 0.0084 % over 400 seeds of the same case, where the NEES is 0.89, inside its band
# (0.77 before; docs/calibrate.md, "Why the intervals were wider than the error"). Over 100
# seeds, monte_carlo_seeds: mean -0.0025 %, rms 0.0092 %, coverage 0.98.
#
# Expected failures, each in its own `<case>_known_failure`: the line's slope (the gyro's cubic
# bend puts it 0.13 % above the scale at zero rate, which its interval does not carry: coverage
# 0.80, 0.15 and 0.00 with the paper's, the 0.05 deg and the exact protractor here, 0.00 against
# the encoder). It was the default until 2026-12-24; the default is now the scale at zero rate.
# Measured 2026-12-23 (scripts/measure_suite.py, 20 seeds; the limits' worst cases): least
# squares' worst |error| 0.66 % (paper, line), 0.43 % (paper, zero rate), 0.23 / 0.091 %
# (0.05 deg, line / zero rate), 0.146 / 0.015 % (exact), 0.032 % (tilt, zero rate); coverage at
# zero rate 0.95, 0.90, 1.00 and 0.95, NEES 1.39, 1.28, 0.57 and 1.00. Over 100 seeds
# (monte_carlo_seeds, other seeds) the tilt reference's zero-rate interval covers 0.89 (0.84
# before the cubic was drawn with each bootstrap replicate), below the target: its
# reference-scale line under-counts the accelerometer's common errors; these 20 seeds do not
# show it. After the bootstrap's runs became whole periods (2026-12-25, `gyrorig validate`, the
# same seeds, no |error| moves): zero-rate coverage 0.95, 0.95, 1.00 and 0.95, NEES 1.33, 1.20,
# 0.51 and 0.88; the encoder's 0.63 and all_references' 0.67.
suite:
  name: references
  description: >-
    The paper's IDG-300 rig with a better static reference (protractor 0.05 deg, exact, the
    board's accelerometer): least squares' error and the honesty of its interval, the default
    Kc at zero rate and the line's slope.
cases:
  - name: protractor_paper
    scene: ../paper_idg300.yaml
    seeds: 20
    expect:
      least_squares.scale_err_pct: {abs_max: 0.56}
      least_squares.covers: {rate_min: 0.85}
      least_squares.nees: {chi2_band: 0.95}
  - name: protractor_paper_line
    scene: ../paper_idg300.yaml
    set: {calibrate.zero_rate_scale: false}
    seeds: 20
    expect:
      least_squares.scale_err_pct: {abs_max: 0.86}
  - name: protractor_paper_line_known_failure
    scene: ../paper_idg300.yaml
    set: {calibrate.zero_rate_scale: false}
    seeds: 20
    known_failure: true
    expect:
      least_squares.covers: {rate_min: 0.85}
      least_squares.nees: {chi2_band: 0.95}
  - name: protractor_005
    scene: ../paper_idg300.yaml
    set: {sensors.pot_static.angle_setting_std_deg: 0.05}
    seeds: 20
    expect:
      least_squares.scale_err_pct: {abs_max: 0.12}
      least_squares.covers: {rate_min: 0.85}
      least_squares.nees: {chi2_band: 0.95}
  - name: protractor_005_line
    scene: ../paper_idg300.yaml
    set: {sensors.pot_static.angle_setting_std_deg: 0.05, calibrate.zero_rate_scale: false}
    seeds: 20
    expect:
      least_squares.scale_err_pct: {abs_max: 0.31}
  - name: protractor_005_line_known_failure
    scene: ../paper_idg300.yaml
    set: {sensors.pot_static.angle_setting_std_deg: 0.05, calibrate.zero_rate_scale: false}
    seeds: 20
    known_failure: true
    expect:
      least_squares.covers: {rate_min: 0.85}
      least_squares.nees: {chi2_band: 0.95}
  - name: protractor_exact
    scene: ../paper_idg300.yaml
    set: {sensors.pot_static.angle_setting_std_deg: 0}
    seeds: 20
    expect:
      least_squares.scale_err_pct: {abs_max: 0.02}
      least_squares.covers: {rate_min: 0.85}
      least_squares.nees: {chi2_band: 0.95}
  - name: protractor_exact_line
    scene: ../paper_idg300.yaml
    set: {sensors.pot_static.angle_setting_std_deg: 0, calibrate.zero_rate_scale: false}
    seeds: 20
    expect:
      least_squares.scale_err_pct: {abs_max: 0.19}
  - name: protractor_exact_line_known_failure
    scene: ../paper_idg300.yaml
    set: {sensors.pot_static.angle_setting_std_deg: 0, calibrate.zero_rate_scale: false}
    seeds: 20
    known_failure: true
    expect:
      least_squares.covers: {rate_min: 0.85}
      least_squares.nees: {chi2_band: 0.95}
  - name: tilt
    scene: ../paper_idg300_tilt.yaml
    seeds: 20
    expect:
      least_squares.scale_err_pct: {abs_max: 0.05}
      least_squares.covers: {rate_min: 0.85}
      least_squares.nees: {chi2_band: 0.95}
  - name: encoder
    scene: ../paper_idg300_encoder.yaml
    seeds: 20
    expect:
      encoder.least_squares.scale_err_pct: {abs_max: 0.03}
      encoder.least_squares.covers: {rate_min: 0.85}
      encoder.least_squares.nees: {chi2_band: 0.95}
      all_references.least_squares.scale_err_pct: {abs_max: 0.03}
      all_references.least_squares.covers: {rate_min: 0.85}
      all_references.least_squares.nees: {chi2_band: 0.95}
  - name: encoder_two_heads
    scene: ../paper_idg300_encoder.yaml
    set: {sensors.encoder.read_heads: 2}
    seeds: 20
    expect:
      encoder.least_squares.scale_err_pct: {abs_max: 0.02}
      encoder.least_squares.covers: {rate_min: 0.85}
      encoder.least_squares.nees: {chi2_band: 0.95}
  - name: encoder_line
    scene: ../paper_idg300_encoder.yaml
    set: {calibrate.zero_rate_scale: false}
    seeds: 20
    expect:
      encoder.least_squares.scale_err_pct: {abs_max: 0.18}
  - name: encoder_line_known_failure
    scene: ../paper_idg300_encoder.yaml
    set: {calibrate.zero_rate_scale: false}
    seeds: 20
    known_failure: true
    expect:
      encoder.least_squares.covers: {rate_min: 0.85}
      encoder.least_squares.nees: {chi2_band: 0.95}
