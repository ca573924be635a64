# Does a 16-bit logger pay? Logger sample rate x ADC resolution; the physics is shared by
# every case (only the sensors differ).
sweep:
  name: logger
  description: Logger sample rate x ADC bits on the paper rig (IDG-300).
base: ../paper_idg300.yaml
seeds: 3
grid:
  sensors.logger.sample_rate_Hz: [100, 200, 500]
  sensors.logger.adc_bits: [10, 12, 16]
objective: {minimize: least_squares.ci95_width_pct}
