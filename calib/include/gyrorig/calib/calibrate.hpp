#pragma once
// The whole calibration of one recording: the paper's method step by step, the estimators
// beyond it, their uncertainties and the verdicts. Works on in-memory signals only; knows
// nothing of files, of the simulator or of any truth.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/anharmonic.hpp"
#include "gyrorig/calib/clipping.hpp"
#include "gyrorig/calib/cramer_rao.hpp"
#include "gyrorig/calib/estimate.hpp"
#include "gyrorig/calib/histogram_mode.hpp"
#include "gyrorig/calib/output_filter.hpp"
#include "gyrorig/calib/pendulum_id.hpp"
#include "gyrorig/calib/pointwise_scale.hpp"
#include "gyrorig/calib/pot_static.hpp"
#include "gyrorig/calib/reference_combination.hpp"
#include "gyrorig/calib/residuals.hpp"
#include "gyrorig/calib/scale_estimate.hpp"
#include "gyrorig/calib/uncertainty_budget.hpp"
#include "gyrorig/calib/verdict.hpp"
#include "gyrorig/calib/zero_bias.hpp"
#include "gyrorig/calib/zero_rate_scale.hpp"
#include "gyrorig/calib/zplp.hpp"

namespace gyrorig::calib {

struct GyroSignal {
  std::string name;   // channel name, e.g. "idg300_gyro_y"
  Eigen::VectorXd V;  // volts, one per sample
  GyroDatasheet datasheet;
  // +1 when the gyro's sensing axis points along the pivot's +z (positive theta), -1 when
  // the lab mounted it the other way: every Kc is then the sensitivity about the chip's own
  // axis, sign * dV / d(theta dot), and the polarity is the chip's, not the mounting's.
  int pivot_axis_sign = 1;
};

// An incremental encoder's latched counts: an angle reference whose scale is exact (the
// disc's counts per revolution), so it needs no static calibration.
struct EncoderCounts {
  Eigen::VectorXd counts;  // whole numbers, one per sample of t_s
  int counts_per_rev = 0;  // x4 counts per revolution, > 0
  // The stated once-per-turn error (the module's datasheet), for the uncertainty budget;
  // absent: not stated, and the budget says so.
  std::optional<double> eccentricity_arcsec;
};

struct CalibrationInput {
  Eigen::VectorXd t_s;  // uniform logger time stamps, increasing
  Eigen::VectorXd pot_V;
  std::vector<GyroSignal> gyros;
  std::vector<TimeWindow> rest_periods;  // where the pendulum is still (at least one)
  std::optional<double> release_t_s;     // estimated from the swing when absent
  double pot_lsb_V = 0.0;                // ADC step of the pot channel (0: unknown)
  double gyro_lsb_V = 0.0;               // ADC step of the gyro channels (0: unknown)
  // The potentiometer calibration: a static table (fitted here), or a fit given directly.
  std::optional<PotStaticTable> pot_static;
  std::optional<PotFit> pot_given;
  // Present: every gyro is also calibrated against the encoder (CalibrationResult::encoder).
  std::optional<EncoderCounts> encoder;
  // Set by the encoder's own pass: the angle is the encoder's, its scale exact, with this
  // stated eccentricity (the uncertainty budget's reference lines).
  bool reference_is_encoder = false;
  std::optional<double> reference_eccentricity_arcsec;
  // Set when the times were moved onto an outside clock (logger_clock.hpp): that fit's
  // relative standard uncertainty of the logger's rate and its degrees of freedom. The
  // budget's clock line is then the outside clock's tolerance, and this fit a line of its own.
  std::optional<double> clock_fit_rel_std;
  double clock_fit_dof = 0.0;
};

struct CalibrationOptions {
  double cutoff_Hz = 4.0;        // ZPLP pass-band edge
  double stop_Hz = 8.0;          // ZPLP stop-band edge
  double attenuation_dB = 60.0;  // ZPLP stop-band attenuation (one pass)
  double min_rate_dps = 20.0;    // |omega_p| threshold for the pointwise Kc and the swing
  int pot_order = 0;             // pot fit order for the angle; 0: auto (fit_pot_static)
  int bootstrap_replicates = 400;
  std::uint64_t seed = 1;
  bool compensate_delay = true;
  double max_delay_s = 0.05;  // cross-correlation search range
  // Correct every Kc to the slope at zero rate by a cubic fitted beside the line (the fit
  // is always made and reported). On by default: the scale at zero rate is what a datasheet's
  // sensitivity and the truth mean, and the line's slope over a swing sits about 0.1 % above
  // it at a datasheet's 1 % of full scale, outside the line's own interval as soon as the
  // reference is good (docs/calibrate.md, "The default: the scale at zero rate"). Off, Kc is
  // the line's slope over this swing: half the swing noise's share of the uncertainty
  // (omega and omega^3 are 0.9 correlated over a swing), but a number of this swing only.
  bool zero_rate_scale = true;
  // Relative standard uncertainty of the pot slope when pot_given has none (0: ignored).
  double pot_slope_rel_std = 0.0;
  // The logger's clock rate within +- this, for the uncertainty budget (assumed: a common
  // crystal's +-50 ppm; the recording cannot show it).
  double clock_tolerance_ppm = 50.0;
};

struct GyroCalibration {
  std::string name;
  GyroDatasheet datasheet;
  int pivot_axis_sign = 1;  // the input's: each Kc below is already multiplied by it
  ZeroBias zero_bias;
  Estimate zero_bias_V;  // ZB with its 95 % interval
  // Each Kc is at DC and zero rate: corrected for the output filter's gain at the swing
  // (output_filter) and for the cubic nonlinearity's bend of the line (nonlinearity).
  ScaleEstimate histogram_mode;       // V/(deg/s), the paper's method
  ScaleEstimate least_squares;        // V/(deg/s), joint fit, delay compensated
  ScaleEstimate total_least_squares;  // V/(deg/s), Deming
  ScaleEstimate integrated;           // V/(deg/s), no differentiation
  // V/(deg/s) with no angle reference: the period's growth with the gyro's own integrated
  // amplitude. NaN when anharmonic_fit.estimated is false (its absent_reason says why); its
  // sign is the least-squares line's (the gyro alone cannot tell which way the arm turns),
  // and it is corrected for the output filter but never for the bend.
  ScaleEstimate anharmonic;
  AnharmonicFit anharmonic_fit;
  OutputFilter output_filter;  // from the delay: the gain correction and its spread
  ZeroRateScale nonlinearity;  // the cubic beside the line: the zero-rate correction
  // The white-noise bound on Kc over the swing the line is fitted to: the raw gyro's white
  // noise in the swing (its analog part fitted to the rest's ADC codes, plus the rounding)
  // against the reference rate, relative to the least-squares Kc.
  CramerRaoBound cramer_rao;
  // The least-squares Kc's GUM budget: which source limits it, and the ones the bootstrap
  // cannot see (clock, eccentricity, delay).
  UncertaintyBudget uncertainty_budget;
  // Relative standard uncertainty of each method's effective pot slope (which every Kc
  // scales with), from the static fit's coefficient covariance: pointwise (histogram), swing
  // (LS, TLS), half swings (integrated).
  double pot_slope_rel_std_pointwise = 0.0, pot_slope_rel_std_swing = 0.0,
         pot_slope_rel_std_half_swings = 0.0;
  double least_squares_zero_bias_V = 0.0;  // the joint fit's intercept
  // RMS distance of the swing's bias (in 5 s windows) from ZB, reported: the histogram's
  // replicates recount Kc(t) that already hold it, so it is not drawn again (BootstrapInput).
  double zero_bias_swing_shift_V = 0.0;
  double least_squares_naive_std_error = 0.0;  // OLS SE if residuals were independent
  double integrated_zero_bias_offset_V = 0.0;
  double deming_lambda = 0.0;                // var(gyro noise) / var(reference noise), filtered
  double delay_s = 0.0;                      // gyro lag behind the reference (compensated)
  Eigen::Index block_length = 0;             // moving-block bootstrap block, samples
  Eigen::Index integrated_block_length = 0;  // the same, in half swings
  Eigen::Index n_half_swings = 0;
  PointwiseScale pointwise;
  Histogram histogram;
  ResidualAnalysis residuals;
  Clipping clipping;           // flat tops found, and the swing samples left out for them
  Verdict verdict;             // judged on least_squares
  Eigen::VectorXd V_filtered;  // the gyro through the ZPLP (for the figures)
};

// Every gyro against the encoder: the angle is (count + 1/2) 360 / counts_per_rev degrees
// (the middle of the count's cell), its rate and every estimator as for the pot, with no
// pot slope uncertainty (docs/calibrate.md, "The encoder as the reference").
struct EncoderCalibration {
  int counts_per_rev = 0;
  double count_step_deg = 0.0;
  PendulumId pendulum;
  double peak_rate_dps = 0.0;
  Eigen::Index swing_begin = 0, swing_end = 0;
  std::vector<GyroCalibration> gyros;  // in the order of CalibrationResult::gyros
};

struct CalibrationResult {
  double sample_rate_Hz = 0.0;
  PotFit pot;
  ZplpDesign zplp;
  PendulumId pendulum;
  double release_t_s = 0.0;
  bool release_estimated = false;
  double release_angle_deg = 0.0;
  Eigen::Index swing_begin = 0, swing_end = 0;  // samples [begin, end) of the swing
  double peak_rate_dps = 0.0;
  std::vector<TimeWindow> rest_periods;
  Eigen::VectorXd t_s;
  Eigen::VectorXd angle_deg;        // step 2
  Eigen::VectorXd omega_dps;        // steps 3-4: differentiated and ZPLP-filtered
  Eigen::VectorXd model_angle_deg;  // step 8: the paper's second-order model
  std::vector<GyroCalibration> gyros;
  std::optional<EncoderCalibration> encoder;  // with CalibrationInput::encoder
  // With the encoder: each gyro's least-squares Kc over the pot and the encoder at once, and
  // whether they agree (reference_combination.hpp); in the order of gyros, else empty.
  std::vector<CombinedScale> combined;
};

// The swing's reference angles against the static table's: a swing that reaches beyond the
// table's angles by more than tolerance_deg is read through the pot's fit extrapolated, an
// error no line of the budget carries (+0.02 % on the paper's IDG-300 rig released from -51 deg
// with an exact protractor, docs/design.md). Empty when the swing stays inside or the pot's
// slope was given rather than fitted to a table.
struct SwingBeyondTable {
  double swing_min_deg = 0.0, swing_max_deg = 0.0, table_min_deg = 0.0, table_max_deg = 0.0;
};
std::optional<SwingBeyondTable> swing_beyond_table(const CalibrationResult& result,
                                                   double tolerance_deg = 1.0);

// Throws core::InputError (a one-line message saying what to do) for input it cannot calibrate.
CalibrationResult calibrate(const CalibrationInput& input, const CalibrationOptions& options);

// The sample rate of uniform time stamps; throws core::InputError (naming the sample) when the time
// does not increase or a step differs from the median step by more than 5 %.
double uniform_sample_rate_Hz(const Eigen::Ref<const Eigen::VectorXd>& t_s);

}  // namespace gyrorig::calib
