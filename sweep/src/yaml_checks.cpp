#include "gyrorig/sweep/yaml_checks.hpp"

#include <cmath>
#include <set>

#include "gyrorig/core/file_name.hpp"
#include "gyrorig/core/input_limits.hpp"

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

bool boolean_value(const YAML::Node& node, const std::string& file, const std::string& key) {
  bool v = false;
  if (!node || !node.IsScalar() || !YAML::convert<bool>::decode(node, v)) {
    fail_at(node, file, key,
            "expected true or false, got '" + (node && node.IsScalar() ? node.Scalar() : "") + "'");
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

void only_keys(const YAML::Node& node, const std::string& file, const std::string& path,
               const std::set<std::string>& allowed) {
  check_mapping(node, file, path);
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail_at(it->first, file, path.empty() ? k : path + "." + k,
              "unknown key (expected one of: " + list + ")");
    }
  }
}

std::string text_value(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar() || node.Scalar().empty()) fail_at(node, file, key, "expected a text");
  return node.Scalar();
}

void read_named_header(const YAML::Node& root, const std::string& file, const std::string& section,
                       std::string& name, std::string& description) {
  const YAML::Node h = root[section];
  if (!h) fail_at(root, file, section, "required key is missing (" + section + ": {name: ...})");
  only_keys(h, file, section, {"name", "description"});
  if (!h["name"]) fail_at(h, file, section + ".name", "required key is missing");
  name = text_value(h["name"], file, section + ".name");
  if (const std::string why = core::plain_file_name_problem(name); !why.empty()) {
    fail_at(h["name"], file, section + ".name", "'" + name + "' " + why);
  }
  if (h["description"]) description = text_value(h["description"], file, section + ".description");
}

std::string base_scene_path(const YAML::Node& root, const std::string& file,
                            const std::filesystem::path& folder) {
  if (!root["base"]) fail_at(root, file, "base", "required key is missing (the base scene)");
  const std::filesystem::path base = text_value(root["base"], file, "base");
  const std::string path = (base.is_absolute() ? base : folder / base).string();
  if (!std::filesystem::is_regular_file(path)) {
    fail_at(root["base"], file, "base", "no scene file " + path);
  }
  return path;
}

YAML::Node parse_yaml_mapping(const std::string& text, const std::string& name,
                              const std::string& what) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root || root.IsNull()) throw core::InputError(name + ": " + what + " is empty");
    check_mapping(root, name, "");
    return root;
  } catch (const YAML::ParserException& e) {
    throw core::InputError(name + ":" + std::to_string(e.mark.line + 1) +
                           ": YAML syntax error: " + e.msg);
  }
}

YAML::Node load_yaml_mapping(const std::string& path, const std::string& what) {
  // Bounded before it is read: a sweep or suite file is a small text.
  return parse_yaml_mapping(core::read_input_file(path, core::kMaxSmallFileBytes, "give " + what),
                            path, what);
}

}  // namespace gyrorig::sweep::detail
