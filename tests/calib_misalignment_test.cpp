// The misalignment and cross-axis matrix from mountings (calib/src/misalignment.cpp): exact
// recovery of a known T, K and g-sensitivity, the propagated standard errors against a Monte
// Carlo over noisy slopes, and the unobservable axis named.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "gyrorig/calib/distributions.hpp"
#include "gyrorig/calib/misalignment.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/core/random.hpp"
#include "gyrorig/core/units.hpp"

namespace gyrorig::calib {
namespace {

// Three channels x, y, z: K, T (rows: a rotation's columns plus cross-axis terms) and the
// g-sensitivity in (deg/s)/g along the board's axes; biases b0 + K g . u for a table axis u
// pointing up (the board feels +1 g along it).
struct Board {
  Eigen::Vector3d K{2.0e-3, -1.9e-3, 2.1e-3};
  Eigen::Matrix3d T;
  Eigen::Matrix3d g_dps_per_g;  // row i: channel i's
  Eigen::Vector3d b0{1.50, 1.48, 1.52};
  Board() {
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(0.3 / core::kDegPerRad, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(-0.5 / core::kDegPerRad, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(0.8 / core::kDegPerRad, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    Eigen::Matrix3d S = R.transpose();  // row i: the rotated axis i
    S(0, 1) += 0.01;                    // 1 % cross-axis of x toward y
    S(2, 0) -= 0.02;
    for (int i = 0; i < 3; ++i) T.row(i) = S.row(i) / S(i, i);
    g_dps_per_g << 0.1, -0.05, 0.02, 0.0, 0.08, -0.03, 0.04, 0.0, 0.12;
  }
};

const std::vector<GyroChannel> kChannels{{"x", 0}, {"y", 1}, {"z", 2}};

std::vector<Mounting> mountings_of(const Board& b, const std::vector<Eigen::Vector3d>& axes,
                                   double slope_se, double bias_se, core::RandomStream* rng) {
  std::vector<Mounting> out;
  for (std::size_t m = 0; m < axes.size(); ++m) {
    Mounting mt;
    mt.name = "m";
    mt.name += std::to_string(m);
    mt.table_axis = axes[m];
    for (int i = 0; i < 3; ++i) {
      ChannelLine l;
      l.slope_V_per_dps = b.K(i) * b.T.row(i).dot(axes[m]);
      l.bias_V = b.b0(i) + b.K(i) * b.g_dps_per_g.row(i).dot(axes[m]);
      if (rng) {
        l.slope_V_per_dps += slope_se * rng->normal();
        l.bias_V += bias_se * rng->normal();
      }
      l.slope_std_error_V_per_dps = slope_se;
      l.bias_std_error_V = bias_se;
      mt.channels.push_back(l);
    }
    out.push_back(mt);
  }
  return out;
}

const std::vector<Eigen::Vector3d> kSix{Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                        Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                        Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};

TEST(Misalignment, RecoversAKnownMatrixScalesAndGSensitivityExactly) {
  const Board b;
  auto axes = kSix;
  axes.push_back(Eigen::Vector3d(1.0, 1.0, 1.0).normalized());  // a tilted seventh
  const auto fit = fit_misalignment(mountings_of(b, axes, 1e-7, 1e-5, nullptr), kChannels);
  ASSERT_EQ(fit.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const auto& c = fit[std::size_t(i)];
    EXPECT_NEAR(c.scale_V_per_dps.value, b.K(i), 1e-17) << i;
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(c.T_row(j), b.T(i, j), 1e-13) << i << j;
      const double angle = j == i ? 0.0 : std::atan(b.T(i, j)) * core::kDegPerRad;
      EXPECT_NEAR(c.misalignment_deg[std::size_t(j)].value, angle, 1e-11) << i << j;
      ASSERT_TRUE(c.g_sensitivity_dps_per_g[std::size_t(j)].has_value());
      EXPECT_NEAR(c.g_sensitivity_dps_per_g[std::size_t(j)]->value, b.g_dps_per_g(i, j), 1e-11);
    }
    EXPECT_EQ(c.T_row(i), 1.0);
    EXPECT_NEAR(c.chi_square, 0.0, 1e-12);
    EXPECT_EQ(c.dof, 4);
  }
  // Without the -z mounting there is no flip along z: no g-sensitivity along it.
  const auto five = fit_misalignment(
      mountings_of(b, {kSix.begin(), kSix.begin() + 5}, 1e-7, 1e-5, nullptr), kChannels);
  EXPECT_FALSE(five[0].g_sensitivity_dps_per_g[2].has_value());
  EXPECT_TRUE(five[0].g_sensitivity_dps_per_g[1].has_value());
}

// The standard errors against 2000 draws of the slopes and biases about the truth. The Monte
// Carlo's own relative error on a standard deviation from 2000 draws is 1 / sqrt(2 * 1999) =
// 1.6 %; the propagation is first order in ratios whose relative scatter is 1e-4 (the
// slopes' 2e-7 against 2e-3), where the second-order terms are 1e-8 of the first: 10 % is
// six of the Monte Carlo's own standard errors.
TEST(Misalignment, PropagatedStandardErrorsMatchAMonteCarlo) {
  const Board b;
  const double slope_se = 2e-7, bias_se = 3e-5;
  core::RandomStream rng(5, "misalignment_test", "slopes");
  const int draws = 2000;
  // Channel y's K, its misalignment toward x and z, and its g-sensitivity along z.
  std::vector<std::vector<double>> values(4);
  std::vector<double> se;
  for (int d = 0; d < draws; ++d) {
    const auto fit = fit_misalignment(mountings_of(b, kSix, slope_se, bias_se, &rng), kChannels);
    const auto& y = fit[1];
    const double v[] = {y.scale_V_per_dps.value, y.misalignment_deg[0].value,
                        y.misalignment_deg[2].value, y.g_sensitivity_dps_per_g[2]->value};
    for (int k = 0; k < 4; ++k) values[std::size_t(k)].push_back(v[k]);
    if (d == 0) {
      se = {y.scale_V_per_dps.std_error, y.misalignment_deg[0].std_error,
            y.misalignment_deg[2].std_error, y.g_sensitivity_dps_per_g[2]->std_error};
    }
  }
  for (int k = 0; k < 4; ++k) {
    const auto& v = values[std::size_t(k)];
    double mean = 0.0, ss = 0.0;
    for (double x : v) mean += x / draws;
    for (double x : v) ss += (x - mean) * (x - mean);
    const double ratio = se[std::size_t(k)] / std::sqrt(ss / (draws - 1));
    RecordProperty("se_over_sd_" + std::to_string(k), std::to_string(ratio));
    EXPECT_NEAR(ratio, 1.0, 0.10) << k;
  }
}

std::string message_of(const std::vector<Mounting>& m,
                       const std::vector<GyroChannel>& channels = kChannels) {
  try {
    fit_misalignment(m, channels);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Misalignment, NamesTheUnobservableAxis) {
  const Board b;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  EXPECT_EQ(message_of(mountings_of(b, {x, -x, y, -y}, 1e-7, 1e-5, nullptr)),
            "misalignment: the 4 mountings' table axes do not span 3-D: the board's z axis is "
            "unobservable (mount the table along it)");
  EXPECT_EQ(message_of(mountings_of(b, {x, -x}, 1e-7, 1e-5, nullptr)),
            "misalignment: the 2 mountings' table axes do not span 3-D: the board's y and z "
            "axes are unobservable (mount the table along each)");
  // x, y and (0.6, 0.8, 0) span a plane: z is unobservable, whatever the count.
  EXPECT_EQ(
      message_of(mountings_of(b, {x, y, Eigen::Vector3d(0.6, 0.8, 0.0)}, 1e-7, 1e-5, nullptr)),
      "misalignment: the 3 mountings' table axes do not span 3-D: the board's z axis is "
      "unobservable (mount the table along it)");
  // In the plane of x and (0, 0.6, 0.8): the direction normal to it, no whole axis.
  EXPECT_EQ(message_of(mountings_of(b, {x, Eigen::Vector3d(0.0, 0.6, 0.8)}, 1e-7, 1e-5, nullptr)),
            "misalignment: the 2 mountings' table axes do not span 3-D: the board's direction "
            "(0, 0.8, -0.6) is unobservable (mount the table along it)");
}

TEST(Misalignment, RefusesBadMountings) {
  const Board b;
  auto m = mountings_of(b, kSix, 1e-7, 1e-5, nullptr);
  auto bad = m;
  bad[2].table_axis = Eigen::Vector3d(0.0, 1.1, 0.0);
  EXPECT_EQ(message_of(bad),
            "misalignment: mounting m2: the table axis is not a finite unit vector");
  bad = m;
  bad[1].channels.pop_back();
  EXPECT_EQ(message_of(bad), "misalignment: mounting m1: 2 channel lines for 3 channels");
  bad = m;
  bad[3].channels[1].slope_V_per_dps = std::nan("");
  EXPECT_EQ(message_of(bad), "misalignment: mounting m3, channel y: the slope is not finite");
  bad = m;
  bad[0].channels[2].slope_std_error_V_per_dps = 0.0;
  EXPECT_EQ(message_of(bad),
            "misalignment: mounting m0, channel z: the slope's standard error 0 is not finite "
            "and > 0");
  bad = m;
  bad[4].name = "m0";
  EXPECT_EQ(message_of(bad), "misalignment: mounting m0 is given twice");
  EXPECT_EQ(message_of(m, {{"x", 0}, {"x", 1}, {"z", 2}}),
            "misalignment: channel x is given twice");
  EXPECT_EQ(message_of(m, {{"x", 0}, {"y", 3}, {"z", 2}}),
            "misalignment: channel y: own axis 3 is not 0, 1 or 2");
  bad = m;
  bad[5].channels[0].bias_dof = 0.0;
  EXPECT_EQ(message_of(bad),
            "misalignment: mounting m5, channel x: the bias' degrees of freedom 0 are not above 0");
}

// Biases from a few repeats' spread carry their degrees of freedom into the g-sensitivity:
// Welch-Satterthwaite over b(+u) and b(-u), nu = var^2 / (v+^2 / nu+ + v-^2 / nu-), with K's
// term known, and a Student's t interval; known biases keep the normal one.
TEST(Misalignment, TheGSensitivityCarriesTheBiasesDegreesOfFreedom) {
  const Board b;
  const double bias_se = 1e-5;
  auto m = mountings_of(b, kSix, 1e-7, bias_se, nullptr);
  const auto known = fit_misalignment(m, kChannels);
  EXPECT_TRUE(std::isinf(known[2].g_sensitivity_dps_per_g[2]->dof));
  for (auto& mt : m) {
    for (auto& l : mt.channels) l.bias_dof = 2.0;  // three repeats each
  }
  const auto few = fit_misalignment(m, kChannels);
  const Estimate& g = *few[2].g_sensitivity_dps_per_g[2];  // the z gyro along z: +z and -z
  const double K = few[2].scale_V_per_dps.value;
  const double v = bias_se * bias_se / (4.0 * K * K);
  const double var = g.std_error * g.std_error;  // 2 v + the scale's small term
  EXPECT_GT(var, 2.0 * v);
  EXPECT_NEAR(g.dof, var * var / (v * v / 2.0 + v * v / 2.0), 1e-9 * g.dof);
  EXPECT_NEAR(g.dof, 4.0, 0.05);
  EXPECT_NEAR(g.ci95_hi - g.value, student_t_quantile(0.975, g.dof) * g.std_error,
              1e-12 * std::abs(g.value));
  EXPECT_EQ(g.std_error, known[2].g_sensitivity_dps_per_g[2]->std_error);
}

}  // namespace
}  // namespace gyrorig::calib
