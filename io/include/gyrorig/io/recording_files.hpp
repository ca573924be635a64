#pragma once
// What a lab's logger has: recording.csv (time and one column per channel, volts),
// recording.json (the logger, the channels and their datasheet values, rest periods and
// release) and pot_static.csv (the potentiometer's static calibration holds). Layouts in
// docs/formats.md. The readers return the structs the pipeline builds in memory, so a
// recording calibrates the same from a file as from a trial.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/scene/scene.hpp"
#include "gyrorig/sensors/accel_static.hpp"
#include "gyrorig/sensors/suite.hpp"

namespace gyrorig::io {

struct ChannelMeta {
  std::string name, column, unit, kind, part;
  std::string axis;  // the chip axis a gyro or accelerometer channel senses (x, y, z)
  bool calibrate = false;
  std::optional<int> pivot_axis_sign;  // +1 or -1, on the channels to calibrate
  calib::GyroDatasheet sheet;
  // kind "encoder": its x4 counts per revolution (required), its line frequency limit (none:
  // no limit) and the column of its decoder's overspeed flag.
  std::optional<int> counts_per_rev;
  std::optional<double> max_count_frequency_Hz;
  std::optional<std::string> overspeed_column;
  std::optional<double> eccentricity_arcsec;  // the module's stated once-per-turn error
};

struct RecordingMeta {
  std::optional<double> sample_rate_Hz, release_t_s, lsb_V, vref_V;
  std::optional<double> input_min_V, input_max_V;  // the ADC's range: a value at its ends clipped
  std::optional<int> bits;
  std::optional<long> samples;  // rows of recording.csv
  std::optional<std::vector<calib::TimeWindow>> rest_periods;
  std::vector<ChannelMeta> channels;
  // The static calibration's reference (absent: the protractor's, the paper's).
  std::optional<std::string> pot_static_reference;
};

// recording.json's content, written by simulate, read by calibrate.
nlohmann::json recording_json(const scene::Scene& scene, const sensors::SuiteRecording& r);
// Its channels, rest periods and logger facts; `where` names it in errors. Throws InputError.
RecordingMeta recording_meta(const nlohmann::json& j, const std::string& where);
RecordingMeta read_recording_json(const std::filesystem::path& file);

// recording.csv: t_s, then <channel>_V per channel; shortest round-trip numbers; with an
// encoder, then the integer columns encoder_counts and encoder_overspeed (0 or 1).
std::string recording_csv(const sensors::SuiteRecording& r);

// pot_static.csv: trial, angle_deg, pot_V, pot_std_V (or pot_counts, pot_std_counts: then
// volts_per_count converts them, and must be > 0).
// With accel (sensors.pot_static.accelerometer), then <channel>_V,<channel>_std_V of the two
// accelerometer axes spanning the swing plane; the reader takes them when present.
std::string pot_static_csv(const std::vector<sensors::PotStaticRow>& rows,
                           const sensors::AccelStatic* accel = nullptr);
calib::PotStaticTable read_pot_static_csv(const std::filesystem::path& file, bool counts,
                                          double volts_per_count);
// The table as the reader would return it from pot_static_csv(rows)'s text.
calib::PotStaticTable pot_static_table(const std::vector<sensors::PotStaticRow>& rows,
                                       const sensors::AccelStatic* accel = nullptr);

}  // namespace gyrorig::io
