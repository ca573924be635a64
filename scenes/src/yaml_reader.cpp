#include "yaml_reader.hpp"

#include "gyrorig/core/input_limits.hpp"

#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

namespace gyrorig::scene {

namespace {
// Keys set with --set have no line in the file.
std::string where(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file + " (--set)";
}

// A key the scenes once had says why it went, not "check the spelling".
std::string unknown_key_text(const std::string& path) {
  if (path == "rig.pivot.coulomb_smoothing_rad_s") {
    return "no longer a key: Coulomb friction is exact stick/slip now, with no smoothing "
           "(docs/physics.md); remove it";
  }
  return "unknown key (check the spelling; scenes/README.md lists every key)";
}

// Shortest text that reads back as the same double: scene.yaml shows 0.03, not
// 0.029999999999999999, and still repeats the run exactly. An exponent form gets a decimal
// point (2.0e-04, not 2e-04): YAML 1.1 (PyYAML) reads a float only with a '.', and to_chars
// always writes the exponent's sign, which 1.1 also needs.
YAML::Node number_node(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string text(buf, res.ptr);
  const auto e = text.find('e');
  if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
  return YAML::Node(text);
}

}  // namespace

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path)
    : YamlReader(std::move(node), std::move(file), std::move(path),
                 std::make_shared<YAML::Node>(YAML::NodeType::Map)) {}

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path,
                       std::shared_ptr<YAML::Node> resolved)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      resolved_(std::move(resolved)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    std::ostringstream os;
    os << where(file_, node_.Mark().line + 1) << ": " << (path_.empty() ? "<root>" : path_)
       << ": expected a mapping of keys";
    throw core::InputError(os.str());
  }
  // yaml-cpp keeps the first of two equal keys and drops the second without a word: a
  // repeated key would silently lose the value the user wrote last.
  if (node_ && node_.IsMap()) {
    std::set<std::string> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (!seen.insert(key).second) {
        throw core::InputError(where(file_, it->first.Mark().line + 1) + ": " + key_path(key) +
                               ": given twice in one mapping; keep one");
      }
    }
  }
}

std::string YamlReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int YamlReader::line_of(const std::string& key) const {
  if (node_ && node_.IsMap()) {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (it->first.Scalar() == key) return it->first.Mark().line + 1;
    }
    if (node_.Mark().line >= 0) return node_.Mark().line + 1;
  }
  return 0;
}

void YamlReader::fail(const std::string& key, const std::string& message) const {
  std::ostringstream os;
  os << where(file_, line_of(key)) << ": " << key_path(key) << ": " << message;
  throw core::InputError(os.str());
}

bool YamlReader::has(const std::string& key) const {
  if (!node_ || !node_.IsMap() || !node_[key]) return false;
  // `mass_kg: ~`, `mass_kg:` or `--set mass_kg=` must not quietly mean the default.
  if (node_[key].IsNull())
    fail(key, "is empty: give a value, or leave the key out for its default");
  return true;
}

bool YamlReader::has_section(const std::string& key) const {
  // An empty section (`rig:` with nothing under it) reads as all defaults, like an absent one.
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YAML::Node YamlReader::scalar_node(const std::string& key) const {
  YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "expected a single value, not a list or mapping");
  return n;
}

double YamlReader::to_number(const YAML::Node& n, const std::string& key) const {
  const std::string& s = n.Scalar();
  double v = 0.0;
  // yaml-cpp accepts .nan/.inf; we decode them too so they can be rejected by name.
  if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == "nan" || s == "NaN") {
    fail(key, "must be a finite number, got NaN");
  }
  if (!YAML::convert<double>::decode(n, v)) {
    fail(key, "expected a number, got " + core::excerpt(s));
  }
  if (!std::isfinite(v)) fail(key, "must be a finite number, got " + core::excerpt(s));
  return v;
}

void YamlReader::check_range(double v, const std::string& key, const Range& r) const {
  if (const std::string why = core::range_problem(v, r); !why.empty()) fail(key, why);
}

double YamlReader::number(const std::string& key, double def, Range range) {
  read_.insert(key);
  double v = def;
  if (has(key)) {
    v = to_number(scalar_node(key), key);
    check_range(v, key, range);
  }
  (*resolved_)[key] = number_node(v);
  return v;
}

double YamlReader::required_number(const std::string& key, Range range) {
  read_.insert(key);
  if (!has(key)) fail(key, "required key is missing");
  const double v = to_number(scalar_node(key), key);
  check_range(v, key, range);
  (*resolved_)[key] = number_node(v);
  return v;
}

std::optional<double> YamlReader::optional_number(const std::string& key, Range range) {
  read_.insert(key);
  if (!has(key)) return std::nullopt;
  const double v = to_number(scalar_node(key), key);
  check_range(v, key, range);
  (*resolved_)[key] = number_node(v);
  return v;
}

std::int64_t YamlReader::integer(const std::string& key, std::int64_t def, std::int64_t min,
                                 std::int64_t max) {
  read_.insert(key);
  std::int64_t v = def;
  if (has(key)) {
    const YAML::Node n = scalar_node(key);
    if (!YAML::convert<std::int64_t>::decode(n, v)) {
      fail(key, "expected a whole number, got " + core::excerpt(n.Scalar()));
    }
    if (v < min || v > max) {
      fail(key, "value " + std::to_string(v) + " is out of range: must be between " +
                    std::to_string(min) + " and " + std::to_string(max));
    }
  }
  (*resolved_)[key] = v;
  return v;
}

bool YamlReader::boolean(const std::string& key, bool def) {
  read_.insert(key);
  bool v = def;
  if (has(key)) {
    const YAML::Node n = scalar_node(key);
    if (!YAML::convert<bool>::decode(n, v)) {
      fail(key, "expected true or false, got " + core::excerpt(n.Scalar()));
    }
  }
  (*resolved_)[key] = v;
  return v;
}

std::string YamlReader::text_value(const std::string& key) const {
  std::string v = scalar_node(key).Scalar();
  // Names and descriptions reach JSON files (truth.json, calibration.json), which must be
  // UTF-8: a stray Latin-1 byte crashed the JSON writer after four files were written.
  if (const std::string why = core::utf8_problem(v); !why.empty()) {
    fail(key, why + "; save the scene as UTF-8");
  }
  return v;
}

std::string YamlReader::text(const std::string& key, const std::string& def) {
  read_.insert(key);
  std::string v = def;
  if (has(key)) v = text_value(key);
  (*resolved_)[key] = v;
  return v;
}

std::string YamlReader::required_text(const std::string& key) {
  read_.insert(key);
  if (!has(key)) fail(key, "required key is missing");
  std::string v = text_value(key);
  (*resolved_)[key] = v;
  return v;
}

std::string YamlReader::choice(const std::string& key, const std::string& def,
                               const std::vector<std::string>& allowed) {
  const std::string v = text(key, def);
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, core::excerpt(v) + " is not one of: " + list);
}

std::vector<double> YamlReader::numbers(const std::string& key, const std::vector<double>& def,
                                        Range range) {
  read_.insert(key);
  std::vector<double> v = def;
  if (has(key)) {
    const YAML::Node n = node_[key];
    if (!n.IsSequence() || n.size() != def.size()) {
      fail(key, "expected a list of " + std::to_string(def.size()) + " numbers");
    }
    for (std::size_t i = 0; i < def.size(); ++i) {
      v[i] = to_number(n[i], key);
      check_range(v[i], key, range);
    }
  }
  YAML::Node out(YAML::NodeType::Sequence);
  out.SetStyle(YAML::EmitterStyle::Flow);
  for (double x : v) out.push_back(number_node(x));
  (*resolved_)[key] = out;
  return v;
}

YamlReader YamlReader::child(const std::string& key) {
  read_.insert(key);
  YAML::Node sub = has_section(key) ? node_[key] : YAML::Node();
  (*resolved_)[key] = YAML::Node(YAML::NodeType::Map);
  return YamlReader(sub, file_, key_path(key), std::make_shared<YAML::Node>((*resolved_)[key]));
}

std::vector<YamlReader> YamlReader::children(const std::string& key) {
  read_.insert(key);
  std::vector<YamlReader> out;
  YAML::Node list(YAML::NodeType::Sequence);
  (*resolved_)[key] = list;
  if (!has_section(key)) return out;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    YAML::Node item(YAML::NodeType::Map);
    (*resolved_)[key].push_back(item);
    out.emplace_back(YamlReader(n[i], file_, key_path(key) + "[" + std::to_string(i) + "]",
                                std::make_shared<YAML::Node>((*resolved_)[key][i])));
  }
  return out;
}

void YamlReader::finish() {
  if (!node_ || !node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!read_.count(k)) {
      std::ostringstream os;
      os << where(file_, it->first.Mark().line + 1) << ": " << key_path(k) << ": "
         << unknown_key_text(key_path(k));
      throw core::InputError(os.str());
    }
  }
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const std::string shown = core::cut(assignment);  // a 1 MB value is not echoed whole
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw core::InputError("--set " + shown + ": expected KEY=VALUE, e.g. trial.release_deg=-30");
  }
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw core::InputError("--set " + shown + ": value is not valid YAML: " + e.msg);
  }
  // Walk by index-aware path: "a.b[2].c".
  std::vector<YAML::Node> chain{root};
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    std::string part =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw core::InputError("--set " + shown + ": empty key in path");
    YAML::Node cur = chain.back();
    std::optional<std::size_t> index;
    const auto br = part.find('[');
    if (br != std::string::npos) {
      if (part.back() != ']') throw core::InputError("--set " + shown + ": bad index in path");
      // Digits only, at most 9 of them: std::stoul would take "-1", "1x" or a 20-digit index
      // and throw its own words.
      const std::string digits = part.substr(br + 1, part.size() - br - 2);
      if (digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string::npos) {
        throw core::InputError("--set " + shown + ": index [" + digits +
                               "] must be a whole number below 10^9");
      }
      index = std::stoul(digits);
      part = part.substr(0, br);
    }
    const bool last = dot == std::string::npos;
    if (index) {
      YAML::Node seq = cur[part];
      if (!seq.IsSequence() || *index >= seq.size()) {
        throw core::InputError("--set " + shown + ": " + part + " has no element " +
                               std::to_string(*index));
      }
      if (last) {
        seq[*index] = value;
        return;
      }
      chain.push_back(seq[*index]);
    } else {
      if (last) {
        // A fresh key node, without the file's line: an error in the value is then reported
        // as the --set's, not as the file line it replaced.
        if (cur.IsMap() && cur[part]) cur.remove(part);
        cur[part] = value;
        return;
      }
      if (!cur[part] || cur[part].IsNull()) cur[part] = YAML::Node(YAML::NodeType::Map);
      if (!cur[part].IsMap()) {
        throw core::InputError("--set " + shown + ": " + part +
                               " holds a value, not keys: the path goes too deep");
      }
      chain.push_back(cur[part]);
    }
    start = dot + 1;
  }
}

}  // namespace gyrorig::scene
