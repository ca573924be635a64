#pragma once
// From a recording to calib's input: which columns are the time, the potentiometer and the
// gyros, their units, the ADC, the datasheet values, the rest periods, the release and the
// potentiometer's calibration. One mapping for a lab's files (load_calibration_inputs) and
// for a trial in memory (calibration_inputs on a LabRecording built from it), so both give
// the same numbers. Every bad input throws core::InputError naming the file, the line or
// column, and what to do.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/io/calibration_json.hpp"
#include "gyrorig/io/mapping_file.hpp"
#include "gyrorig/io/recording_files.hpp"

namespace gyrorig::pipeline {

// What a lab's logger has, as calibrate reads it.
struct LabRecording {
  std::string csv_where = "recording.csv";  // the recording's name in messages
  std::string csv_name = "recording.csv";   // its file name in calibration.json
  std::vector<std::string> header;
  std::map<std::string, Eigen::VectorXd> columns;  // by header name; files: the ones asked for
  std::vector<long> line;                          // file line of each row (1-based)
  std::optional<io::RecordingMeta> meta;           // recording.json
  std::optional<std::string> meta_name;
  std::optional<calib::PotStaticTable> pot_static;  // pot_static.csv
  std::optional<std::string> pot_static_name;
  std::string pot_static_where = "pot_static.csv";  // where it was looked for, in messages
  // accel_six_position.csv, when the accelerometer is the static reference.
  std::optional<calib::SixPositionTable> six_position;
  std::string six_position_where = "accel_six_position.csv";
};

// recording.json's encoder channel: where its counts and its decoder's flag are, and what
// the counts mean.
struct EncoderPlan {
  std::string column;                            // encoder_counts: whole numbers
  std::string overspeed_column;                  // encoder_overspeed: 0 or 1 ("": none)
  std::string key;                               // "recording.json channels[i]", for messages
  int counts_per_rev = 0;                        // x4
  std::optional<double> max_count_frequency_Hz;  // line cycles per second; none: no limit
  std::optional<double> eccentricity_arcsec;     // stated; none: not stated
};

// Which columns to read, from the mapping and recording.json.
struct ColumnPlan {
  std::string time_column;  // "" for a file without one
  std::string pot_column;
  std::vector<io::GyroColumn> gyros;
  std::optional<EncoderPlan> encoder;  // recording.json lists an encoder channel
};
ColumnPlan plan_columns(const io::InputMapping& m, const io::RecordingMeta& meta,
                        const std::optional<std::string>& meta_name);

// What was read, and calib's input made of it.
struct LoadedInputs {
  calib::CalibrationInput input;
  io::CalibrationSources sources;  // for calibration.json's "inputs"
  std::string recording_where;     // the recording's path, for messages
  // The files load_calibration_inputs read (recording, metadata, pot table); empty in memory.
  std::vector<std::filesystem::path> files_read;
};

// The whole mapping on a recording in memory. `lab.pot_static` is used unless the mapping
// gives the pot's slope and offset.
LoadedInputs calibration_inputs(const LabRecording& lab, const io::InputMapping& m);

// Reads DIR's files (or the mapped ones) and maps them; throws before anything is calibrated.
LoadedInputs load_calibration_inputs(const std::filesystem::path& dir, const io::InputMapping& m);

}  // namespace gyrorig::pipeline
