#include "gyrorig/calib/residuals.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/calib/bootstrap.hpp"

namespace gyrorig::calib {
namespace {

TEST(Residuals, RecoversPlantedGSensitivityAndNonlinearity) {
  // A residual made of known terms plus white noise: the fit returns their coefficients and
  // explains nearly all of it; pure noise gives small t-values and explains nothing.
  Rng rng(6);
  const Eigen::Index n = 8000;
  Eigen::VectorXd th(n), om(n), e(n), noise(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / 200.0;
    const double amp = 40.0 * std::exp(-0.044 * t);  // a decaying swing, as recorded
    th(i) = amp * std::cos(4.4 * t);
    om(i) = -amp * 4.4 * std::sin(4.4 * t);
    noise(i) = 1e-4 * rng.normal();
  }
  const double c_th = 2e-5, c_w2 = 3e-8, c_w3 = -1e-10;
  const Eigen::VectorXd planted =
      (c_th * th.array() + c_w2 * om.array().square() + c_w3 * om.array().cube()).matrix();
  e = planted + noise;
  const auto var = [](const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().mean(); };
  const ResidualAnalysis r = analyze_residuals(e, th, om);
  ASSERT_EQ(r.terms.size(), 3u);
  EXPECT_EQ(r.terms[0].name, "theta_deg");
  EXPECT_NEAR(r.terms[0].coefficient, c_th, 0.02 * c_th);
  EXPECT_NEAR(r.terms[1].coefficient, c_w2, 0.05 * c_w2);
  EXPECT_NEAR(r.terms[2].coefficient, c_w3, 0.05 * std::abs(c_w3));
  EXPECT_NEAR(r.explained_fraction, var(planted) / var(e), 0.01);
  EXPECT_GT(std::abs(r.terms[0].t_value), 20.0);
  EXPECT_NEAR(r.terms[0].peak_V, c_th * th.cwiseAbs().maxCoeff(), 0.02 * c_th * 40);

  const ResidualAnalysis pure = analyze_residuals(noise, th, om);
  EXPECT_LT(pure.explained_fraction, 0.01);
  ASSERT_EQ(pure.terms.size(), 3u);  // the same three terms, or the loop checks nothing
  for (const auto& t : pure.terms) EXPECT_LT(std::abs(t.t_value), 4.5) << t.name;
  EXPECT_NEAR(pure.rms_V, 1e-4, 5e-6);
}

}  // namespace
}  // namespace gyrorig::calib
