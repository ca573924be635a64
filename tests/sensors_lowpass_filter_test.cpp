// The Butterworth filters: measured gain and phase of a sampled sine against the continuous
// transfer function, DC gain and steady start, and bad parameters rejected.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sensors/lowpass_filter.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::sensors {
namespace {

// Filters sin(2 pi f t) and fits a sin + b cos to the output after the transient, over whole
// periods: the complex gain is (a + j b) for H = |H| e^{j phi}.
std::complex<double> measured_gain(const LowPassFilter& lpf, double rate_Hz, double f_Hz) {
  const double periods = 40.0;
  const auto n = static_cast<Eigen::Index>(std::round((periods + 10.0) / f_Hz * rate_Hz));
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k)
    x[k] = std::sin(2 * core::kPi * f_Hz * static_cast<double>(k) / rate_Hz);
  lpf.apply(x);
  const auto start = static_cast<Eigen::Index>(std::round(10.0 / f_Hz * rate_Hz));
  const Eigen::Index m = n - start;
  Eigen::MatrixXd a(m, 2);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double ph = 2 * core::kPi * f_Hz * static_cast<double>(start + k) / rate_Hz;
    a(k, 0) = std::sin(ph);
    a(k, 1) = std::cos(ph);
  }
  const Eigen::Vector2d c = a.colPivHouseholderQr().solve(x.tail(m));
  return {c[0], c[1]};
}

// The continuous phase, unwrapped by following it up from 0 Hz in small steps.
double unwrapped_phase(const LowPassFilter& lpf, double f_Hz) {
  double phase = 0.0;
  std::complex<double> prev = lpf.response(0.0);
  for (int i = 1; i <= 1000; ++i) {
    const std::complex<double> h = lpf.response(f_Hz * i / 1000.0);
    phase += std::arg(h / prev);
    prev = h;
  }
  return phase;
}

struct Case {
  int order;
  double corner_Hz, rate_Hz;
};

// The first-order hold is exact for inputs linear between samples; a sampled sine differs from
// that by (pi f / fs)^2 / 3 in gain (zero phase), so rates are chosen where that is below 0.2 %
// and the 1 % tolerance checks the filter itself.
TEST(LowPassFilter, GainAndPhaseMatchTheTransferFunction) {
  for (const Case c : {Case{1, 140.0, 10000.0}, Case{2, 140.0, 10000.0}, Case{2, 20.0, 2000.0},
                       Case{3, 30.0, 2000.0}, Case{4, 50.0, 4000.0}}) {
    const LowPassFilter lpf({c.order, c.corner_Hz}, c.rate_Hz);
    for (const double r : {0.25, 1.0, 2.0}) {
      const double f = r * c.corner_Hz;
      const std::complex<double> want = lpf.response(f), got = measured_gain(lpf, c.rate_Hz, f);
      EXPECT_NEAR(std::abs(got) / std::abs(want), 1.0, 0.01) << "order " << c.order << " f " << f;
      // Phase within 1 % of the (unwrapped) phase of the transfer function.
      EXPECT_LT(std::fabs(std::arg(got / want)), 0.01 * std::fabs(unwrapped_phase(lpf, f)))
          << "order " << c.order << " f " << f;
    }
    // Butterworth: |H(fc)| = 1/sqrt(2) and phase -order * 45 deg at the corner.
    EXPECT_NEAR(std::abs(lpf.response(c.corner_Hz)), std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(unwrapped_phase(lpf, c.corner_Hz) * 180 / core::kPi, -45.0 * c.order, 1e-6)
        << c.order;
  }
}

TEST(LowPassFilter, StartsSteadyAndPassesDc) {
  const LowPassFilter lpf({3, 50.0}, 2000.0);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(500, 1.234);
  lpf.apply(x);
  EXPECT_NEAR((x.array() - 1.234).abs().maxCoeff(), 0.0, 1e-12);
}

TEST(LowPassFilter, ExactForARamp) {
  // A ramp is linear between samples, so the output equals the continuous filter's exact
  // response: for one pole, u(t) = t gives t - tau (1 - exp(-t / tau)) from rest at 0.
  const double fc = 10.0, tau = 1.0 / (2 * core::kPi * fc), fs = 1000.0;
  const LowPassFilter lpf({1, fc}, fs);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(2000, 0.0, 1999.0) / fs;
  lpf.apply(x);
  for (int k = 0; k < 2000; k += 97) {
    const double t = k / fs;
    EXPECT_NEAR(x[k], t - tau * (1.0 - std::exp(-t / tau)), 1e-12) << k;
  }
}

TEST(LowPassFilter, OrderZeroIsIdentity) {
  const LowPassFilter lpf({0, 0.0}, 1000.0);
  EXPECT_FALSE(lpf.active());
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(10, -1.0, 3.0), y = x;
  lpf.apply(y);
  EXPECT_EQ(x, y);
}

TEST(LowPassFilter, RejectsBadParameters) {
  EXPECT_THROW(LowPassFilter({5, 10.0}, 1000.0), core::InputError);
  EXPECT_THROW(LowPassFilter({-1, 10.0}, 1000.0), core::InputError);
  EXPECT_THROW(LowPassFilter({1, 0.0}, 1000.0), core::InputError);
  try {
    LowPassFilter({2, 1500.0}, 2000.0, "board.gyro.axes.y.lpf");
    FAIL() << "a corner above the internal Nyquist frequency was accepted";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "board.gyro.axes.y.lpf.corner_Hz: 1500 Hz is at or above the Nyquist frequency "
                 "1000 Hz of the internal rate 2000 Hz");
  }
}

}  // namespace
}  // namespace gyrorig::sensors
