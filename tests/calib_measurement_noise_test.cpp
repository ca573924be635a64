#include "measurement_noise.hpp"

#include <gtest/gtest.h>

#include "gyrorig/calib/derivative.hpp"

namespace gyrorig::calib {
namespace {

using Eigen::Index;

TEST(MeasurementNoise, PooledVarianceAboutEachWindowsOwnMean) {
  Eigen::VectorXd x(6);
  x << 1.0, 2.0, 3.0, 10.0, 14.0, 99.0;
  // (1 + 0 + 1) + (4 + 4) over (3 - 1) + (2 - 1) degrees of freedom; sample 5 unused, and a
  // one-sample window adds nothing.
  EXPECT_DOUBLE_EQ(pooled_variance(x, {{0, 1, 2}, {3, 4}, {5}}), 10.0 / 3.0);
  EXPECT_EQ(pooled_variance(x, {{5}}), 0.0);
}

// The gain is the energy of the response to one interior impulse: computed here by filtering
// an impulse and, for the rate, taking the three-point central difference of the result (the
// two commute). differentiate() uses a five-point difference, whose noise gain is 0.6 %
// higher; the gain stays within 1 % of that.
TEST(MeasurementNoise, WhiteNoiseGainIsTheImpulseResponsesEnergy) {
  const double fs = 200.0;
  const ZplpDesign z = design_zplp(fs, 4.0, 8.0, 60.0);
  const Index n = 2001;
  Eigen::VectorXd impulse = Eigen::VectorXd::Zero(n);
  impulse(n / 2) = 1.0;
  const Eigen::VectorXd level = zero_phase_filter(z, impulse);
  const Eigen::VectorXd central = (level.tail(n - 2) - level.head(n - 2)) * (0.5 * fs);
  EXPECT_NEAR(white_noise_gain(z, false), level.squaredNorm(), 1e-12);
  EXPECT_NEAR(white_noise_gain(z, true), central.squaredNorm(), 1e-9 * central.squaredNorm());
  const Eigen::VectorXd five_point = zero_phase_filter(z, differentiate(impulse, fs));
  EXPECT_NEAR(white_noise_gain(z, true), five_point.squaredNorm(), 0.01 * five_point.squaredNorm());
  EXPECT_LT(white_noise_gain(z, false), 8.0 * 2.0 / fs);  // below 2 B / fs with B the stop edge
}

TEST(MeasurementNoise, FilteredNoiseVarianceTakesTheLargestOfItsBounds) {
  const Index n = 40;
  Eigen::VectorXd raw = Eigen::VectorXd::Constant(n, 1.0), filtered = raw;
  RestSamples rest;
  rest.windows = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}};
  // A constant signal: only the quantization of one lsb, 0.01^2 / 12, through the gain.
  EXPECT_DOUBLE_EQ(filtered_noise_variance(raw, filtered, rest, 0.01, 0.5), 0.5e-4 / 12.0);
  raw(1) = 2.0;  // ten samples, one off by 1: (9 0.1^2 + 0.9^2) / 9 = 0.1
  EXPECT_DOUBLE_EQ(filtered_noise_variance(raw, filtered, rest, 0.01, 0.5), 0.5 * 0.1);
  rest.inner = {{20, 21}};
  filtered(20) = 2.0;  // pooled variance 0.5, larger than 0.05
  EXPECT_DOUBLE_EQ(filtered_noise_variance(raw, filtered, rest, 0.01, 0.5), 0.5);
}

}  // namespace
}  // namespace gyrorig::calib
