#pragma once
// The C++ objects behind the module's Python classes. A Python object holds its result by
// shared_ptr, and the numpy arrays it hands out point into that result with the Python
// object as their base: no copy, and the memory lives as long as any array does.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common.hpp"
#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/io/input_domains.hpp"
#include "gyrorig/io/mapping_file.hpp"
#include "gyrorig/pipeline/trial.hpp"

namespace gyrorig::python {

// A recording calibrate can read: a trial's, or a user's lab data.
struct RecordingHandle {
  pipeline::LabRecording lab;
  io::InputMapping mapping;  // empty for a trial's recording: everything from its metadata
  std::string describe;      // for __repr__
};

struct CalibrationHandle {
  std::shared_ptr<const calib::CalibrationResult> result;
  nlohmann::json json;  // calibration.json's content (without "figures": none drawn here)
  // The gyros' output unit: "V", or "dps" for a digital gyro's own deg/s (io/output_unit.hpp).
  std::string output_unit = "V";
};

struct TrialHandle {
  std::shared_ptr<const pipeline::TrialResult> trial;
  std::optional<CalibrationHandle> calibration;  // run_trial's
};

// calibrate(**options) and run_trial(**options): the command line's method options under
// their Python names, each checked against the command line's domain. Unknown names and wrong
// types raise InputError naming `function(name)`.
calib::CalibrationOptions calibration_options(const py::kwargs& options,
                                              const std::string& function);

// A number keyword: int or float (not bool), finite, within `domain`; InputError at `key`.
double number_argument(py::handle value, const std::string& key, const io::Domain& domain);
std::optional<double> optional_number(py::handle value, const std::string& key,
                                      const io::Domain& domain);

// A trial's recording as calibrate reads it (what its files would hold).
RecordingHandle trial_recording(const pipeline::TrialResult& trial);

// Calibrates with the GIL released; InputError for a recording it cannot calibrate.
CalibrationHandle calibrate_recording(const RecordingHandle& recording,
                                      const calib::CalibrationOptions& options);
CalibrationHandle calibration_of(const std::shared_ptr<const pipeline::TrialResult>& trial,
                                 const calib::CalibrationOptions& options);

}  // namespace gyrorig::python
