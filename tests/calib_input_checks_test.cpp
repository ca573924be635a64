#include "input_checks.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include "calib_synthetic.hpp"
#include "gyrorig/core/error.hpp"

namespace gyrorig::calib {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputChecks, RequireFiniteNamesTheFirstBadSample) {
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
  EXPECT_NO_THROW(require_finite(x, "pot"));
  x(7) = std::numeric_limits<double>::infinity();
  x(8) = std::nan("");
  EXPECT_EQ(message_of([&] { require_finite(x, "pot"); }), "pot sample 7 is not a number");
}

TEST(InputChecks, CheckInputRefusesWhatCannotBeCalibrated) {
  const auto syn = test::make_synthetic(test::SyntheticSpec{}, 1);
  EXPECT_NO_THROW(check_input(syn.input, CalibrationOptions{}));
  auto short_pot = syn.input;
  short_pot.pot_V.conservativeResize(short_pot.pot_V.size() - 1);
  EXPECT_NE(message_of([&] { check_input(short_pot, {}); }).find("differ in length"),
            std::string::npos);
  CalibrationOptions few;
  few.bootstrap_replicates = 19;
  EXPECT_NE(message_of([&] { check_input(syn.input, few); }).find("20 bootstrap"),
            std::string::npos);
  auto bad_gyro = syn.input;
  bad_gyro.gyros[0].V(3) = std::nan("");
  EXPECT_EQ(message_of([&] { check_input(bad_gyro, {}); }),
            "gyro 'board_gyro_y' sample 3 is not a number");
}

TEST(InputChecks, AConstantGyroIsRefused) {
  GyroSignal g;
  g.name = "dead";
  g.V = Eigen::VectorXd::Constant(100, 1.5);
  EXPECT_NE(message_of([&] { check_gyro_varies(g); }).find("'dead' is constant"),
            std::string::npos);
  g.V(50) = 1.5 + 1e-9;
  EXPECT_NO_THROW(check_gyro_varies(g));
}

TEST(InputChecks, UniformSampleRateAndItsGaps) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(201, 0.0, 1.0);
  EXPECT_NEAR(uniform_sample_rate_Hz(t), 200.0, 1e-9);
  Eigen::VectorXd gap = t;
  gap.tail(100).array() += 0.01;  // two steps' worth missing before sample 101
  EXPECT_NE(message_of([&] { uniform_sample_rate_Hz(gap); }).find("before sample 101"),
            std::string::npos);
}

}  // namespace
}  // namespace gyrorig::calib
