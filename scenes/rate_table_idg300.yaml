# The IDG-300 board of scenes/paper_idg300.yaml on a single-axis rate table instead of the
# pendulum: the rig the paper offers the pendulum as a cheap alternative to. The board lies
# on the platter with its Y gyro (the paper's YR axis) along the table's axis, 5 cm from it,
# and the table steps through +-10 ... +-300 deg/s (IEEE Std 952's rate-transfer test), each
# rate held 10 s after a 2 s ramp. The table's own errors are assumed, for a mid-range
# commercial table: 10 ppm rms rate stability, a 5 ppm ripple at once a second (a drive's
# cogging), 0.01 deg axis tilt and a 0.02 deg wobble of the platter. The sensors are the
# paper board's, so `gyrorig calibrate` can be compared with the pendulum on the same gyro.
scene:
  name: rate_table_idg300
  description: The IDG-300 board on a rate table, +-10 ... +-300 deg/s steps.
seed: 1

rig:
  type: rate_table
  board: idg300
  sensitive_axis: y         # the board's Y gyro along the table axis, as on the pendulum
  radius_m: 0.05            # board centre from the axis: 0.14 g centripetal at 300 deg/s
  height_m: 0.02
  rest_s: 5.0               # at zero rate before the first step and after the last
  settle_s: 1.0             # dropped at each end of a dwell, beyond the ramp
  steps:
    - {rate_dps: 10, ramp_s: 2, dwell_s: 10}
    - {rate_dps: -10, ramp_s: 2, dwell_s: 10}
    - {rate_dps: 20, ramp_s: 2, dwell_s: 10}
    - {rate_dps: -20, ramp_s: 2, dwell_s: 10}
    - {rate_dps: 50, ramp_s: 2, dwell_s: 10}
    - {rate_dps: -50, ramp_s: 2, dwell_s: 10}
    - {rate_dps: 100, ramp_s: 2, dwell_s: 10}
    - {rate_dps: -100, ramp_s: 2, dwell_s: 10}
    - {rate_dps: 200, ramp_s: 2, dwell_s: 10}
    - {rate_dps: -200, ramp_s: 2, dwell_s: 10}
    - {rate_dps: 300, ramp_s: 2, dwell_s: 10}
    - {rate_dps: -300, ramp_s: 2, dwell_s: 10}
  rate_stability_ppm: 10    # assumed: a mid-range table's rms rate error
  rate_ripple_ppm: 5
  rate_ripple_Hz: 1.0
  axis_tilt_deg: 0.01
  wobble_deg: 0.02

trial:  # the rate table takes the truth's rate and the integrator's accuracy from here
  internal_rate_Hz: 2000
  integrator_accuracy: 1.0e-8

sensors:  # the virtual sensors and the data logger (sensors/; scenes/README.md lists every key)
  # A key left out takes its preset (sensors/presets.cpp: datasheet values, and values no
  # source gives marked "assumed" there). The as-built values set here are this rig's truth,
  # written to truth.json; the recording carries only the datasheet's nominal values, and
  # `gyrorig calibrate` must find the as-built gyro scale and zero-rate output from it.
  potentiometer:
    supply_V: 3.3                 # the logger's 3.3 V rail: ratiometric with the ADC
    electrical_travel_deg: 300
    mounting_offset_deg: 1.2      # as-built: the shaft clamped 1.2 deg off mid-travel
    linearity_pct: 1.0            # independent linearity, % of the supply
    wiper_noise_V_per_rtHz: 2.0e-6
  opamp:  # the paper's differential stage between the wiper and the logger
    nominal_gain: 3.0
    gain: 2.97                    # as-built: 1 % resistors
    reference_V: 1.65
    output_offset_V: 1.65
    input_offset_V: 0.0012        # as-built
    input_noise_V_per_rtHz: 2.0e-8
    rail_low_V: 0.05
    rail_high_V: 3.25
    lpf: {order: 1, corner_Hz: 200}
  board:
    name: idg300                  # the rig's imu.board
    supply_V: 3.0
    temperature_C: 24.0
    temperature_ramp_C_per_s: 0.0
    gyro:
      preset: IDG-300
      misalignment_deg: [0.4, -0.3, 0.6]  # as-built: the chip sits a little askew
      axes:
        x:
          scale_V_per_dps: 0.00204
          zero_rate_V: 1.52       # the 1.52 V one user measured on an IDG-300
        y:
          # The paper's finding (its Table 1): this board's Y axis, the one aligned with the
          # pivot, runs at 1.9 mV/(deg/s) against the datasheet's 2.0. The as-built scale
          # 0.0019 V/(deg/s) and zero-rate output 1.487 V are what the calibration must find.
          scale_V_per_dps: 0.0019
          zero_rate_V: 1.487
    accel:
      preset: ADXL330
      axes:
        x: {scale_V_per_g: 0.297, zero_g_V: 1.508}
        y: {scale_V_per_g: 0.304, zero_g_V: 1.493}
        z: {scale_V_per_g: 0.295, zero_g_V: 1.521}
  logger:  # the paper's customised logger
    sample_rate_Hz: 200
    adc_bits: 12
    vref_V: 3.3
    input_min_V: 0.0
    input_max_V: 3.3
    channel_skew_s: 2.0e-5        # channels converted back to back
    clock_offset_s: 0.0
    clock_drift_ppm: 20           # as-built: an uncalibrated crystal
    anti_alias: {order: 0, corner_Hz: 0}
  pot_static:  # the static potentiometer calibration before the trials
    angle_min_deg: -40
    angle_max_deg: 40
    angle_step_deg: 10
    trials: 5
    hold_s: 2.0
    angle_setting_std_deg: 0.25   # how well a protractor angle is set by hand

