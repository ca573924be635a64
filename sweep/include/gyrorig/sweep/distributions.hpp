#pragma once
// The values a swept key takes: a list, a linear range {from, to, count}, or a distribution to
// sample (uniform, log_uniform, normal). Each maps a point u of the unit interval to a value by
// its inverse CDF, so every sampler (grid, Latin hypercube, Sobol, Morris) works in [0, 1)^d
// and any of them serves any distribution. Read from YAML with every check made before a case
// runs; a bad one is a core::InputError with the file, line and key. sweep/, validate/ and
// dataset/ share these.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

namespace gyrorig::sweep {

enum class DistributionKind { kList, kLinear, kUniform, kLogUniform, kNormal };

struct Distribution {
  DistributionKind kind = DistributionKind::kList;
  // kList and kLinear: every value, as text (a list's as written, a range's shortest exact).
  std::vector<std::string> values;
  // kUniform and kLogUniform: the interval [a, b); kNormal: a is the mean, b the standard
  // deviation.
  double a = 0.0, b = 0.0;

  bool discrete() const;  // a list or a range: a fixed set of values, a grid may cross them
  // The value at u in [0, 1): discrete ones take value floor(u * n), the others their inverse
  // CDF (the normal's u is kept inside [2^-53, 1 - 2^-53], so it never reaches infinity).
  double value_at(double u) const;           // throws core::InputError for a non-numeric list item
  std::string text_at(double u) const;       // what a --set override takes
  std::string text_of(std::size_t i) const;  // discrete: value i
};

// Reads `node` (a list, or a mapping {from, to, count} | {uniform: [a, b]} |
// {log_uniform: [a, b]} | {normal: [mean, sd]}). Refuses, naming file, line and key: an empty
// list, a count below 1, from equal to to with count > 1, a >= b, a <= 0 for log_uniform,
// sd <= 0, anything non-finite, an unknown or repeated key.
Distribution read_distribution(const YAML::Node& node, const std::string& file,
                               const std::string& key);

// The standard normal's inverse CDF for p in (0, 1) (calib::normal_quantile, Boost.Math);
// -inf at 0 and +inf at 1.
double inverse_normal_cdf(double p);

}  // namespace gyrorig::sweep
