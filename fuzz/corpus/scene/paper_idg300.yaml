scene:
  name: paper_idg300
  description: The paper's compound pendulum with the IDG-300 board, released at -40 deg.
seed: 1

rig:
  arm:
    length_m: 0.50
    overhang_m: 0.03
    width_m: 0.025
    thickness_m: 0.006
    density_kg_m3: 2700
    color_rgb: [0.75, 0.76, 0.78]
  bob:
    shape: cylinder
    radius_m: 0.03
    length_m: 0.025
    axis_along_arm: false
    mass_kg: 0.55
    distance_m: 0.45
    offset_z_m: 0.0
    color_rgb: [0.55, 0.57, 0.62]
  dead_weights: []
  imu:
    board: idg300
    distance_m: 0.30
    offset_z_m: 0.0205
    mass_kg: 0.008
    size_x_m: 0.03
    size_y_m: 0.03
    size_z_m: 0.0016
    mounting_rpy_deg: [-90, 0, 180]
    bracket_mass_kg: 0.012
    bracket_size_x_m: 0.035
    bracket_size_y_m: 0.035
    bracket_size_z_m: 0.003
  pivot:
    viscous_Nms_per_rad: 0.011
    coulomb_Nm: 0.001
    coulomb_smoothing_rad_s: 0.01
    air_drag_Nms2_per_rad2: 0.0002
    axle_radius_m: 0.004
  frame:
    pivot_height_m: 0.65
    base_size_x_m: 0.40
    base_size_y_m: 0.02
    base_size_z_m: 0.25
    post_size_m: 0.03
    post_gap_m: 0.08
    potentiometer_radius_m: 0.015
  environment:
    gravity_m_s2: 9.81
    tilt_x_deg: 0.0
    tilt_z_deg: 0.0

trial:
  release_deg: -40
  rest_s: 5.0
  max_duration_s: 120
  stop_amplitude_deg: 0.5
  post_stop_s: 0.0
  internal_rate_Hz: 2000
  integrator_accuracy: 1.0e-6

sensors:
  potentiometer:
    supply_V: 3.3
    electrical_travel_deg: 300
    mounting_offset_deg: 1.2
    linearity_pct: 1.0
    wiper_noise_V_per_rtHz: 2.0e-6
  opamp:
    nominal_gain: 3.0
    gain: 2.97
    reference_V: 1.65
    output_offset_V: 1.65
    input_offset_V: 0.0012
    input_noise_V_per_rtHz: 2.0e-8
    rail_low_V: 0.05
    rail_high_V: 3.25
    lpf: {order: 1, corner_Hz: 200}
  board:
    name: idg300
    supply_V: 3.0
    temperature_C: 24.0
    temperature_ramp_C_per_s: 0.0
    gyro:
      preset: IDG-300
      misalignment_deg: [0.4, -0.3, 0.6]
      axes:
        x:
          scale_V_per_dps: 0.00204
          zero_rate_V: 1.52
        y:
          scale_V_per_dps: 0.0019
          zero_rate_V: 1.487
    accel:
      preset: ADXL330
      axes:
        x: {scale_V_per_g: 0.297, zero_g_V: 1.508}
        y: {scale_V_per_g: 0.304, zero_g_V: 1.493}
        z: {scale_V_per_g: 0.295, zero_g_V: 1.521}
  logger:
    sample_rate_Hz: 200
    adc_bits: 12
    vref_V: 3.3
    input_min_V: 0.0
    input_max_V: 3.3
    channel_skew_s: 2.0e-5
    clock_offset_s: 0.0
    clock_drift_ppm: 20
    anti_alias: {order: 0, corner_Hz: 0}
  pot_static:
    angle_min_deg: -40
    angle_max_deg: 40
    angle_step_deg: 10
    trials: 5
    hold_s: 2.0
    angle_setting_std_deg: 0.25

camera:
  eye_m: [0.75, 0.22, 1.00]
  target_m: [0.0, -0.30, 0.0]
  up: [0, 1, 0]
  fov_y_deg: 34
  width_px: 640
  height_px: 480
  supersample: 2
  background_rgb: [0.93, 0.94, 0.96]
  overlay: true
  light:
    direction: [-0.45, -0.65, -0.75]
    color_rgb: [1, 1, 1]
    ambient: 0.35
    specular: 0.15
  markers:
    enabled: true
    radius_m: 0.009
    arm_distance_m: 0.38
    arm_color_rgb: [1, 0, 1]
    pivot_color_rgb: [0, 1, 1]
