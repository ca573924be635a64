#pragma once
// One trial of a dataset, as its writers take it: the drawn parameters, the recording and the
// truth trace as named columns with units (seconds and int64 nanoseconds side by side), and
// the labels (every as-built number of truth.json, the drawn values, the calibration found,
// the gyros' noise in gyrorig's and in Kalibr's units). Pure data: the HDF5 and CSV writers
// walk it the same way, so the two formats hold the same content.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gyrorig::dataset {

struct Column {
  std::string name;  // recording: t_s, <channel>_V; truth: t_s, theta_deg, ...
  std::string unit;
  std::vector<double> values;
};

struct Label {
  std::string path;  // '/'-separated below labels/, e.g. as_built/sensors/idg300_gyro_y/...
  std::string unit;
  std::vector<double> values;  // one for a scalar
  bool scalar = true;
};

struct TrialRecord {
  std::size_t id = 0;
  std::string split;               // train, val or test
  std::string status = "ok";       // ok, or failed (the drawn scene was refused)
  std::string reason;              // why, when failed
  std::vector<std::string> drawn;  // per spec param, as the --set text
  std::vector<Column> recording;   // t_s first
  std::vector<std::int64_t> recording_t_ns;
  std::vector<Column> truth;  // t_s first
  std::vector<std::int64_t> truth_t_ns;
  std::vector<Label> labels;
  std::string truth_json;  // truth.json's text, as `gyrorig simulate` writes it
  // Key labels for the index (NaN when the trial failed): see index_columns().
  std::vector<double> key_labels;
};

// The unit of a gyrorig key from its name's suffix (mass_kg -> kg, scale_V_per_dps ->
// V/(deg/s)); "1" for a dimensionless or unsuffixed name.
std::string unit_of_key(const std::string& name);

// Seconds as int64 nanoseconds (rounded), as IMU dataset tools take them. Throws
// std::runtime_error if they are not strictly increasing.
std::vector<std::int64_t> nanoseconds(const std::vector<double>& t_s, const std::string& what);

}  // namespace gyrorig::dataset
