#pragma once
// DIR/dataset.h5 (layout in docs/datasets.md): the root's attributes (format, gyrorig version,
// the spec's text, seed, name), /trials/<id> per trial (recording/, truth/, labels/, each
// dataset with its unit), and /index, one compound row per trial that h5py hands pandas as a
// DataFrame. One writer, trials added in id order: the file does not depend on which thread
// computed a trial, and with time tracking off the same spec gives the same bytes.
#include <filesystem>
#include <memory>

#include "gyrorig/dataset/spec.hpp"
#include "gyrorig/dataset/trial_record.hpp"

namespace gyrorig::dataset {

// 2: the labels one table per trial, vectors one row per element, frames (was 1: a dataset
// per label, under labels/ groups).
inline constexpr const char* kDatasetFormat = "gyrorig-dataset/2";
inline constexpr const char* kDatasetH5 = "dataset.h5";

struct Hdf5Options {
  bool compress = true;  // shuffle + deflate on the recording and truth columns
};

class Hdf5Writer {
 public:
  Hdf5Writer(const std::filesystem::path& file, const DatasetSpec& spec,
             const Hdf5Options& options = {});
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  void add(const TrialRecord& record);  // in id order
  void finish();                        // writes /index and closes the file

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether an HDF5 file is still open in this process: one whose close failed (a full disk)
// stays in HDF5's tables, and HDF5 1.10's exit handler crashes on it (SIGSEGV in
// H5F__close_cb). The command then ends without running exit handlers (app/main.cpp).
bool hdf5_file_left_open();

// The name of trial `id`'s group under /trials: six digits at least, so names sort by id.
std::string trial_group_name(std::size_t id);

}  // namespace gyrorig::dataset
