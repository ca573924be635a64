#pragma once
// Every sensor of the rig and the data logger as plain parameters (what scenes/ reads from the
// `sensors:` YAML section). Each field: unit in its name, default in its initializer (the
// presets' in presets.hpp); its range and doc, which the reader, validate(), truth.json and
// scenes/README.md use, are in its struct's list in suite_fields.hpp. "As-built" values are
// the true ones of this realisation (written to truth.json); "nominal" values are the
// datasheet's (what a lab would know).
// A zero error term is switched off; make_ideal() switches every error term off at once.
// Discrete-time forms of every term: docs/sensors.md. C++17, Eigen-free.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gyrorig::sensors {

inline constexpr double kNoRail = std::numeric_limits<double>::infinity();

// A Butterworth low-pass filter, exactly discretised at the internal rate (first-order hold).
struct FilterSpec {
  int order = 0;           // 0..4; 0 = no filter
  double corner_Hz = 0.0;  // Hz, > 0 and below the internal rate's Nyquist when order > 0
};

// The rotary potentiometer on the pivot. Wiper fraction u = 0.5 + (theta + offset) / travel
// + linearity error; clamped to [0, 1] at the ends of the electrical travel.
struct PotentiometerSpec {
  double supply_V = 3.3;                 // V, > 0: across the track
  double electrical_travel_deg = 300.0;  // deg, > 0: angle from one end of the track to the other
  double mounting_offset_deg = 0.0;      // deg: shaft angle at theta = 0, from mid-travel
  // %, -4..4: independent linearity, the amplitude L of the error L P3(x) (Legendre, x from
  // -1 to 1 over the travel: no straight-line part, largest at the track ends, slope change
  // -3 L at mid-travel), in % of the supply; the wiper stays on the track (docs/sensors.md).
  double linearity_pct = 0.0;
  double wiper_noise_V_per_rtHz = 0.0;  // V/sqrt(Hz), >= 0: white noise at the wiper
};

// The paper's differential op-amp stage between the wiper and the logger:
// out = output_offset + gain (wiper - reference) + (1 + gain)(input_offset + input noise).
struct OpAmpSpec {
  double nominal_gain = 3.0;            // 1, > 0: the design gain (what the lab knows)
  double gain = 3.0;                    // 1, > 0: as-built (resistor tolerances)
  double reference_V = 1.65;            // V: the inverting input (divider from the supply)
  double output_offset_V = 1.65;        // V: output level for wiper = reference
  double input_offset_V = 0.0;          // V: op-amp input offset voltage
  double input_noise_V_per_rtHz = 0.0;  // V/sqrt(Hz), >= 0: input-referred voltage noise
  double rail_low_V = -kNoRail;         // V: output saturates here (below rail_high_V)
  double rail_high_V = kNoRail;         // V
  FilterSpec lpf;                       // output low-pass (RC at the output)
};

// One output of a rate gyro. Rate-domain terms are in degrees per second.
struct GyroAxisSpec {
  std::string output = "y";                // channel suffix: <board>_gyro_<output> (x, y, x45, y45)
  int sense_axis = 1;                      // 0..2: the chip axis it senses (x, y, z); x45 senses x
  bool logged = true;                      // wired to the logger
  double nominal_scale_V_per_dps = 0.002;  // V/(deg/s), != 0: datasheet sensitivity
  double scale_tolerance_pct = 0.0;        // %, >= 0: datasheet tolerance of the sensitivity
  double scale_V_per_dps = 0.002;          // V/(deg/s), != 0: as-built; negative = inverted output
  double nominal_zero_rate_V = 1.5;        // V: datasheet zero-rate output
  double zero_rate_V = 1.5;         // V: as-built zero-rate output at the reference temperature
  double full_scale_dps = 500.0;    // deg/s, > 0: datasheet range (nonlinearity reference)
  double saturation_dps = kNoRail;  // deg/s, > 0: the rate signal clips at +-this
  double rail_low_V = -kNoRail;     // V: output rails (below rail_high_V)
  double rail_high_V = kNoRail;     // V
  double noise_density_dps_per_rtHz = 0.0;     // deg/s/sqrt(Hz), >= 0: white rate noise N
  double bias_instability_dps = 0.0;           // deg/s, >= 0: flicker floor B (Allan 0.664 B)
  double bias_instability_tau_min_s = 0.1;     // s, > 0: shortest correlation time of the floor
  double bias_instability_tau_max_s = 1000.0;  // s, > tau_min: longest correlation time
  double rate_random_walk_dps_per_rts = 0.0;   // (deg/s)/sqrt(s), >= 0: rate random walk K
  double bias_tc_dps_per_C = 0.0;              // deg/s/degC: zero-rate drift with temperature
  double scale_tc_pct_per_C = 0.0;             // %/degC: sensitivity drift with temperature
  double nonlinearity_pct_fs = 0.0;  // % of full scale, >= 0: cubic, best-straight-line definition
  // ppm: (K+ - K-) / K, the scale for positive rates K (1 + a/2), for negative K (1 - a/2)
  // (IEEE Std 952's scale-factor asymmetry); 0 assumed, as no datasheet of the parts gives it.
  double scale_asymmetry_ppm = 0.0;
  // %: sensitivity to the rates about the chip's other axes, % of the main sensitivity; the
  // component of the own axis must be 0.
  std::array<double, 3> cross_axis_pct{0.0, 0.0, 0.0};
  // deg/s per g of specific force along the chip's x, y, z (linear-acceleration sensitivity).
  std::array<double, 3> g_sensitivity_dps_per_g{0.0, 0.0, 0.0};
  FilterSpec lpf;  // the built-in output low-pass filter
};

struct GyroSpec {
  std::string part = "IDG-300";
  // deg: the chip's rotation on the board (body-fixed x-y-z), common to its axes.
  std::array<double, 3> misalignment_deg{0.0, 0.0, 0.0};
  std::vector<GyroAxisSpec> axes;  // in the part's output order
};

// One axis of a ratiometric accelerometer (specific force in standard g = 9.80665 m/s^2).
struct AccelAxisSpec {
  std::string output = "x";  // channel suffix: <board>_accel_<output>
  int sense_axis = 0;        // 0..2
  bool logged = true;
  double nominal_scale_V_per_g = 0.3;     // V/g, != 0: datasheet at the board's supply
  double scale_V_per_g = 0.3;             // V/g, != 0: as-built
  double nominal_zero_g_V = 1.5;          // V: datasheet zero-g output (supply / 2)
  double zero_g_V = 1.5;                  // V: as-built
  double noise_density_g_per_rtHz = 0.0;  // g/sqrt(Hz), >= 0: white noise (Allan convention)
  double range_g = kNoRail;               // g, > 0: the sensed force clips at +-this
  double rail_low_V = -kNoRail;           // V: output rails
  double rail_high_V = kNoRail;           // V
  std::array<double, 3> cross_axis_pct{0.0, 0.0, 0.0};  // %, own component 0
  FilterSpec lpf;  // output low-pass (the board's filter capacitor)
};

struct AccelSpec {
  std::string part = "ADXL330";
  std::array<double, 3> misalignment_deg{0.0, 0.0, 0.0};  // deg, body-fixed x-y-z
  std::vector<AccelAxisSpec> axes;
};

// The IMU breakout on the arm: its frame is the rig's IMU board frame I.
struct BoardSpec {
  std::string name = "idg300";            // channel prefix; equals the rig's imu.board
  double supply_V = 3.0;                  // V, > 0: the accelerometer is ratiometric to it
  double temperature_C = 25.0;            // degC: board temperature at t = 0
  double temperature_ramp_C_per_s = 0.0;  // degC/s: linear warm-up (0: constant)
  double reference_temperature_C = 25.0;  // degC: where zero_rate_V and scale hold
  GyroSpec gyro;
  AccelSpec accel;
};

// The paper's customised logger: a multiplexed ADC on a crystal clock.
struct LoggerSpec {
  double sample_rate_Hz = 200.0;  // Hz, > 0, at most the internal rate
  int adc_bits = 12;              // 1..24
  double vref_V = 3.3;            // V, > 0: the ADC's reference
  double input_min_V = 0.0;       // V: the input range mapped onto the codes; clips outside
  double input_max_V = 3.3;       // V, > input_min_V
  // s, >= 0: channel k of the multiplexer is sampled k * skew after channel 0.
  double channel_skew_s = 0.0;
  double clock_offset_s = 0.0;   // s, >= 0: true time of the first sample
  double clock_drift_ppm = 0.0;  // ppm, > -1e6: true sample period = (1 + drift) / rate
  FilterSpec anti_alias;         // optional anti-alias filter ahead of every input
};

// An incremental optical encoder on the pivot, decoded x4 by a counter the logger latches at
// its tick: counts = floor(4 lines (apparent angle from the index) / 2 pi), the apparent angle
// carrying the disc's eccentricity and the per-line interpolation error; a decoder cannot
// follow more than max_count_frequency_Hz line cycles per second and flags the samples where it
// missed counts (docs/sensors.md, "Encoder"). Defaults: a 2500-line kit encoder of the US
// Digital E2 / Broadcom HEDS-5540 (HEDS-9140 module) kind; "assumed" where no datasheet says.
struct EncoderSpec {
  int lines_per_rev = 2500;  // lines (cycles) per revolution; x4: 4 counts per line (E2-2500)
  // deg: the pendulum angle theta at the index pulse, where the counter was zeroed before the
  // recording (homing); assumed 0.
  double index_angle_deg = 0.0;
  // arcsec, >= 0: once-per-turn error A sin(phi + phase); HEDS-9140 position error, typical
  // 10 arcmin, taken as all eccentricity (its form assumed).
  double eccentricity_arcsec = 600.0;
  double eccentricity_phase_deg = 0.0;  // deg: assumed
  // Read heads on the disc: 1, or 2 diametrically opposite, whose counts the counter sums.
  // The disc's offset from the shaft moves the pattern one way under one head and the other
  // way under the other, so the once-per-turn error cancels in the sum (the heads' placement
  // taken as exact: assumed); the per-line errors do not. The E2 and HEDS kits have one head.
  int read_heads = 1;
  // arcsec, >= 0: per-line error B sin(lines phi); HEDS-9140 state width error, typical 10
  // electrical degrees = 10/360 of a line = 14.4 arcsec at 2500 lines (its form assumed).
  double interpolation_error_arcsec = 14.4;
  // Hz, > 0 (infinity: no limit): line cycles per second the module follows (E2, 2000-3999
  // lines: 360 kHz frequency response); faster, counts are missed.
  double max_count_frequency_Hz = 360e3;
  double latency_s = 0.0;  // s, >= 0: counter latched this long after the shaft angle; assumed
};

// What the static pot calibration takes as each hold's angle: the protractor's set angle, the
// board's accelerometer as an inclinometer (the in-plane gravity angle), or both combined.
enum class StaticReference { kProtractor, kAccelerometer, kBoth };

inline std::array<std::pair<StaticReference, const char*>, 3> enum_names(StaticReference) {
  return {{{StaticReference::kAccelerometer, "accelerometer"},
           {StaticReference::kProtractor, "protractor"},
           {StaticReference::kBoth, "both"}}};
}

// The board's accelerometer at the static holds: its two axes spanning the swing plane are
// averaged over each hold, and the six-position pre-calibration (the board off the arm, laid
// on each face of a square block) gives each axis' zero-g output and sensitivity vector.
struct AccelTiltSpec {
  StaticReference reference = StaticReference::kAccelerometer;
  double average_s = 2.0;             // s, > 0: the accelerometer's samples averaged per hold
  double six_position_hold_s = 10.0;  // s, > 0: logged per face of the pre-calibration
  // deg, >= 0: how far the board sits off each face's nominal orientation (assumed: a board
  // pressed onto a machined block, 0.1 deg).
  double six_position_setting_std_deg = 0.1;
};

// The static potentiometer calibration: the pendulum held at protractor angles.
struct PotStaticSpec {
  double angle_min_deg = -40.0;
  double angle_max_deg = 40.0;         // >= angle_min_deg
  double angle_step_deg = 10.0;        // > 0
  int trials = 5;                      // 1..1000
  double hold_s = 2.0;                 // s, > 0: logged per angle
  double angle_setting_std_deg = 0.0;  // deg, >= 0: how well the protractor is set per hold
  // Absent: the protractor alone (the paper's); given: the accelerometer is recorded too.
  std::optional<AccelTiltSpec> accelerometer;
};

struct SuiteSpec {
  PotentiometerSpec potentiometer;
  OpAmpSpec opamp;
  BoardSpec board;
  LoggerSpec logger;
  PotStaticSpec pot_static;
  std::optional<EncoderSpec> encoder;  // absent: the rig has no encoder (the paper's)
};

// Every error term off: noise, drifts, temperature coefficients, nonlinearity, cross-axis,
// misalignment, g-sensitivity, filters, saturation and rails, the pot's offset and linearity,
// the op-amp's offset, the logger's skew, clock offset, drift and anti-alias filter, the
// protractor error, the encoder's eccentricity, interpolation error, latency and count
// frequency limit. Kept: as-built sensitivities and zero outputs, the ADC and its range, the
// encoder's lines (its counts' quantisation) and index.
SuiteSpec make_ideal(SuiteSpec spec);

// Throws core::InputError ("board.gyro.axes.y.lpf.corner_Hz: ...") on any parameter out of its
// bounds or a filter at or above the Nyquist frequency of internal_rate_Hz.
void validate(const SuiteSpec& spec, double internal_rate_Hz);
// The same without the checks that need the internal rate (what a scene file alone decides).
void validate_bounds(const SuiteSpec& spec);

// The protractor angles of the static calibration, from angle_min_deg up to angle_max_deg.
std::vector<double> pot_static_angles_deg(const PotStaticSpec& spec);

}  // namespace gyrorig::sensors
