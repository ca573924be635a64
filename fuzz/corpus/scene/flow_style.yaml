scene: {name: flow, description: "all on few lines"}
seed: 42
rig: {arm: {length_m: 0.4, mass_kg: 0.2}, bob: {shape: sphere, radius_m: 0.02, mass_kg: 0.3, distance_m: 0.35}, imu: {board: idg500}, dead_weights: [{shape: cylinder, radius_m: 0.01, length_m: 0.02, mass_kg: 0.05, distance_m: 0.2, axis_along_arm: true}]}
trial: {release_deg: -20, rest_s: 1, max_duration_s: 10}
sensors: {logger: {sample_rate_Hz: 100, adc_bits: 10}, opamp: {lpf: {order: 2, corner_Hz: 50}}}
camera: {width_px: 64, height_px: 48, supersample: 1, overlay: false}
