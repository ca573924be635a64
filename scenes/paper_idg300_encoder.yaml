# The paper's rig (Tee et al., "Dynamic calibration of a gyroscope using a compound
# pendulum") with the IDG-300 board, as paper_idg300.yaml, plus an incremental optical
# encoder on the pivot as a second angle reference (issue 20): 2500 lines decoded x4 (10000
# counts per revolution, a count every 0.036 deg) with 20 arcsec of eccentricity. Everything
# but the name and the `sensors.encoder` section is paper_idg300.yaml's; the potentiometer
# stays, so calibration.json reports each gyro against both references.
#
# The paper gives no dimensions. Every size, mass and loss below is CHOSEN (assumed) for a
# plausible bench pendulum (paper_idg300.yaml says why); the encoder's disc and module add
# no mass or friction to the physics (assumed: a kit encoder's disc is a few grams).
scene:
  name: paper_idg300_encoder
  description: >-
    The paper's compound pendulum with the IDG-300 board and a 2500-line x4 optical encoder
    on the pivot, released at -40 deg.
seed: 1

rig:
  arm:  # 6 x 25 mm aluminium flat bar (assumed), 0.53 m long: 0.215 kg
    length_m: 0.50          # pivot axis to the far end
    overhang_m: 0.03        # above the pivot axis
    width_m: 0.025          # in the swing plane
    thickness_m: 0.006      # along the pivot axis
    density_kg_m3: 2700     # aluminium
    color_rgb: [0.75, 0.76, 0.78]
  bob:  # steel disc, 60 mm across, 25 mm thick, slotted onto the bar (assumed): 0.55 kg
    shape: cylinder
    radius_m: 0.03
    length_m: 0.025
    axis_along_arm: false   # the disc's axis is the pivot axis
    mass_kg: 0.55
    distance_m: 0.45
    offset_z_m: 0.0
    color_rgb: [0.55, 0.57, 0.62]
  dead_weights: []
  imu:  # the 5DOF breakout on an aluminium bracket, on the front face of the arm
    board: idg300
    distance_m: 0.30
    offset_z_m: 0.0205      # bracket edge on the arm's front face: 0.003 + 0.035 / 2
    mass_kg: 0.008          # assumed: a small PCB with pin headers
    size_x_m: 0.03
    size_y_m: 0.03
    size_z_m: 0.0016
    # Board +y along the pivot axis (the paper's "Z-X plane, YR axis"), component side
    # facing up the arm.
    mounting_rpy_deg: [-90, 0, 180]
    bracket_mass_kg: 0.012  # assumed: 35 x 35 x 3 mm aluminium plate with screws
    bracket_size_x_m: 0.035
    bracket_size_y_m: 0.035
    bracket_size_z_m: 0.003
  pivot:
    # Assumed losses: grease in two small ball bearings and the potentiometer's wiper
    # (viscous), the wiper and seals' breakaway torque (Coulomb, about 0.1 N*cm, typical of
    # a conductive-plastic potentiometer), and the air drag on the bob and the bar.
    viscous_Nms_per_rad: 0.011
    coulomb_Nm: 0.001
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
    tilt_x_deg: 0.0         # levelled with an electronic spirit level, as in the paper
    tilt_z_deg: 0.0

trial:
  release_deg: -40          # the paper's stopper
  rest_s: 5.0               # held at the stopper before release, recorded
  max_duration_s: 120
  stop_amplitude_deg: 0.5   # "until the pendulum stops gradually"
  post_stop_s: 0.0
  internal_rate_Hz: 2000
  integrator_accuracy: 1.0e-7   # the anharmonic Kc reads the period law: 1e-6 moved it +0.018 %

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
  encoder:  # a kit encoder on the axle (US Digital E2 / HEDS-5540 kind; docs/sensors.md)
    lines_per_rev: 2500           # x4: 10000 counts per revolution
    index_angle_deg: 0.0          # homed on the index at the hanging position
    eccentricity_arcsec: 20       # as-built: the disc centred to about 1 um at 11 mm radius
    eccentricity_phase_deg: 0.0   # assumed
    interpolation_error_arcsec: 14.4  # HEDS-9140 state width error, 10 electrical deg
    max_count_frequency_Hz: 360000    # E2, 2000-3999 lines
    latency_s: 0.0                # assumed: the counter latched at the logger's tick

camera:  # the virtual camera, a third angle reference beside the potentiometer (renders/)
  eye_m: [0.75, 0.22, 1.00]     # front right and above: the arm is seen past the front post
  target_m: [0.0, -0.30, 0.0]   # mid-height of the rig, on the pivot axis' plane
  up: [0, 1, 0]
  fov_y_deg: 34
  width_px: 640
  height_px: 480
  supersample: 2                # 2 x 2 samples a pixel, box-filtered
  background_rgb: [0.93, 0.94, 0.96]
  overlay: true                 # time and angle in the corner
  light:
    direction: [-0.45, -0.65, -0.75]  # travelling down, left and away from the camera
    color_rgb: [1, 1, 1]
    ambient: 0.35
    specular: 0.15
  markers:  # flat unlit discs the optical tracker finds by colour
    enabled: true
    radius_m: 0.009
    arm_distance_m: 0.38        # on the arm's front face, between the IMU board and the bob
    arm_color_rgb: [1, 0, 1]    # magenta
    pivot_color_rgb: [0, 1, 1]  # cyan, on the front post's face at the pivot axis
