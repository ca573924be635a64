#pragma once
// The sweep file (docs in scenes/sweeps/README.md):
//
//   sweep: {name: dead_weight, description: ...}   # name required, a plain file name
//   base: ../paper_idg300.yaml                      # the scene, relative to this file
//   seeds: 5                                        # cases per design point (default 1), or
//   seeds: {count: 5, common: true}                 # seed j the same on every point (paired)
//   grid:                                           # a cross product, keys in written order
//     rig.dead_weights[0].mass_kg: [0.1, 0.2, 0.4]
//     trial.release_deg: {from: -20, to: -60, count: 5}
//   sample:                                         # sampled points, crossed with the grid
//     method: lhs                                   # lhs (default), sobol, morris
//     count: 50                                     # lhs: points; sobol: base rows N (N (d + 2)
//                                                   # points); morris: trajectories (d + 1 each)
//     seed: 3                                       # lhs, morris and the bootstrap (default 1)
//     levels: 4                                     # morris only: grid levels (even, default 4)
//     params: {KEY: distribution, ...}
//   objective: {minimize: least_squares.ci95_width_pct}   # or maximize: a results column
//
// Keys are the scene's own paths as --set takes them, or calibrate.<option>
// (calibration_keys.hpp). Everything is checked before any case runs: each key is applied to
// the base scene at the few values that stand for all it takes (sweep_checks.hpp), and a bad
// file is a core::InputError "FILE:LINE: key: message".
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sweep/distributions.hpp"

namespace gyrorig::sweep {

// The gyro channels calibrate reads from the scene's recording (those along the pivot): the
// sweep's results columns and the dataset's index are made per channel.
std::vector<std::string> calibrated_channels(const scene::Scene& scene);

struct SweptKey {
  std::string key;  // scene path (rig.pivot.viscous_Nms_per_rad) or calibrate.<option>
  int line = 0;     // in the sweep file
  Distribution values;
  bool is_calibration() const;
};

enum class SampleMethod { kNone, kLhs, kSobol, kMorris };
std::string to_string(SampleMethod m);

struct SampleSpec {
  SampleMethod method = SampleMethod::kNone;  // kNone: no sample section
  std::size_t count = 0;
  std::uint64_t seed = 1;
  int levels = 4;  // Morris
  std::vector<SweptKey> params;
};

struct Objective {
  bool minimize = true;
  std::string metric;  // as written
  std::string column;  // the results column it names (a channel prefix added when left out)
  int line = 0;
};

struct SweepSpec {
  std::string file;  // the sweep file
  std::string name, description;
  std::string base;             // the base scene's path (resolved against the sweep file's folder)
  std::uint64_t base_seed = 1;  // the base scene's seed: the sweep's seed
  std::vector<std::string> channels;  // the base scene's calibrated gyro channels
  // The base scene has an encoder, or a swept key is one of sensors.encoder.*: results then
  // also carry every method against the encoder (encoder.<method>, method_keys).
  bool encoder = false;
  std::size_t seeds = 1;
  // seeds: {common: true}: case (point p, seed j) draws from (base_seed, j), not from its case
  // index, so seed j of every point sees the same noise and points differ by their keys alone.
  bool common_seeds = false;
  std::vector<SweptKey> grid;
  SampleSpec sample;
  Objective objective;  // default: minimize <first channel>.least_squares.scale_err_pct

  std::size_t grid_points() const;    // 1 without a grid
  std::size_t sample_points() const;  // 1 without a sample
  std::size_t points() const { return grid_points() * sample_points(); }
  std::size_t cases() const { return points() * seeds; }
};

inline constexpr std::size_t kDefaultMaxCases = 1'000'000;

struct ReadOptions {
  // More cases than this are refused; without it, more than kDefaultMaxCases.
  std::optional<std::size_t> max_cases;
  // The case count its shards recorded (cases.jsonl, for merge): another count is refused as
  // "the sweep file or its base scene changed since the shards were made", before any limit or
  // key check.
  std::optional<std::size_t> expected_cases;
};

// Reads and checks a sweep file. Throws core::InputError naming the file, line and key.
SweepSpec read_sweep_file(const std::string& path, const ReadOptions& options = {});
// The same for a sweep held as text (Python's dict, as JSON): `name` stands for the file in
// messages, and a relative base scene is taken under `folder`.
SweepSpec read_sweep_text(const std::string& text, const std::string& name,
                          const std::filesystem::path& folder, const ReadOptions& options = {});

// A sweep of one design point built in code, not read from a file (validate/'s cases): the
// base scene's seed and calibrated channels, the default objective, `keys` (each one value,
// a one-item list) checked on the base scene as a file's grid is. `file` and each key's line
// name where the keys were written, for messages.
SweepSpec point_sweep(const std::string& file, const std::string& name, const std::string& base,
                      std::vector<SweptKey> keys, std::size_t seeds);

// The per-case metrics (results.csv's columns after the varied keys and before status):
// omega_n_rad_s, zeta, swing_s, peak_rate_dps, then per channel and method
// <channel>.<method>.{scale_V_per_dps, scale_err_pct, ci95_width_pct, covers}, then per channel
// <channel>.truth_scale_V_per_dps and <channel>.zero_bias_err_mV.
// With `encoder`, each channel's methods are followed by the same methods against the
// encoder, <channel>.encoder.<method>.{...}.
std::vector<std::string> metric_columns(const std::vector<std::string>& channels,
                                        bool encoder = false);

// The calibration methods compared with the truth, in pipeline::compare_with_truth's order.
const std::vector<std::string>& calibration_methods();
// calibration_methods(), then with `encoder` each again as encoder.<method>.
std::vector<std::string> method_keys(bool encoder);
inline constexpr const char* kEncoderPrefix = "encoder.";
// With an encoder, least squares over the pot and the encoder at once has the columns
// <channel>.all_references.least_squares.* (calib/reference_combination.hpp).
inline constexpr const char* kAllReferencesPrefix = "all_references.";

}  // namespace gyrorig::sweep
