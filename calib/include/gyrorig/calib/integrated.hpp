#pragma once
// The integrated form, which needs no differentiation and no filter: between two instants,
// integral of (V - ZB) dt = Kc * (theta(t2) - theta(t1)) [deg].
#include <Eigen/Core>
#include <vector>

#include "gyrorig/calib/pendulum_id.hpp"

namespace gyrorig::calib {

// One half swing between successive turning points, where the angle is stationary (so the
// sample-grid position of the ends matters only to second order) and |delta theta| largest.
struct HalfSwings {
  Eigen::VectorXd integral_Vs;      // trapezoid integral of (V - ZB) over the half swing
  Eigen::VectorXd delta_theta_deg;  // angle change between the turning points
  Eigen::VectorXd duration_s;
};

// The angle at sample `index` (next to a turning point) from a least-squares quartic through
// the raw (unfiltered) angle over samples index +- half_window: no filter gain enters (a FIR's
// pass-band ripple would scale delta theta), and the fit averages the pot noise. Taken at the
// sample itself, not at the vertex, so that integral and angle change span the same instants.
// For a sinusoid the neglected sixth-order term is (w t)^6 / 720 of the amplitude at the edge.
double turning_point_angle_deg(const Eigen::Ref<const Eigen::VectorXd>& angle_raw_deg,
                               Eigen::Index index, Eigen::Index half_window);

// Moves each turning point's sample to the nearest sign change of `rate` (the gyro's own
// V - ZB) within +- search samples, where the nearer-to-zero sample of the pair is taken. The
// integrated form takes its ends from the gyro so that their choice is independent of the
// pot noise in delta theta: ends picked at extremes of the noisy pot angle bias |delta theta|
// outwards. A turning point with no sign change nearby keeps its sample.
std::vector<TurningPoint> align_to_zero_crossings(const std::vector<TurningPoint>& tps,
                                                  const Eigen::Ref<const Eigen::VectorXd>& rate,
                                                  Eigen::Index search);

// Half swings between the samples nearest the turning points (found on the filtered
// signals), with the angles there from turning_point_angle_deg.
HalfSwings half_swings(const Eigen::Ref<const Eigen::VectorXd>& V, double zero_bias_V,
                       const Eigen::Ref<const Eigen::VectorXd>& angle_raw_deg,
                       const std::vector<TurningPoint>& turning_points, double sample_rate_Hz,
                       Eigen::Index half_window);

struct IntegratedFit {
  double kc_V_per_dps = 0.0;
  double zero_bias_offset_V = 0.0;  // swing-mean bias minus ZB (absorbed, not an error)
};

// The normal-equation sums of the fit below, so bootstrap replicates add up blocks of them.
struct IntegratedSums {
  double dd = 0, dT = 0, TT = 0, Id = 0, IT = 0;
  IntegratedSums& operator+=(const IntegratedSums& o);
  IntegratedSums operator-(const IntegratedSums& o) const;
};
IntegratedSums integrated_sums(const HalfSwings& h, Eigen::Index begin, Eigen::Index end);
IntegratedFit solve_integrated(const IntegratedSums& s);

// Least squares of integral_k = Kc * dtheta_k + e * T_k over half swings [begin, end): the
// T_k column absorbs a difference between the bias at rest and during the swing (a g-
// sensitive gyro), which alternating dtheta would otherwise turn into scatter.
IntegratedFit fit_integrated(const HalfSwings& h, Eigen::Index begin, Eigen::Index end);

}  // namespace gyrorig::calib
