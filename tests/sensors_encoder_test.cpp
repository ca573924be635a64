// The encoder: x4 counts per revolution, the floor quantisation's closed form (error uniform
// over a count: rms q / sqrt(12) about the cell centre), the once-per-turn eccentricity
// recovered by a fit, the per-line harmonic, the latch on the logger's clock with the
// latency, and missed counts above the largest count frequency flagged.
#include "gyrorig/sensors/encoder.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::sensors {
namespace {

constexpr double kArcsec = core::kRadPerDeg / 3600.0;

EncoderSpec ideal_spec(int lines = 2500) {
  EncoderSpec e;
  e.lines_per_rev = lines;
  e.eccentricity_arcsec = 0.0;
  e.interpolation_error_arcsec = 0.0;
  return e;
}

LoggerSpec logger_at(double rate_Hz) {
  LoggerSpec l;
  l.sample_rate_Hz = rate_Hz;
  return l;
}

TEST(Encoder, CountsFourPerLineAndFloorTheAngle) {
  const Encoder e(ideal_spec(2500));
  EXPECT_EQ(e.counts_per_rev(), 10000);
  EXPECT_DOUBLE_EQ(e.count_step_rad(), core::kTwoPi / 10000.0);
  const double q = e.count_step_rad();
  EXPECT_EQ(e.count_at(0.0), 0);
  EXPECT_EQ(e.count_at(0.999 * q), 0);
  EXPECT_EQ(e.count_at(1.001 * q), 1);
  EXPECT_EQ(e.count_at(-0.001 * q), -1);  // a floor, not a truncation toward zero
  EXPECT_EQ(e.count_at(core::kTwoPi + 0.5 * q), 10000);
  EncoderSpec indexed = ideal_spec(2500);
  indexed.index_angle_deg = 10.0;
  EXPECT_EQ(Encoder(indexed).count_at(10.0 * core::kRadPerDeg + 0.5 * q), 0);
}

// Over a slow ramp that crosses many counts at an angle step unrelated to q, the error of
// the cell centre (count + 1/2) q against the true angle is uniform in +-q/2: mean 0 and rms
// q / sqrt(12).
TEST(Encoder, QuantisationErrorIsUniformOverACount) {
  const Encoder e(ideal_spec(2500));
  const double q = e.count_step_rad();
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0, worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double theta = -0.7 + 1.4 * i / (n - 1.0) + 1e-7 * std::sqrt(2.0) * i;
    const double err = (static_cast<double>(e.count_at(theta)) + 0.5) * q - theta;
    sum += err;
    sum2 += err * err;
    worst = std::max(worst, std::abs(err));
  }
  EXPECT_NEAR(sum / n, 0.0, 0.002 * q);
  EXPECT_NEAR(std::sqrt(sum2 / n), q / std::sqrt(12.0), 0.002 * q);
  EXPECT_LE(worst, 0.5 * q + 1e-12);
}

// A full slow turn: the apparent angle's error against theta, fitted with sin and cos of
// phi, gives back the eccentricity's amplitude and phase.
TEST(Encoder, EccentricityIsRecoveredByAOncePerTurnFit) {
  EncoderSpec spec = ideal_spec(2500);
  spec.eccentricity_arcsec = 20.0;
  spec.eccentricity_phase_deg = 35.0;
  const Encoder e(spec);
  const double q = e.count_step_rad();
  const int n = 36000;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    const double phi = core::kTwoPi * i / n;
    a.row(i) << std::sin(phi), std::cos(phi), 1.0;
    y(i) = (static_cast<double>(e.count_at(phi)) + 0.5) * q - phi;
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(y);
  // A sin(phi + p) = A cos p sin phi + A sin p cos phi; quantisation noise (q / sqrt(12) =
  // 37 arcsec per sample) averages down over 36000 samples to about 0.3 arcsec.
  EXPECT_NEAR(std::hypot(c(0), c(1)) / kArcsec, 20.0, 1.0);
  EXPECT_NEAR(std::atan2(c(1), c(0)) * core::kDegPerRad, 35.0, 3.0);
  // Without quantisation the apparent angle is the closed form itself.
  for (double phi : {0.1, 1.0, 2.5, -0.4}) {
    EXPECT_NEAR(e.apparent_angle_rad(phi) - phi,
                20.0 * kArcsec * std::sin(phi + 35.0 * core::kRadPerDeg), 1e-15);
  }
}

TEST(Encoder, InterpolationErrorRepeatsEveryLine) {
  EncoderSpec spec = ideal_spec(2500);
  spec.interpolation_error_arcsec = 14.4;
  const Encoder e(spec);
  const double line = core::kTwoPi / 2500.0;
  for (double phi : {0.0, 0.25 * line, 0.3, 1.7}) {
    const double err = e.apparent_angle_rad(phi) - phi;
    EXPECT_NEAR(err, 14.4 * kArcsec * std::sin(2500.0 * phi), 1e-13) << phi;
    EXPECT_NEAR(e.apparent_angle_rad(phi + line) - (phi + line), err, 1e-12) << phi;
  }
  // Half a count or more would let an edge pass its neighbour: refused by key.
  spec.interpolation_error_arcsec = 648000.0 / 10000.0 + 1.0;  // half a count is 64.8 arcsec
  try {
    Encoder bad(spec);
    ADD_FAILURE() << "accepted";
  } catch (const core::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("encoder.interpolation_error_arcsec"), std::string::npos)
        << err.what();
  }
}

// A ramp at a known rate, latched at the logger's instants (clock offset) less the latency.
TEST(Encoder, LatchedOnTheLoggersClockLessTheLatency) {
  const double fs = 2000.0, rate_rad_s = 0.3;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(4001, 0.0, 2.0);
  const Eigen::VectorXd theta = rate_rad_s * t;
  LoggerSpec l = logger_at(200.0);
  l.clock_offset_s = 0.0013;
  EncoderSpec spec = ideal_spec(2500);
  spec.latency_s = 0.004;
  const Encoder e(spec);
  const EncoderSamples s = e.record(theta, DataLogger(l, fs), fs, 300);
  ASSERT_EQ(s.counts.size(), 300u);
  for (int n = 1; n < 300; ++n) {
    const double t_true = 0.0013 + n / 200.0 - 0.004;
    EXPECT_EQ(s.counts[static_cast<std::size_t>(n)], e.count_at(rate_rad_s * t_true)) << n;
    EXPECT_EQ(s.overspeed[static_cast<std::size_t>(n)], 0);
  }
  EXPECT_EQ(s.missed_counts, 0);
  EXPECT_NEAR(s.peak_line_frequency_Hz, rate_rad_s * 2500.0 / core::kTwoPi, 1e-6);
}

// Faster than the module's line frequency the decoder loses counts: the count falls behind
// the angle by what passed too fast, and every sample whose interval lost counts is flagged.
TEST(Encoder, MissedCountsAboveTheLargestCountFrequencyAreFlagged) {
  const double fs = 2000.0;
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(4001, 0.0, 2.0);
  // 1 rad/s for the first second, 0.1 rad/s after: 398 then 40 lines per second.
  Eigen::VectorXd theta(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    theta[k] = t[k] < 1.0 ? t[k] : 1.0 + 0.1 * (t[k] - 1.0);
  }
  EncoderSpec spec = ideal_spec(2500);
  spec.max_count_frequency_Hz = 200.0;  // 0.503 rad/s
  const EncoderSamples s = Encoder(spec).record(theta, DataLogger(logger_at(200.0), fs), fs, 400);
  const double q = core::kTwoPi / 10000.0;
  // Followed at 0.503 rad/s for 1 s: about (1 - 0.503) / q counts lost.
  EXPECT_NEAR(static_cast<double>(s.missed_counts), (1.0 - core::kTwoPi * 200.0 / 2500.0) / q, 2.0);
  int flagged_fast = 0, flagged_slow = 0;
  for (int n = 1; n < 400; ++n) {
    (n <= 200 ? flagged_fast : flagged_slow) += s.overspeed[static_cast<std::size_t>(n)];
  }
  EXPECT_GE(flagged_fast, 199);
  EXPECT_EQ(flagged_slow, 0);
  // The counts never advance faster than the limit allows between samples.
  for (int n = 1; n < 400; ++n) {
    const auto dc =
        s.counts[static_cast<std::size_t>(n)] - s.counts[static_cast<std::size_t>(n - 1)];
    EXPECT_LE(std::abs(dc), static_cast<long>(4.0 * 200.0 / 200.0) + 1) << n;
  }
  // Without the limit nothing is missed.
  spec.max_count_frequency_Hz = std::numeric_limits<double>::infinity();
  const EncoderSamples all = Encoder(spec).record(theta, DataLogger(logger_at(200.0), fs), fs, 400);
  EXPECT_EQ(all.missed_counts, 0);
  for (auto f : all.overspeed) EXPECT_EQ(f, 0);
}

}  // namespace
}  // namespace gyrorig::sensors

namespace gyrorig::sensors {
namespace {

// Two heads half a turn apart: the summed count is 8 per line, and with every error off it
// is floor(angle / (q_head / 2)), the interleaved heads resolving half a head count.
TEST(EncoderTwoHeads, SumTheirCountsAtHalfAHeadCount) {
  EncoderSpec spec = ideal_spec(2500);
  spec.read_heads = 2;
  const Encoder e(spec);
  EXPECT_EQ(e.counts_per_rev(), 20000);
  EXPECT_DOUBLE_EQ(e.head_step_rad(), core::kTwoPi / 10000.0);
  EXPECT_DOUBLE_EQ(e.count_step_rad(), core::kTwoPi / 20000.0);
  const double q = e.count_step_rad();
  for (int i = -4000; i <= 4000; ++i) {
    const double theta = (i + 0.37) * q;  // off every edge
    EXPECT_EQ(e.count_at(theta), i) << i;
    EXPECT_EQ(e.ideal_count(theta), i) << i;
  }
}

// The disc's offset moves the pattern +A sin(phi + p) under one head and -A sin(phi + p)
// under the other: the summed count's angle is off by no more than its own half count, where
// one head is off by the eccentricity (600 arcsec here, 10 counts of 130 arcsec).
TEST(EncoderTwoHeads, CancelTheOncePerTurnError) {
  EncoderSpec spec = ideal_spec(2500);
  spec.eccentricity_arcsec = 600.0;
  spec.eccentricity_phase_deg = 35.0;
  const Encoder one(spec);
  spec.read_heads = 2;
  const Encoder two(spec);
  double worst_one = 0.0, worst_two = 0.0;
  for (int i = 0; i < 36000; ++i) {
    const double phi = core::kTwoPi * (i + 0.5) / 36000.0;
    const double c1 = static_cast<double>(one.count_at(phi)) + 0.5;
    const double c2 = static_cast<double>(two.count_at(phi)) + 0.5;
    worst_one = std::max(worst_one, std::abs(c1 * one.count_step_rad() - phi));
    worst_two = std::max(worst_two, std::abs(c2 * two.count_step_rad() - phi));
  }
  EXPECT_GT(worst_one / kArcsec, 590.0);
  // Each head's floor is within a head count; their errors cancel to within the two floors'.
  EXPECT_LE(worst_two, 0.5 * two.head_step_rad() + 1e-12);
  EXPECT_NEAR(two.apparent_angle_rad(0.3, 0) + two.apparent_angle_rad(0.3, 1), 0.6, 1e-15);
}

// The per-line error sits at lines x pi under the second head: with an even number of lines
// it is the same error under both, so the sum keeps it (it does not cancel).
TEST(EncoderTwoHeads, KeepTheLinesError) {
  EncoderSpec spec = ideal_spec(2500);
  spec.interpolation_error_arcsec = 14.4;
  spec.read_heads = 2;
  const Encoder e(spec);
  for (double phi : {0.1, 0.7, 1.3}) {
    EXPECT_NEAR(e.apparent_angle_rad(phi, 1) - phi, e.apparent_angle_rad(phi, 0) - phi, 1e-13);
  }
  spec.read_heads = 3;
  EXPECT_THROW(Encoder{spec}, core::InputError);
}

// Latched by the logger, the two heads' sum is count_at at each instant (no counts missed).
TEST(EncoderTwoHeads, RecordLatchesTheSum) {
  EncoderSpec spec = ideal_spec(2500);
  spec.eccentricity_arcsec = 20.0;
  spec.read_heads = 2;
  const Encoder e(spec);
  const double fs = 2000.0;
  Eigen::VectorXd theta(4000);
  for (Eigen::Index k = 0; k < theta.size(); ++k)
    theta[k] = 0.2 * std::sin(3.0 * static_cast<double>(k) / fs);
  const EncoderSamples s = e.record(theta, DataLogger(logger_at(200.0), fs), fs, 390);
  for (std::size_t n = 0; n < s.counts.size(); ++n) {
    EXPECT_EQ(s.counts[n], e.count_at(theta[static_cast<Eigen::Index>(10 * n)])) << n;
  }
  EXPECT_EQ(s.missed_counts, 0);
}

}  // namespace
}  // namespace gyrorig::sensors
