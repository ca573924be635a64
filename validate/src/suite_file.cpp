#include "gyrorig/validate/suite_file.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>

#include "gyrorig/core/fields.hpp"
#include "gyrorig/core/file_name.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/sweep/yaml_checks.hpp"
#include "gyrorig/validate/criteria.hpp"

namespace gyrorig::validate {

using sweep::detail::fail_at;
using sweep::detail::only_keys;
using sweep::detail::text_value;

namespace {

bool is_metric(const std::string& m) {
  const auto all = suite_metrics();
  return std::find(all.begin(), all.end(), m) != all.end();
}

// polarity: WORD or verdict: WORD.
Criterion word_criterion(const YAML::Node& key, const YAML::Node& value, const std::string& file,
                         const std::string& where) {
  Criterion c;
  c.metric = key.Scalar();
  c.line = key.Mark().line + 1;
  c.expected = text_value(value, file, where);
  const bool polarity = c.metric == "polarity";
  c.kind = polarity ? CriterionKind::kPolarity : CriterionKind::kVerdict;
  const bool known = polarity ? core::parse_polarity(c.expected).has_value()
                              : core::parse_verdict(c.expected).has_value();
  if (!known) {
    fail_at(value, file, where,
            "'" + c.expected + "' is not one of: " +
                (polarity ? "normal, inverted, unknown"
                          : "in_spec, out_of_spec, inconclusive, no_datasheet"));
  }
  return c;
}

// A metric's bounds so far: min, max and abs_max (as [-X, X]) must leave a value that passes,
// or the criterion fails on every run whatever the calibration does (zeta: {min: 1, max: 0}).
void require_satisfiable(const Criterion& c, const std::vector<Criterion>& earlier,
                         const YAML::Node& value, const std::string& file,
                         const std::string& where) {
  const auto lower = [](const Criterion& k) {
    return k.kind == CriterionKind::kMin      ? k.limit
           : k.kind == CriterionKind::kAbsMax ? -k.limit
                                              : -std::numeric_limits<double>::infinity();
  };
  const auto upper = [](const Criterion& k) {
    return k.kind == CriterionKind::kMax || k.kind == CriterionKind::kAbsMax
               ? k.limit
               : std::numeric_limits<double>::infinity();
  };
  for (const Criterion& e : earlier) {
    if (e.metric != c.metric) continue;
    if (std::max(lower(c), lower(e)) > std::min(upper(c), upper(e))) {
      fail_at(value, file, where,
              to_string(c.kind) + " " + core::format_number(c.limit) + " contradicts " +
                  to_string(e.kind) + " " + core::format_number(e.limit) + " (line " +
                  std::to_string(e.line) + "): no value can pass both");
    }
  }
}

// METRIC: {abs_max: X, max: X, min: X, rate_min: X} or METRIC.nees: {chi2_band: P}.
void numeric_criteria(const YAML::Node& key, const YAML::Node& value, const std::string& file,
                      const std::string& where, std::vector<Criterion>& out) {
  const std::string metric = key.Scalar();
  const bool nees = metric.size() > 5 && metric.compare(metric.size() - 5, 5, ".nees") == 0;
  if (!is_metric(metric)) {
    fail_at(key, file, where,
            "unknown metric (a results.csv column without the channel prefix, e.g. "
            "least_squares.scale_err_pct, zero_bias_err_mV, zeta, or <method>.nees)");
  }
  if (nees) {
    only_keys(value, file, where, {"chi2_band"});
  } else {
    only_keys(value, file, where, {"abs_max", "max", "min", "rate_min"});
  }
  if (value.size() == 0) fail_at(value, file, where, "is empty: give a limit");
  for (auto it = value.begin(); it != value.end(); ++it) {
    Criterion c;
    c.metric = metric;
    c.line = it->first.Mark().line + 1;
    const std::string k = it->first.Scalar();
    const std::string kwhere = where + "." + k;
    c.limit = sweep::detail::finite_number(it->second, file, kwhere);
    c.kind = k == "abs_max"    ? CriterionKind::kAbsMax
             : k == "max"      ? CriterionKind::kMax
             : k == "min"      ? CriterionKind::kMin
             : k == "rate_min" ? CriterionKind::kRateMin
                               : CriterionKind::kNees;
    if (c.kind == CriterionKind::kRateMin && !(c.limit >= 0.0 && c.limit <= 1.0)) {
      fail_at(it->second, file, kwhere, "must be a share in [0, 1]");
    }
    if (c.kind == CriterionKind::kNees && !(c.limit > 0.0 && c.limit < 1.0)) {
      fail_at(it->second, file, kwhere, "must be a probability in (0, 1), e.g. 0.95");
    }
    if (c.kind == CriterionKind::kAbsMax && c.limit < 0.0) {
      fail_at(it->second, file, kwhere, "must be >= 0");
    }
    require_satisfiable(c, out, it->second, file, kwhere);
    out.push_back(c);
  }
}

std::vector<Criterion> read_expect(const YAML::Node& n, const std::string& file,
                                   const std::string& where) {
  sweep::detail::check_mapping(n, file, where);
  if (n.size() == 0) fail_at(n, file, where, "is empty: give at least one criterion");
  std::vector<Criterion> out;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    const std::string kwhere = where + "." + k;
    if (k == "polarity" || k == "verdict") {
      out.push_back(word_criterion(it->first, it->second, file, kwhere));
    } else {
      numeric_criteria(it->first, it->second, file, kwhere, out);
    }
  }
  return out;
}

std::vector<sweep::SweptKey> read_set(const YAML::Node& n, const std::string& file,
                                      const std::string& where) {
  sweep::detail::check_mapping(n, file, where);
  std::vector<sweep::SweptKey> keys;
  for (auto it = n.begin(); it != n.end(); ++it) {
    sweep::SweptKey k;
    k.key = it->first.Scalar();
    k.line = it->first.Mark().line + 1;
    if (k.key == "seed") fail_at(it->first, file, where + ".seed", "the seeds come from 'seeds'");
    if (!it->second.IsScalar()) fail_at(it->second, file, where + "." + k.key, "expected a value");
    k.values.values = {it->second.Scalar()};
    keys.push_back(std::move(k));
  }
  return keys;
}

// The case's scene, its keys checked on it, and the channel its criteria read.
void resolve_case(SuiteCase& c, const YAML::Node& n, const std::string& file,
                  const std::string& where, std::vector<sweep::SweptKey> keys, std::size_t seeds) {
  const std::filesystem::path scene = text_value(n["scene"], file, where + ".scene");
  c.scene =
      (scene.is_absolute() ? scene : std::filesystem::path(file).parent_path() / scene).string();
  if (!std::filesystem::is_regular_file(c.scene)) {
    fail_at(n["scene"], file, where + ".scene", "no scene file " + c.scene);
  }
  try {
    c.sweep = sweep::point_sweep(file, c.name, c.scene, std::move(keys), seeds);
  } catch (const core::InputError& e) {
    // point_sweep names a key as a sweep's grid.<key>: name it as this file writes it.
    std::string key = e.where().key;
    if (key.rfind("grid.", 0) == 0) key = where + ".set." + key.substr(5);
    throw core::InputError(core::Where{e.where().file, e.where().line, key}, e.message());
  }
  const auto& channels = c.sweep.channels;
  if (n["channel"]) {
    c.channel = text_value(n["channel"], file, where + ".channel");
    if (std::find(channels.begin(), channels.end(), c.channel) == channels.end()) {
      std::string list;
      for (const auto& ch : channels) {
        if (!list.empty()) list += ", ";
        list += ch;
      }
      fail_at(n["channel"], file, where + ".channel",
              "'" + c.channel + "' is not a calibrated channel of the scene (" + list + ")");
    }
  } else if (channels.size() == 1) {
    c.channel = channels.front();
  } else {
    fail_at(n, file, where + ".channel",
            "the scene calibrates " + std::to_string(channels.size()) + " channels: name one");
  }
  // A reference named but absent: a criterion against the encoder, or over every reference
  // at once, on a rig without one.
  for (const Criterion& k : c.criteria) {
    if (!c.sweep.encoder && (k.metric.rfind(sweep::kEncoderPrefix, 0) == 0 ||
                             k.metric.rfind(sweep::kAllReferencesPrefix, 0) == 0)) {
      throw core::InputError(core::Where{file, k.line, where + ".expect." + k.metric},
                             "the scene has no encoder (sensors.encoder) to calibrate against");
    }
  }
}

SuiteCase read_case(const YAML::Node& n, const std::string& file, std::size_t index) {
  const std::string where = "cases[" + std::to_string(index) + "]";
  only_keys(n, file, where,
            {"name", "scene", "set", "seeds", "expect", "known_failure", "channel"});
  for (const char* k : {"name", "scene", "expect"}) {
    if (!n[k]) fail_at(n, file, where + "." + k, "required key is missing");
  }
  SuiteCase c;
  c.line = n.Mark().line + 1;
  c.name = text_value(n["name"], file, where + ".name");
  // The name is the folder of the case's seeds, handed to --calibrator's command line.
  if (const std::string why = core::portable_file_name_problem(c.name); !why.empty()) {
    fail_at(n["name"], file, where + ".name", "'" + c.name + "' " + why);
  }
  std::size_t seeds = 1;
  if (n["seeds"]) {
    seeds = static_cast<std::size_t>(sweep::detail::whole_number(
        n["seeds"], file, where + ".seeds", 1, static_cast<std::int64_t>(kMaxSuiteSeeds)));
  }
  if (n["known_failure"]) {
    if (!YAML::convert<bool>::decode(n["known_failure"], c.known_failure)) {
      fail_at(n["known_failure"], file, where + ".known_failure", "expected true or false");
    }
  }
  c.criteria = read_expect(n["expect"], file, where + ".expect");
  std::vector<sweep::SweptKey> keys;
  if (n["set"]) keys = read_set(n["set"], file, where + ".set");
  resolve_case(c, n, file, where, std::move(keys), seeds);
  return c;
}

}  // namespace

std::vector<std::string> suite_metrics() {
  const std::string ch = "ch";
  std::vector<std::string> out;
  for (const auto& c : sweep::metric_columns({ch}, true)) {
    out.push_back(c.rfind(ch + ".", 0) == 0 ? c.substr(ch.size() + 1) : c);
  }
  for (const auto& m : sweep::method_keys(true)) out.push_back(m + ".nees");
  return out;
}

SuiteSpec read_suite_file(const std::string& path) {
  SuiteSpec s;
  s.file = path;
  const YAML::Node root = sweep::detail::load_yaml_mapping(path, "the suite file");
  only_keys(root, path, "", {"suite", "cases"});
  sweep::detail::read_named_header(root, path, "suite", s.name, s.description);
  const YAML::Node cases = root["cases"];
  if (!cases) fail_at(root, path, "cases", "required key is missing (a list of cases)");
  if (!cases.IsSequence() || cases.size() == 0) {
    fail_at(cases, path, "cases", "expected a list of at least one case");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SuiteCase c = read_case(cases[i], path, i);
    if (!names.insert(c.name).second) {
      fail_at(cases[i]["name"], path, "cases[" + std::to_string(i) + "].name",
              "'" + c.name + "' is the name of an earlier case; names must be unique");
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

}  // namespace gyrorig::validate
