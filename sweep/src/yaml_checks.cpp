#include "yaml_checks.hpp"

#include <cmath>
#include <set>

namespace gyrorig::sweep::detail {

core::Where where_of(const YAML::Node& node, const std::string& file, const std::string& key) {
  return core::Where{file, node.Mark().line >= 0 ? node.Mark().line + 1 : 0, key};
}

void fail_at(const YAML::Node& node, const std::string& file, const std::string& key,
             const std::string& message) {
  throw core::InputError(where_of(node, file, key), message);
}

double finite_number(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node || !node.IsScalar()) fail_at(node, file, key, "expected a number");
  const std::string& s = node.Scalar();
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v)) {
    fail_at(node, file, key, "expected a number, got '" + s + "'");
  }
  if (!std::isfinite(v)) fail_at(node, file, key, "must be a finite number, got '" + s + "'");
  return v;
}

std::int64_t whole_number(const YAML::Node& node, const std::string& file, const std::string& key,
                          std::int64_t min, std::int64_t max) {
  std::int64_t v = 0;
  if (!node || !node.IsScalar() || !YAML::convert<std::int64_t>::decode(node, v)) {
    fail_at(node, file, key, "expected a whole number, got '" + (node ? node.Scalar() : "") + "'");
  }
  if (v < min || v > max) {
    fail_at(node, file, key,
            "must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
                std::to_string(v));
  }
  return v;
}

void check_mapping(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsMap()) fail_at(node, file, key, "expected a mapping of keys");
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!seen.insert(k).second) {
      fail_at(it->first, file, key.empty() ? k : key + "." + k,
              "given twice in one mapping; keep one");
    }
  }
}

}  // namespace gyrorig::sweep::detail
