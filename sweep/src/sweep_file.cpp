#include "gyrorig/sweep/sweep_file.hpp"

#include <filesystem>
#include <set>

#include "gyrorig/calib/method_scales.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sweep/calibration_keys.hpp"
#include "gyrorig/sweep/yaml_checks.hpp"
#include "sweep_checks.hpp"

namespace gyrorig::sweep {

using detail::fail_at;
using detail::only_keys;
using detail::text_value;

bool SweptKey::is_calibration() const { return key.rfind(kCalibratePrefix, 0) == 0; }

std::string to_string(SampleMethod m) {
  switch (m) {
    case SampleMethod::kLhs:
      return "lhs";
    case SampleMethod::kSobol:
      return "sobol";
    case SampleMethod::kMorris:
      return "morris";
    default:
      return "none";
  }
}

std::size_t SweepSpec::grid_points() const {
  std::size_t n = 1;
  for (const auto& k : grid) n *= k.values.values.size();
  return n;
}

std::size_t SweepSpec::sample_points() const {
  const std::size_t d = sample.params.size();
  switch (sample.method) {
    case SampleMethod::kLhs:
      return sample.count;
    case SampleMethod::kSobol:
      return sample.count * (d + 2);
    case SampleMethod::kMorris:
      return sample.count * (d + 1);
    default:
      return 1;
  }
}

const std::vector<std::string>& calibration_methods() {
  static const std::vector<std::string> m(calib::kScaleMethods.begin(), calib::kScaleMethods.end());
  return m;
}

std::vector<std::string> method_keys(bool encoder) {
  std::vector<std::string> m = calibration_methods();
  if (encoder) {
    for (const auto& k : calibration_methods()) m.push_back(kEncoderPrefix + k);
    m.push_back(std::string(kAllReferencesPrefix) + "least_squares");
  }
  return m;
}

std::vector<std::string> metric_columns(const std::vector<std::string>& channels, bool encoder) {
  std::vector<std::string> c = {"omega_n_rad_s", "zeta", "swing_s", "peak_rate_dps"};
  for (const auto& ch : channels) {
    for (const auto& m : method_keys(encoder)) {
      for (const char* q : {"scale_V_per_dps", "scale_err_pct", "ci95_width_pct", "covers"}) {
        c.push_back(ch + "." + m + "." + q);
      }
    }
    c.push_back(ch + ".truth_scale_V_per_dps");
    c.push_back(ch + ".zero_bias_err_mV");
  }
  return c;
}

namespace {

constexpr std::int64_t kMaxSeeds = 1'000'000;
constexpr std::int64_t kMaxSeed = 9'223'372'036'854'775'807;

std::vector<SweptKey> read_keys(const YAML::Node& node, const std::string& file,
                                const std::string& section, bool discrete_only) {
  detail::check_mapping(node, file, section);
  if (node.size() == 0) fail_at(node, file, section, "is empty: give at least one key");
  std::vector<SweptKey> keys;
  for (auto it = node.begin(); it != node.end(); ++it) {
    SweptKey k;
    k.key = it->first.Scalar();
    k.line = it->first.Mark().line + 1;
    const std::string where = section + "." + k.key;
    k.values = read_distribution(it->second, file, where);
    if (discrete_only && !k.values.discrete()) {
      fail_at(it->first, file, where,
              "a grid takes a list or {from, to, count}; sample a distribution under "
              "sample.params");
    }
    if (k.key == "seed" || k.key.rfind("seed=", 0) == 0) {
      fail_at(it->first, file, where, "the seeds come from 'seeds' and the base scene's seed");
    }
    keys.push_back(std::move(k));
  }
  return keys;
}

SampleMethod method_of(const YAML::Node& n, const std::string& file) {
  const std::string m = text_value(n, file, "sample.method");
  if (m == "lhs") return SampleMethod::kLhs;
  if (m == "sobol") return SampleMethod::kSobol;
  if (m == "morris") return SampleMethod::kMorris;
  fail_at(n, file, "sample.method", "'" + m + "' is not one of: lhs, sobol, morris");
}

void read_sample(SweepSpec& s, const YAML::Node& n) {
  only_keys(n, s.file, "sample", {"method", "count", "seed", "levels", "params"});
  s.sample.method = n["method"] ? method_of(n["method"], s.file) : SampleMethod::kLhs;
  if (!n["count"]) fail_at(n, s.file, "sample.count", "required key is missing");
  s.sample.count = static_cast<std::size_t>(
      detail::whole_number(n["count"], s.file, "sample.count", 1, kMaxSeeds));
  if (n["seed"]) {
    s.sample.seed = static_cast<std::uint64_t>(
        detail::whole_number(n["seed"], s.file, "sample.seed", 0, kMaxSeed));
  }
  if (n["levels"]) {
    if (s.sample.method != SampleMethod::kMorris) {
      fail_at(n["levels"], s.file, "sample.levels", "levels is for method: morris only");
    }
    const auto p = detail::whole_number(n["levels"], s.file, "sample.levels", 2, 1000);
    if (p % 2 != 0) fail_at(n["levels"], s.file, "sample.levels", "must be an even number");
    s.sample.levels = static_cast<int>(p);
  }
  if (!n["params"]) fail_at(n, s.file, "sample.params", "required key is missing");
  s.sample.params = read_keys(n["params"], s.file, "sample.params", false);
  if (s.sample.method == SampleMethod::kSobol && s.sample.params.size() > 16) {
    fail_at(n["params"], s.file, "sample.params", "sobol takes at most 16 parameters");
  }
}

// seeds: N, or seeds: {count: N, common: BOOL} (count required).
void read_seeds(SweepSpec& s, const YAML::Node& n) {
  if (!n.IsMap()) {
    s.seeds = static_cast<std::size_t>(detail::whole_number(n, s.file, "seeds", 1, kMaxSeeds));
    return;
  }
  only_keys(n, s.file, "seeds", {"count", "common"});
  if (!n["count"]) fail_at(n, s.file, "seeds.count", "required key is missing");
  s.seeds = static_cast<std::size_t>(
      detail::whole_number(n["count"], s.file, "seeds.count", 1, kMaxSeeds));
  if (n["common"]) s.common_seeds = detail::boolean_value(n["common"], s.file, "seeds.common");
}

// The base scene's seed and calibrated channels.
void fill_from_base(SweepSpec& s) {
  const scene::Scene scene = scene::load_scene(s.base);
  s.base_seed = scene.seed;
  s.channels = calibrated_channels(scene);
  s.encoder = scene.sensors.encoder.has_value();
}

// A swept key that sets the encoder's parameters makes one (scene.hpp's overrides).
void note_swept_encoder(SweepSpec& s) {
  const auto sets_encoder = [](const std::string& key) {
    return key.rfind("sensors.encoder.", 0) == 0 || key == "sensors.encoder";
  };
  for (const auto& k : s.grid) s.encoder = s.encoder || sets_encoder(k.key);
  for (const auto& p : s.sample.params) s.encoder = s.encoder || sets_encoder(p.key);
}

}  // namespace

SweepSpec point_sweep(const std::string& file, const std::string& name, const std::string& base,
                      std::vector<SweptKey> keys, std::size_t seeds) {
  SweepSpec s;
  s.file = file;
  s.name = name;
  s.base = base;
  s.seeds = seeds;
  s.grid = std::move(keys);
  fill_from_base(s);
  note_swept_encoder(s);
  detail::default_objective(s);
  detail::check_keys_on_base(s);
  return s;
}

namespace {

// A sweep's root mapping; `path` names it in messages, a relative base is under `folder`.
SweepSpec read_sweep_node(const YAML::Node& root, const std::string& path,
                          const std::filesystem::path& folder, const ReadOptions& options) {
  SweepSpec s;
  s.file = path;
  only_keys(root, path, "", {"sweep", "base", "seeds", "grid", "sample", "objective"});
  detail::read_named_header(root, path, "sweep", s.name, s.description);
  s.base = detail::base_scene_path(root, path, folder);
  if (root["seeds"]) read_seeds(s, root["seeds"]);
  if (root["grid"]) s.grid = read_keys(root["grid"], path, "grid", true);
  if (root["sample"]) read_sample(s, root["sample"]);
  for (const auto& p : s.sample.params) {
    for (const auto& g : s.grid) {
      if (p.key == g.key) {
        throw core::InputError(core::Where{path, p.line, "sample.params." + p.key},
                               "also in grid (line " + std::to_string(g.line) + "): keep one");
      }
    }
  }
  fill_from_base(s);
  note_swept_encoder(s);
  detail::read_objective(s, root["objective"]);
  if (options.expected_cases && s.cases() != *options.expected_cases) {
    throw core::InputError(
        core::Where{path, 0, ""},
        std::to_string(s.cases()) + " cases, where it had " +
            std::to_string(*options.expected_cases) +
            " when its shards ran: the sweep file or its base scene changed since the "
            "shards were made");
  }
  const std::size_t limit = options.max_cases.value_or(kDefaultMaxCases);
  if (s.cases() > limit) {
    throw core::InputError(
        core::Where{path, 0, ""},
        std::to_string(s.cases()) + " cases (" + std::to_string(s.points()) + " points x " +
            std::to_string(s.seeds) + " seeds) exceed " +
            (options.max_cases ? "--max-cases " + std::to_string(limit)
                               : "a million; give --max-cases N to run that many"));
  }
  detail::check_keys_on_base(s);
  return s;
}

}  // namespace

SweepSpec read_sweep_file(const std::string& path, const ReadOptions& options) {
  return read_sweep_node(detail::load_yaml_mapping(path, "the sweep file"), path,
                         std::filesystem::path(path).parent_path(), options);
}

SweepSpec read_sweep_text(const std::string& text, const std::string& name,
                          const std::filesystem::path& folder, const ReadOptions& options) {
  if (text.size() > core::kMaxSmallFileBytes) {
    throw core::InputError(core::Where{name, 0, ""}, "a sweep of over 1 MiB of text");
  }
  return read_sweep_node(detail::parse_yaml_mapping(text, name, "the sweep"), name, folder,
                         options);
}

}  // namespace gyrorig::sweep
