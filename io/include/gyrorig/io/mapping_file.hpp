#pragma once
// The mapping file (JSON, docs/calibrate.md): how to read a real logger's files, which columns,
// units, ADC, gyros, rest periods and datasheet values; and the same as options.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/calib/calibrate.hpp"

namespace gyrorig::io {

// One gyro axis to calibrate: its name (calibration.json gyros.<name>), its column, and the
// datasheet values to judge it by (unset: taken from recording.json or the defaults below).
struct GyroColumn {
  std::string name;
  std::string column;
  std::optional<std::string> part;
  std::optional<double> nominal_scale_V_per_dps, scale_tolerance_pct, nominal_zero_rate_V,
      full_scale_dps;
};

// A real rate table's logs (docs/campaigns.md): one file per commanded rate, or per move of
// whole turns (with files at rate 0 for the rests), all in the mapping's one layout.
struct RateTableLogFile {
  std::filesystem::path file;
  std::optional<double> rate_dps;  // the commanded table rate
  std::optional<int> turns;        // or: whole turns, with the move's sign
  std::string key;                 // "MAP line N: rate_table.files[i]", for messages
};

struct RateTableLogs {
  // Dropped at each end of a rate file: what is left is the step's stable window.
  double settle_s = 0.0;
  std::vector<RateTableLogFile> files;
};

// At most this many files in one mapping: each is opened and held at once.
inline constexpr std::size_t kMaxRateTableLogFiles = 10000;

// Where the inputs are and how to read them. Every field is optional: what is unset comes
// from recording.json, then from the defaults of docs/formats.md. Options given on the
// command line override the mapping file (merge_mappings).
struct InputMapping {
  std::optional<std::filesystem::path> recording_csv;   // default DIR/recording.csv
  std::optional<std::filesystem::path> recording_json;  // default DIR/recording.json if present
  bool no_recording_json = false;                       // ignore DIR/recording.json
  std::optional<std::filesystem::path> pot_static_csv;  // default DIR/pot_static.csv
  std::optional<std::string> time_column;               // default "t_s"
  std::optional<std::string> time_unit;                 // "s" (default), "ms", "us", "ticks"
  std::optional<double> tick_s;                         // with time_unit "ticks": one tick
  std::optional<std::string> delimiter;                 // "comma" (default) or "whitespace"
  std::optional<bool> header;                           // default true; false: columns "#N"
  std::optional<double> sample_rate_Hz;                 // with time_column "": t = row / rate
  std::optional<std::string> pot_column;                // default "pot_V"
  // With units "dps" (a digital gyro beside an analog pot): the pot's own units, V or counts.
  std::optional<std::string> pot_units;
  std::vector<GyroColumn> gyros;     // default: recording.json's calibrate: true
  std::optional<std::string> units;  // "V" (default), "counts", or "dps" (a digital gyro)
  std::optional<int> adc_bits;       // counts -> V = counts * vref / 2^bits
  std::optional<double> adc_vref_V;
  std::optional<std::vector<calib::TimeWindow>> rest_periods;
  std::optional<double> release_t_s;
  std::optional<double> pot_slope_V_per_deg, pot_offset_V;  // instead of pot_static.csv
  // Datasheet defaults for gyros that have none.
  std::optional<std::string> part;
  std::optional<double> nominal_scale_V_per_dps, scale_tolerance_pct, nominal_zero_rate_V;
  // A digital gyro's output step in deg/s (its datasheet's sensitivity, e.g. 8.75 mdps per
  // digit); only with units "dps". Unset: the quantisation is unknown, and the budget says so.
  std::optional<double> gyro_lsb_dps;
  std::optional<RateTableLogs> rate_table;  // the files are a rate table's, not a pendulum's
};

// What "units" and "time.unit" (--units, --time-unit) may be.
// "dps": a digital gyro's own output in deg/s (its scale factor is then dimensionless).
inline const std::vector<std::string> kValueUnits{"V", "counts", "dps"};
// What "pot.units" (--pot-units) may be: the pot is read through the logger's ADC.
inline const std::vector<std::string> kPotUnits{"V", "counts"};
inline const std::vector<std::string> kTimeUnits{"s", "ms", "us", "ticks"};
inline const std::vector<std::string> kDelimiters{"comma", "whitespace"};

// Reads a mapping file (JSON, layout in docs/calibrate.md). Relative paths in it are taken
// relative to the mapping file's folder. Unknown keys are errors (a typo must not be ignored),
// and every number must lie in its domain (io/input_domains.hpp), as its option must.
InputMapping read_mapping_file(const std::filesystem::path& file);

// `over`'s set fields replace `base`'s (gyros and rest periods as whole lists).
InputMapping merge_mappings(const InputMapping& base, const InputMapping& over);

// "START:END" in seconds, e.g. "0:4.9".
calib::TimeWindow parse_time_window(const std::string& text);

}  // namespace gyrorig::io
