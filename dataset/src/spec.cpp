#include "gyrorig/dataset/spec.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>

#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sweep/calibration_keys.hpp"
#include "gyrorig/sweep/yaml_checks.hpp"

namespace gyrorig::dataset {

using sweep::detail::fail_at;
using sweep::detail::only_keys;
using sweep::detail::text_value;

namespace {

constexpr std::int64_t kMaxSeed = 9'223'372'036'854'775'807;

void read_params(DatasetSpec& s, const YAML::Node& n) {
  sweep::detail::check_mapping(n, s.file, "params");
  for (auto it = n.begin(); it != n.end(); ++it) {
    sweep::SweptKey k;
    k.key = it->first.Scalar();
    k.line = it->first.Mark().line + 1;
    const std::string where = "params." + k.key;
    k.values = sweep::read_distribution(it->second, s.file, where);
    // A trial's seeds derive from (seed, id).
    if (k.key == "seed") fail_at(it->first, s.file, where, "the seed comes from 'seed'");
    try {
      if (k.is_calibration()) {  // calibrate.<option>, checked on its range as calibrate's
        calib::CalibrationOptions o;
        for (double u : {0.0, 0.5, 0.999999})
          sweep::set_calibration_option(o, k.key.substr(std::strlen(sweep::kCalibratePrefix)),
                                        k.values.text_at(u));
      } else {
        scene::load_scene(s.base, {k.key + "=" + k.values.text_at(0.5)});
      }
    } catch (const core::InputError& e) {
      throw core::InputError(core::Where{s.file, k.line, where},
                             "at " + k.values.text_at(0.5) + ": " + e.what());
    }
    s.params.push_back(std::move(k));
  }
}

void read_include(DatasetSpec& s, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() == 0) {
    fail_at(n, s.file, "include", "expected a list of: recording, truth, frames");
  }
  s.include = Include{false, false, false};
  for (const auto& item : n) {
    const std::string v = item.IsScalar() ? item.Scalar() : "";
    bool* flag = v == "recording" ? &s.include.recording
                 : v == "truth"   ? &s.include.truth
                 : v == "frames"  ? &s.include.frames
                                  : nullptr;
    if (!flag)
      fail_at(item, s.file, "include", "'" + v + "' is not one of: recording, truth, frames");
    if (*flag) fail_at(item, s.file, "include", "'" + v + "' given twice");
    *flag = true;
  }
}

void read_frames(DatasetSpec& s, const YAML::Node& root, const scene::Scene& base) {
  const YAML::Node n = root["frames"];
  if (n && !s.include.frames) fail_at(n, s.file, "frames", "given, but include has no frames");
  if (!s.include.frames || !n) return;
  only_keys(n, s.file, "frames", {"count", "fps"});
  if (n["count"]) {
    s.frames.count = static_cast<std::size_t>(sweep::detail::whole_number(
        n["count"], s.file, "frames.count", 1, static_cast<std::int64_t>(kMaxFramesPerTrial)));
  }
  if (n["fps"]) {
    s.frames.fps = sweep::detail::finite_number(n["fps"], s.file, "frames.fps");
    if (!(s.frames.fps > 0.0) || s.frames.fps > 1000.0)
      fail_at(n["fps"], s.file, "frames.fps", "must be above 0 and at most 1000");
  }
  const std::size_t frame_bytes =
      static_cast<std::size_t>(base.camera.width_px) * base.camera.height_px * 3;
  if (frame_bytes * s.frames.count > kMaxFrameBytesPerTrial) {
    fail_at(n, s.file, "frames",
            std::to_string(s.frames.count) + " frames of " + std::to_string(base.camera.width_px) +
                "x" + std::to_string(base.camera.height_px) + " are more than 1 GiB a trial");
  }
}

void read_split(DatasetSpec& s, const YAML::Node& n) {
  only_keys(n, s.file, "split", {"train", "val", "test"});
  s.split = Split{0.0, 0.0, 0.0};
  for (auto [key, value] : {std::pair{"train", &s.split.train}, std::pair{"val", &s.split.val},
                            std::pair{"test", &s.split.test}}) {
    if (!n[key]) continue;
    *value = sweep::detail::finite_number(n[key], s.file, std::string("split.") + key);
    if (*value < 0.0 || *value > 1.0) {
      fail_at(n[key], s.file, std::string("split.") + key, "must be between 0 and 1");
    }
  }
  const double sum = s.split.train + s.split.val + s.split.test;
  // Fractions written with a few decimals do not sum to exactly 1 in binary.
  if (std::abs(sum - 1.0) > 1e-9) {
    fail_at(n, s.file, "split", "the fractions sum to " + std::to_string(sum) + ", not 1");
  }
}

void read_truth_rate(DatasetSpec& s, const YAML::Node& root, const scene::Scene& base) {
  const double internal_Hz = base.trial.internal_rate_Hz;
  s.truth_rate_Hz = base.sensors.logger.sample_rate_Hz;
  if (!root["truth_rate_Hz"]) return;
  s.truth_rate_Hz = sweep::detail::finite_number(root["truth_rate_Hz"], s.file, "truth_rate_Hz");
  if (!(s.truth_rate_Hz > 0.0) || s.truth_rate_Hz > internal_Hz) {
    fail_at(root["truth_rate_Hz"], s.file, "truth_rate_Hz",
            "must be above 0 and at most the base scene's trial.internal_rate_Hz = " +
                std::to_string(internal_Hz) + " Hz");
  }
}

YAML::Node load_yaml(DatasetSpec& s) {
  s.text = core::read_input_file(s.file, core::kMaxSmallFileBytes, "give a dataset spec (YAML)");
  // dataset.h5 keeps the spec as a root attribute, and HDF5's compact attributes hold 64 KiB.
  if (s.text.size() > kMaxSpecBytes) {
    throw core::InputError(core::Where{s.file, 0, ""},
                           "the spec is " + std::to_string(s.text.size()) + " bytes, more than " +
                               std::to_string(kMaxSpecBytes) + " (dataset.h5 keeps it whole)");
  }
  try {
    YAML::Node root = YAML::Load(s.text);
    if (!root || root.IsNull()) throw core::InputError(s.file + ": the dataset spec is empty");
    return root;
  } catch (const YAML::ParserException& e) {
    throw core::InputError(s.file + ":" + std::to_string(e.mark.line + 1) +
                           ": YAML syntax error: " + e.msg);
  }
}

}  // namespace

DatasetSpec read_dataset_spec(const std::string& path) {
  DatasetSpec s;
  s.file = path;
  const YAML::Node root = load_yaml(s);
  only_keys(root, path, "",
            {"dataset", "base", "trials", "seed", "params", "include", "frames", "truth_rate_Hz",
             "split"});
  sweep::detail::read_named_header(root, path, "dataset", s.name, s.description);
  if (!root["base"]) fail_at(root, path, "base", "required key is missing (the base scene)");
  const std::filesystem::path base = text_value(root["base"], path, "base");
  s.base_in_spec = base.generic_string();
  s.base = (base.is_absolute() ? base : std::filesystem::path(path).parent_path() / base).string();
  if (!std::filesystem::is_regular_file(s.base)) {
    fail_at(root["base"], path, "base", "no scene file " + s.base);
  }
  if (!root["trials"]) fail_at(root, path, "trials", "required key is missing");
  s.trials = static_cast<std::size_t>(sweep::detail::whole_number(
      root["trials"], path, "trials", 1, static_cast<std::int64_t>(kMaxTrials)));
  if (root["seed"]) {
    s.seed = static_cast<std::uint64_t>(
        sweep::detail::whole_number(root["seed"], path, "seed", 0, kMaxSeed));
  }
  const scene::Scene scene = scene::load_scene(s.base);
  s.channels = sweep::calibrated_channels(scene);
  if (root["params"]) read_params(s, root["params"]);
  if (root["include"]) read_include(s, root["include"]);
  read_frames(s, root, scene);
  read_truth_rate(s, root, scene);
  if (root["split"]) read_split(s, root["split"]);
  return s;
}

}  // namespace gyrorig::dataset
