#include "gyrorig/calib/distributions.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace gyrorig::calib {

namespace {

// Every error Boost.Math can report throws (its defaults, spelled out so that a changed
// default cannot turn a bad argument into a NaN interval).
namespace policies = boost::math::policies;
using ThrowingPolicy = policies::policy<policies::domain_error<policies::throw_on_error>,
                                        policies::pole_error<policies::throw_on_error>,
                                        policies::overflow_error<policies::throw_on_error>,
                                        policies::evaluation_error<policies::throw_on_error>>;
using Normal = boost::math::normal_distribution<double, ThrowingPolicy>;
using StudentT = boost::math::students_t_distribution<double, ThrowingPolicy>;
using ChiSquared = boost::math::chi_squared_distribution<double, ThrowingPolicy>;

// Boost.Math takes p = 0 and 1 (an overflow to infinity) and its own messages name its
// templates: refused here, naming the function and the value.
void check_probability(double p, const char* what) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::domain_error(std::string(what) + ": p = " + std::to_string(p) + " is not in (0, 1)");
  }
}

void check_dof(double dof, const char* what) {
  if (!(dof > 0.0)) {
    throw std::domain_error(std::string(what) + ": dof = " + std::to_string(dof) +
                            " is not positive");
  }
}

}  // namespace

double normal_quantile(double p) {
  check_probability(p, "normal_quantile");
  return boost::math::quantile(Normal(), p);
}

double student_t_quantile(double p, double dof) {
  check_probability(p, "student_t_quantile");
  check_dof(dof, "student_t_quantile");
  if (std::isinf(dof)) return normal_quantile(p);
  return boost::math::quantile(StudentT(dof), p);
}

double chi_square_cdf(double x, double dof) {
  check_dof(dof, "chi_square_cdf");
  if (std::isnan(x)) throw std::domain_error("chi_square_cdf: x is not a number");
  return x <= 0.0 ? 0.0 : boost::math::cdf(ChiSquared(dof), x);
}

double chi_square_quantile(double p, double dof) {
  check_probability(p, "chi_square_quantile");
  check_dof(dof, "chi_square_quantile");
  return boost::math::quantile(ChiSquared(dof), p);
}

}  // namespace gyrorig::calib
