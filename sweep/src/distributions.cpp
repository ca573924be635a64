#include "gyrorig/sweep/distributions.hpp"

#include <algorithm>
#include <cmath>

#include "gyrorig/calib/distributions.hpp"
#include "gyrorig/core/interrupt.hpp"
#include "gyrorig/sweep/number_text.hpp"
#include "gyrorig/sweep/yaml_checks.hpp"

namespace gyrorig::sweep {

using detail::fail_at;
using detail::finite_number;

namespace {

constexpr std::int64_t kMaxCount = 1'000'000;

Distribution read_list(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (node.size() == 0) fail_at(node, file, key, "the list of values is empty: give at least one");
  Distribution d;
  d.kind = DistributionKind::kList;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    if (!item.IsScalar()) fail_at(item, file, key, "a list item must be a single value");
    double v = 0.0;
    // Numbers must be finite; words (a shape, true/false) are taken as written.
    if (YAML::convert<double>::decode(item, v) && !std::isfinite(v)) {
      fail_at(item, file, key, "must be a finite number, got '" + item.Scalar() + "'");
    }
    d.values.push_back(item.Scalar());
  }
  return d;
}

Distribution read_range(const YAML::Node& node, const std::string& file, const std::string& key) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k != "from" && k != "to" && k != "count") {
      fail_at(it->first, file, key + "." + k, "unknown key: a range takes from, to and count");
    }
  }
  for (const char* k : {"from", "to", "count"}) {
    if (!node[k]) fail_at(node, file, key, std::string("a range needs '") + k + "'");
  }
  const double from = finite_number(node["from"], file, key + ".from");
  const double to = finite_number(node["to"], file, key + ".to");
  const auto count = detail::whole_number(node["count"], file, key + ".count", 1, kMaxCount);
  if (count > 1 && from == to) {
    fail_at(node, file, key,
            "from equals to with count " + std::to_string(count) +
                ": every value would be the same; use count 1 or a list");
  }
  Distribution d;
  d.kind = DistributionKind::kLinear;
  for (std::int64_t i = 0; i < count; ++i) {
    if (i % 65536 == 0) core::throw_if_interrupted();  // a million values take a second
    // The ends exactly as written; the inside points by linear interpolation.
    const double v = i == count - 1 && count > 1
                         ? to
                         : from + (to - from) * static_cast<double>(i) /
                                      static_cast<double>(std::max<std::int64_t>(count - 1, 1));
    d.values.push_back(number_text(v));
  }
  return d;
}

Distribution read_continuous(const YAML::Node& node, const std::string& file,
                             const std::string& key) {
  if (node.size() != 1) {
    fail_at(node, file, key, "a distribution is one of uniform, log_uniform or normal");
  }
  const std::string name = node.begin()->first.Scalar();
  const YAML::Node args = node.begin()->second;
  const std::string k = key + "." + name;
  Distribution d;
  if (name == "uniform") {
    d.kind = DistributionKind::kUniform;
  } else if (name == "log_uniform") {
    d.kind = DistributionKind::kLogUniform;
  } else if (name == "normal") {
    d.kind = DistributionKind::kNormal;
  } else {
    fail_at(node.begin()->first, file, k,
            "unknown distribution: use a list, {from, to, count}, uniform, log_uniform or normal");
  }
  if (!args.IsSequence() || args.size() != 2) {
    fail_at(args, file, k,
            d.kind == DistributionKind::kNormal ? "expected [mean, sd]" : "expected [a, b]");
  }
  d.a = finite_number(args[0], file, k);
  d.b = finite_number(args[1], file, k);
  if (d.kind == DistributionKind::kNormal) {
    if (!(d.b > 0.0)) fail_at(args, file, k, "the standard deviation must be > 0");
  } else if (!(d.a < d.b)) {
    fail_at(args, file, k,
            "expected a < b, got [" + number_text(d.a) + ", " + number_text(d.b) + "]");
  } else if (d.kind == DistributionKind::kLogUniform && !(d.a > 0.0)) {
    fail_at(args, file, k, "log_uniform needs 0 < a < b");
  }
  return d;
}

}  // namespace

Distribution read_distribution(const YAML::Node& node, const std::string& file,
                               const std::string& key) {
  if (!node || node.IsNull()) fail_at(node, file, key, "is empty: give values or a distribution");
  if (node.IsSequence()) return read_list(node, file, key);
  if (node.IsMap()) {
    detail::check_mapping(node, file, key);
    if (node["from"] || node["to"] || node["count"]) return read_range(node, file, key);
    return read_continuous(node, file, key);
  }
  fail_at(node, file, key,
          "expected a list of values, {from, to, count}, or {uniform | log_uniform | normal: "
          "[a, b]}");
}

bool Distribution::discrete() const {
  return kind == DistributionKind::kList || kind == DistributionKind::kLinear;
}

std::string Distribution::text_of(std::size_t i) const { return values.at(i); }

double Distribution::value_at(double u) const {
  switch (kind) {
    case DistributionKind::kUniform:
      return a + (b - a) * u;
    case DistributionKind::kLogUniform:
      return std::exp(std::log(a) + (std::log(b) - std::log(a)) * u);
    case DistributionKind::kNormal: {
      constexpr double kEps = 0x1p-53;
      return a + b * inverse_normal_cdf(std::clamp(u, kEps, 1.0 - kEps));
    }
    default:
      break;
  }
  const std::string t = text_at(u);
  double v = 0.0;
  if (!YAML::convert<double>::decode(YAML::Node(t), v)) {
    throw core::InputError("'" + t + "' is not a number");
  }
  return v;
}

std::string Distribution::text_at(double u) const {
  if (!discrete()) return number_text(value_at(u));
  const auto n = values.size();
  const auto i = static_cast<std::size_t>(
      std::clamp(std::floor(u * static_cast<double>(n)), 0.0, static_cast<double>(n - 1)));
  return values[i];
}

double inverse_normal_cdf(double p) {
  if (p <= 0.0) return -INFINITY;
  if (p >= 1.0) return INFINITY;
  return calib::normal_quantile(p);
}

}  // namespace gyrorig::sweep
