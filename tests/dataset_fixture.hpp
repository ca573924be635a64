#pragma once
// A small dataset made once per test binary through the gyrorig command (1 and 2 threads),
// shared by the dataset tests: three trials of the paper scene with a drawn release angle and
// a drawn gyro sensitivity, the swing stopped early to keep them short.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_gyrorig.hpp"

namespace gyrorig::testing {

inline std::string dataset_spec_text(std::size_t trials) {
  return "dataset: {name: small, description: test}\n"
         "base: " GYRORIG_TEST_DATA_DIR
         "/../../scenes/paper_idg300.yaml\n"
         "trials: " +
         std::to_string(trials) +
         "\n"
         "seed: 5\n"
         "params:\n"
         "  trial.release_deg: {uniform: [-30, -20]}\n"
         "  trial.stop_amplitude_deg: [4]\n"
         "  sensors.board.gyro.axes.y.scale_V_per_dps: {normal: [0.002, 0.0001]}\n"
         "include: [recording, truth]\n"
         "split: {train: 0.5, val: 0.25, test: 0.25}\n";
}

struct SmallDataset {
  TempDir dir{"dataset"};
  std::filesystem::path spec, one, two;  // the spec; its dataset with 1 and with 2 threads
  CommandResult run_one, run_two;
};

// Writes `spec_text` into the dataset's folder and makes its dataset twice: with one thread
// in both formats, and with two threads in HDF5.
inline void make_datasets(SmallDataset& s, const std::string& spec_text) {
  s.spec = s.dir.path() / "spec.yaml";
  write_text(s.spec, spec_text);
  s.one = s.dir.path() / "one";
  s.two = s.dir.path() / "two";
  s.run_one = run_gyrorig("dataset " + s.spec.string() + " --out " + s.one.string() +
                          " --threads 1 --format both");
  s.run_two =
      run_gyrorig("dataset " + s.spec.string() + " --out " + s.two.string() + " --threads 2");
}

// Made on first use and removed at exit (a function-local static, destroyed with the others).
inline const SmallDataset& small_dataset() {
  static SmallDataset d;  // never copied: a copy of its TempDir would remove the folder
  static const bool made = (make_datasets(d, dataset_spec_text(3)), true);
  (void)made;
  return d;
}

}  // namespace gyrorig::testing
