#pragma once
// Steps 1 and 2 of the paper: the static potentiometer calibration (voltage regressed on the
// protractor angle over the trials) and the angle from a voltage through its inverse.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/tilt_reference.hpp"

namespace gyrorig::calib {

// pot_static.csv in memory: one row per (trial, set angle).
struct PotStaticTable {
  std::vector<int> trial;
  std::vector<double> angle_deg;
  std::vector<double> pot_V;      // mean voltage over the hold
  std::vector<double> pot_std_V;  // its standard deviation over the hold (may be empty)
  // The accelerometer's two in-plane axes per hold, when pot_static.csv has them.
  std::optional<AccelHolds> accel;
  // Not empty: each hold's angle by a reference other than the protractor (the fit's abscissa;
  // angle_deg stays the set point the trials are grouped by), with the reference's errors
  // common to every hold, one standard deviation per column (holds x k), which the fit's
  // coefficient covariance carries beside its residual scatter.
  std::vector<double> reference_angle_deg;
  Eigen::MatrixXd reference_systematic_deg;
  std::string reference = "protractor";  // protractor, accelerometer, both
  std::optional<TiltReference> tilt;     // the accelerometer's angles, when used
};

struct PotFit {
  int order = 1;                           // polynomial order used for the angle (1 = the paper)
  Eigen::VectorXd coefficients;            // V = sum_k c_k * angle_deg^k, k = 0..order
  Eigen::MatrixXd coefficient_covariance;  // of `coefficients` (OLS, residual variance)
  std::string order_rule;                  // how `order` was chosen
  // The straight line V = slope * angle + offset (always fitted: the paper's regression).
  double slope_V_per_deg = 0.0;
  double offset_V = 0.0;
  double slope_std_error_V_per_deg = 0.0;  // OLS standard error of the slope
  double r2 = 0.0;                         // coefficient of determination of the fit of `order`
  double residual_std_V = 0.0;             // sqrt(SSE / (n - order - 1)) of that fit
  double max_std_V = 0.0;                  // the paper's "maximum standard deviation": the largest
                                           // standard deviation, across trials, at one set angle
  double max_hold_std_V = 0.0;             // the largest within-hold standard deviation in the file
  double nonlinearity_pct_fs = 0.0;        // max |per-angle mean - line| / output span * 100
  double angle_min_deg = 0.0, angle_max_deg = 0.0;
  int n_points = 0, n_trials = 0, n_angles = 0;
  bool from_table = false;               // false: slope and offset were given directly
  std::string reference = "protractor";  // whose angles the table was fitted against
  // The reference's common errors' share of slope_std_error_V_per_deg (0 for the protractor).
  double slope_systematic_std_V_per_deg = 0.0;
  std::optional<TiltReference> tilt;  // the table's, for the report
};

// Fits the table with a polynomial of `order`, or with order 0 ("auto") a cubic when the
// table has at least 6 distinct angles (4 coefficients and 2 degrees of freedom of lack of
// fit), else the line. A potentiometer within its linearity spec still bends enough that the
// line's slope, a secant over the calibrated range, differs from the slope near the middle
// where the pendulum is fastest (for a 1 % linear pot over +-40 deg, by about 0.3 %: every
// Kc inherits it); the cubic follows that bend. Throws core::InputError for fewer than order + 2
// points, fewer than order + 1 distinct angles, non-finite values or a flat response.
PotFit fit_pot_static(const PotStaticTable& table, int order = 1);

// Relative standard uncertainty of the effective slope g . c (g: d(effective slope)/dc, e.g.
// g_k = k E[theta^(k-1)] for a weighted mean of the local slope), from the coefficient
// covariance: sqrt(g' C g) / |g . c|. 0 when the fit carries no covariance.
double pot_slope_rel_std(const PotFit& fit, const Eigen::Ref<const Eigen::VectorXd>& g);

// A calibration given directly as slope and offset (no table).
PotFit pot_fit_from_line(double slope_V_per_deg, double offset_V);

// Angle (deg) of a voltage through the inverse of the fit (closed form for order 1, Newton
// from the linear inverse otherwise).
double pot_angle_deg(const PotFit& fit, double volts);
Eigen::VectorXd pot_angles_deg(const PotFit& fit, const Eigen::Ref<const Eigen::VectorXd>& volts);

// d(angle)/d(voltage) at a voltage: scales voltage noise into angle noise.
double pot_deg_per_V(const PotFit& fit, double volts);

}  // namespace gyrorig::calib
