#pragma once
// `--format csv`: the same content as dataset.h5 in folders of CSV. DIR/csv/index.csv (the
// /index table), DIR/csv/trials/<id>/{recording.csv, truth.csv, labels.csv, truth.json} and
// DIR/csv/manifest.csv (path, bytes, sha256 of every other file). Units: a column's unit is in
// its name (t_s, t_ns, pot_V) and labels.csv has a unit column.
#include <filesystem>
#include <string>
#include <vector>

#include "gyrorig/dataset/spec.hpp"
#include "gyrorig/dataset/trial_record.hpp"

namespace gyrorig::dataset {

class CsvWriter {
 public:
  CsvWriter(std::filesystem::path dir, const DatasetSpec& spec);
  void add(const TrialRecord& record);  // in id order
  void finish();                        // index.csv, then manifest.csv

 private:
  void write(const std::string& relative, const std::string& text);
  // frames.csv, camera.json and frame_NNNNN.png under `base`.
  void add_frames(const std::string& base, const FrameSet& frames);
  std::filesystem::path dir_;
  const DatasetSpec& spec_;
  std::string index_;
  std::vector<std::string> files_;  // relative paths written, in order
};

// Columns as CSV text: a header, then one row per sample (int64 columns as integers).
std::string columns_csv(const std::vector<Column>& columns);

}  // namespace gyrorig::dataset
