// The logger: ADC grid and clipping, the sampling instants (multiplex skew, clock offset and
// drift) read back from a ramp, the interpolation's exactness, the anti-alias filter, and bad
// parameters rejected.
#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sensors/data_logger.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::sensors {
namespace {

TEST(DataLogger, QuantizesToTheGridAndClipsAtTheRange) {
  LoggerSpec l;  // 12 bits over 0 .. 3.3 V
  const DataLogger d(l, 2000.0);
  EXPECT_DOUBLE_EQ(d.lsb_V(), 3.3 / 4096.0);
  EXPECT_EQ(d.max_code(), 4095);
  const double q = d.lsb_V();
  EXPECT_DOUBLE_EQ(d.quantize(1000 * q + 0.49 * q), 1000 * q);
  EXPECT_DOUBLE_EQ(d.quantize(1000 * q + 0.51 * q), 1001 * q);
  EXPECT_DOUBLE_EQ(d.quantize(-0.2), 0.0);
  EXPECT_DOUBLE_EQ(d.quantize(3.4), 4095 * q);
  for (double v : {0.123456, 1.5, 2.71828, 3.2}) {
    const double c = d.quantize(v) / q;
    EXPECT_EQ(c, std::round(c)) << v;
    EXPECT_LE(std::fabs(d.quantize(v) - v), 0.5 * q + 1e-15) << v;
  }
}

TEST(DataLogger, OffsetRangeIsHonoured) {
  LoggerSpec l;
  l.input_min_V = -5.0;
  l.input_max_V = 5.0;
  l.adc_bits = 10;
  const DataLogger d(l, 1000.0);
  EXPECT_DOUBLE_EQ(d.lsb_V(), 10.0 / 1024.0);
  EXPECT_DOUBLE_EQ(d.quantize(-7.0), -5.0);
  EXPECT_DOUBLE_EQ(d.quantize(0.0), 0.0);  // code 512 of 0..1023
}

TEST(DataLogger, SamplesAtTheSkewedDriftingInstants) {
  LoggerSpec l;
  l.adc_bits = 24;
  l.input_max_V = 20.0;
  l.channel_skew_s = 37e-6;
  l.clock_offset_s = 0.0021;
  l.clock_drift_ppm = 150.0;
  const double fs = 2000.0;
  const DataLogger d(l, fs);
  // An analog ramp equal to true time: the logged value is the instant it was sampled at.
  const Eigen::VectorXd ramp = Eigen::VectorXd::LinSpaced(20001, 0.0, 10.0);
  const Eigen::Index n = d.sample_count(9.9);
  EXPECT_EQ(n, 1981);
  for (int slot : {0, 3}) {
    const Eigen::VectorXd v = d.record(ramp, slot, n);
    for (Eigen::Index k = 0; k < n; k += 97) {
      const double t = 0.0021 + slot * 37e-6 + static_cast<double>(k) * (1 + 150e-6) / 200.0;
      EXPECT_DOUBLE_EQ(d.true_time_s(k, slot), t);
      EXPECT_NEAR(v[k], t, 0.5 * d.lsb_V() + 1e-12) << k;
    }
  }
  // The logger's clock reading of a true event inverts the clock model.
  EXPECT_NEAR(d.logger_time_s(d.true_time_s(600, 0)), 3.0, 1e-12);
}

TEST(DataLogger, DefaultInstantsFallOnInternalSamples) {
  LoggerSpec l;
  l.adc_bits = 24;
  const DataLogger d(l, 2000.0);
  Eigen::VectorXd x(2001);
  for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = std::sin(0.37 * static_cast<double>(k)) + 1.5;
  const Eigen::VectorXd v = d.record(x, 0, d.sample_count(1.0));
  ASSERT_EQ(v.size(), 201);
  for (Eigen::Index n = 0; n < v.size(); ++n) EXPECT_EQ(v[n], d.quantize(x[10 * n]));
}

TEST(DataLogger, InterpolationIsExactForQuadratics) {
  LoggerSpec l;
  l.adc_bits = 24;
  l.input_max_V = 1.0;
  l.clock_offset_s = 0.00033;  // between internal samples
  const double fs = 1000.0;
  const DataLogger d(l, fs);
  Eigen::VectorXd x(1001);
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double t = static_cast<double>(k) / fs;
    x[k] = 0.2 + 0.3 * t + 0.4 * t * t;
  }
  const Eigen::VectorXd v = d.record(x, 0, 150);
  for (Eigen::Index n = 1; n < 150; n += 7) {
    const double t = d.true_time_s(n, 0);
    EXPECT_NEAR(v[n], 0.2 + 0.3 * t + 0.4 * t * t, 0.5 * d.lsb_V() + 1e-12);
  }
}

TEST(DataLogger, AntiAliasFilterAttenuatesAboveItsCorner) {
  LoggerSpec l;
  l.adc_bits = 24;
  l.anti_alias = {4, 40.0};
  const double fs = 2000.0;
  const DataLogger d(l, fs);
  // 170 Hz aliases to 30 Hz at 200 Hz; the filter leaves |H(170)| of it.
  Eigen::VectorXd x(20001);
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    x[k] = 1.5 + std::sin(2 * core::kPi * 170.0 * static_cast<double>(k) / fs);
  }
  const Eigen::VectorXd v = d.record(x, 0, d.sample_count(10.0));
  const double h = std::abs(LowPassFilter({4, 40.0}, fs).response(170.0));
  const double amp = (v.tail(1000).array() - 1.5).abs().maxCoeff();
  EXPECT_LT(amp, 1.02 * h);  // the alias' peak, a little under |H| between samples
  EXPECT_GT(amp, 0.90 * h);
  EXPECT_LT(h, 0.01);
}

TEST(DataLogger, RejectsBadParameters) {
  LoggerSpec l;
  l.sample_rate_Hz = 0.0;
  EXPECT_THROW(DataLogger(l, 2000.0), core::InputError);
  l = LoggerSpec{};
  l.sample_rate_Hz = 4000.0;  // above the internal rate
  EXPECT_THROW(DataLogger(l, 2000.0), core::InputError);
  for (int bits : {0, 25}) {
    l = LoggerSpec{};
    l.adc_bits = bits;
    try {
      DataLogger(l, 2000.0);
      FAIL() << bits << " bits accepted";
    } catch (const core::InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                "logger.adc_bits: must be between 1 and 24, got " + std::to_string(bits));
    }
  }
  l = LoggerSpec{};
  l.input_max_V = l.input_min_V;
  EXPECT_THROW(DataLogger(l, 2000.0), core::InputError);
  l = LoggerSpec{};
  l.anti_alias = {2, 1000.0};
  EXPECT_THROW(DataLogger(l, 2000.0), core::InputError);
}

}  // namespace
}  // namespace gyrorig::sensors
