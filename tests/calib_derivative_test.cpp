#include "gyrorig/calib/derivative.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {
namespace {

TEST(Derivative, ExactForQuadraticsEverywhereAndQuarticsInside) {
  const double fs = 200.0;
  const Eigen::Index n = 50;
  Eigen::VectorXd q(n), c(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    q(i) = 3.0 - 2.0 * t + 5.0 * t * t;
    c(i) = t * t * t * t;
  }
  const Eigen::VectorXd dq = differentiate(q, fs), dc = differentiate(c, fs);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    EXPECT_NEAR(dq(i), -2.0 + 10.0 * t, 1e-9) << i;  // every stencil is exact for quadratics
    if (i >= 2 && i < n - 2) {
      EXPECT_NEAR(dc(i), 4.0 * t * t * t, 1e-9) << i;  // five points: exact for quartics
    }
  }
}

TEST(Derivative, SineGainIsTheFivePointStencilsResponse) {
  // Inside, the stencil's gain at w is (8 sin wh - sin 2wh) / (6 wh): for the pendulum's
  // 0.7 Hz at 200 Hz that is 1 - 1e-8, where three points would give 1 - 8e-5.
  const double fs = 200.0, f = 0.7, w = 2.0 * core::kPi * f, h = 1.0 / fs;
  const Eigen::Index n = 400;
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) = std::sin(w * static_cast<double>(i) * h);
  const Eigen::VectorXd d = differentiate(x, fs);
  const double gain = (8.0 * std::sin(w * h) - std::sin(2.0 * w * h)) / (6.0 * w * h);
  for (Eigen::Index i = 2; i < n - 2; ++i) {
    EXPECT_NEAR(d(i), gain * w * std::cos(w * static_cast<double>(i) * h), 1e-9);
  }
  EXPECT_NEAR(gain, 1.0, 2e-8);
}

TEST(Derivative, RejectsTooShort) {
  EXPECT_THROW(differentiate(Eigen::VectorXd::Zero(2), 200.0), core::InputError);
  EXPECT_THROW(differentiate(Eigen::VectorXd::Zero(5), 0.0), core::InputError);
}

}  // namespace
}  // namespace gyrorig::calib
