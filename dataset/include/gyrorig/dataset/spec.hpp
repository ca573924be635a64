#pragma once
// The dataset spec (docs/datasets.md):
//
//   dataset: {name: paper_tolerances, description: ...}   # name required, a plain file name
//   base: ../paper_idg300.yaml      # the scene, relative to this file
//   trials: 1000                    # how many trials, ids 0 ... trials - 1
//   seed: 7                         # every trial's draws and streams derive from (seed, id)
//   params:                         # drawn per trial: the sweep's distributions
//     sensors.board.gyro.axes.y.scale_V_per_dps: {normal: [0.002, 0.0001]}
//   include: [recording, truth]     # any of recording, truth, frames (default: both first)
//   frames: {count: 30, fps: 30}    # with frames: the camera's, from 0.5 s before release
//   truth_rate_Hz: 200              # the truth trace's rate (default: the logger's)
//   split: {train: 0.8, val: 0.1, test: 0.1}   # fractions summing to 1
//
// Everything is checked before a trial runs: a bad spec is a core::InputError
// "FILE:LINE: key: message" (exit status 2, nothing written).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gyrorig/sweep/sweep_file.hpp"

namespace gyrorig::dataset {

struct Split {
  double train = 0.8, val = 0.1, test = 0.1;
};

struct Include {
  bool recording = true, truth = true, frames = false;
};

struct FramesSpec {
  std::size_t count = 30;  // frames per trial (fewer if the trial ends first)
  double fps = 30.0;       // of trial time, the first 0.5 s before release
};

struct DatasetSpec {
  std::string file;  // the spec file
  std::string text;  // its bytes, kept in the dataset's root attributes
  std::string name, description;
  std::string base;  // the base scene's path (resolved against the spec's folder)
  // `base:` as the spec writes it (relative to the spec's folder): how the dataset's files
  // name the scene, so their bytes depend on neither the working folder nor how the spec's
  // path was typed.
  std::string base_in_spec;
  std::size_t trials = 0;
  std::uint64_t seed = 1;
  std::vector<sweep::SweptKey> params;  // in written order
  Include include;
  FramesSpec frames;           // with include.frames
  double truth_rate_Hz = 0.0;  // resolved: the spec's, or the base scene's logger rate
  Split split;
  std::vector<std::string> channels;  // the base scene's calibrated gyros (the index's columns)
};

inline constexpr std::size_t kMaxTrials = 10'000'000;
inline constexpr std::size_t kMaxSpecBytes = 60'000;  // a root attribute of dataset.h5
inline constexpr std::size_t kMaxFramesPerTrial = 10'000;
// A trial's frames are held in memory until written: their pixels are bounded per trial.
inline constexpr std::size_t kMaxFrameBytesPerTrial = std::size_t{1} << 30;

// Reads and checks a spec. Throws core::InputError naming the file, line and key.
DatasetSpec read_dataset_spec(const std::string& path);

}  // namespace gyrorig::dataset
