#pragma once
// The board's accelerometer as an inclinometer for the static pot calibration: the in-plane
// gravity angle at each hold, from the two accelerometer axes spanning the swing plane,
// through the six-position pre-calibration's zero-g outputs and sensitivity matrix
// (docs/calibrate.md, "The accelerometer as the static reference").
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace gyrorig::calib {

// pot_static.csv's accelerometer columns: the two axes spanning the swing plane, per hold.
struct AccelHolds {
  std::array<std::string, 2> columns;           // e.g. idg300_accel_x_V, idg300_accel_z_V
  std::array<int, 2> axis{0, 2};                // the board axis (0..2) each column senses
  std::vector<std::array<double, 2>> V, std_V;  // per hold (std_V may be empty)
  std::vector<int> line;                        // the file's line of each hold, for messages
  std::string where = "pot_static.csv";
};

// accel_six_position.csv: the board laid with +1 g and -1 g along each of its axes.
struct SixPositionTable {
  std::vector<std::string> position;          // "+x", "-x", ... each at most once
  std::vector<int> samples;                   // logged samples per face
  std::vector<std::string> columns;           // the accelerometer columns
  std::vector<std::vector<double>> V, std_V;  // per face, per column
  std::vector<int> line;
  std::string where = "accel_six_position.csv";
  // Per column: the noise's integrated autocorrelation time in samples (empty or 1: white), so
  // that a face's mean is known to std / sqrt(samples / tau). The board's filter capacitor
  // (the presets' 50 Hz pole) correlates samples 5 ms apart by 0.2, tau about 1.5, which
  // std / sqrt(samples) alone would miss; measured on the recording's rest, logged the same way.
  std::vector<double> tau_samples;
};

struct TiltReference {
  std::vector<double> angle_deg;      // per hold: the pendulum angle the accelerometer reads
  std::vector<double> angle_std_deg;  // per hold: from its own samples' scatter
  std::vector<double> in_plane_g;     // per hold: |in-plane gravity| through the calibration
  // holds x k: angle errors common to every hold (the pre-calibration's), one sd per column.
  Eigen::MatrixXd systematic_deg;
  std::array<double, 2> zero_g_V{};  // per tilt axis, from the six faces
  // Per tilt axis: the noise's correlation time the faces' standard errors used (1: white).
  std::array<double, 2> noise_correlation_samples{1.0, 1.0};
  Eigen::Matrix2d sensitivity_V_per_g = Eigen::Matrix2d::Zero();  // [axis][gravity along]
  double scale_mismatch_pct = 0.0;  // 100 (S11 / S00 - 1): what nominal scales would miss
  double angle_offset_deg = 0.0;    // the gravity angle at theta = 0 (set by the set angles)
  // The scatter of (accelerometer angle - protractor set angle) over the holds: the two
  // references' disagreement (the protractor's setting error and the accelerometer's noise).
  double minus_protractor_std_deg = 0.0;
};

// Smallest |in-plane gravity| a static hold may show: below it the board is not still or the
// columns are not the swing plane's axes.
inline constexpr double kMinInPlaneG = 0.5;

// handedness: +1 when gravity's angle atan2(f_axis1, f_axis0) grows with theta, -1 when it
// falls (from the pivot axis' direction in the board frame: pivot_axis_sign and the calibrated
// gyro's axis). set_angle_deg: the holds' protractor settings, whose mean places the zero
// (only the differences reach Kc). lsb_V: the ADC step (0: unknown), for a face that stays on
// one code. Throws core::InputError naming the file, line and column: a missing face, a
// non-finite value, an in-plane gravity below kMinInPlaneG, a singular sensitivity.
TiltReference tilt_reference(const AccelHolds& holds, const SixPositionTable& six, int handedness,
                             const std::vector<double>& set_angle_deg, double lsb_V);

// The handedness of axes (a, b) for a pivot axis along pivot_sign * e_pivot_axis: theta turns
// gravity by -theta about the pivot, so the angle about e_a x e_b falls when that is the pivot.
int tilt_handedness(int axis_a, int axis_b, int pivot_axis, int pivot_sign);

}  // namespace gyrorig::calib
