#pragma once
// The parts of a trial record made from a pipeline::TrialResult (trials.cpp's make_record).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gyrorig/dataset/spec.hpp"
#include "gyrorig/dataset/trial_record.hpp"
#include "gyrorig/pipeline/trial.hpp"

namespace gyrorig::dataset::detail {

// recording.csv's columns: t_s, t_ns, then <channel>_V, the same doubles the CSV holds.
std::vector<Column> recording_columns(const sensors::SuiteRecording& r);
// truth.csv's columns (io::truth_csv's names and conversions), at full double precision.
std::vector<Column> truth_columns(const sim::TruthTrace& t);
// truth.json as `gyrorig simulate` writes it for this trial at this truth rate (its text:
// dump(2) and a newline).
nlohmann::json truth_json(const pipeline::TrialResult& trial, double truth_rate_Hz);
// as_built/ (every number of `truth`, truth_json()), drawn/, calibration/ and noise/.
void add_labels(TrialRecord& r, const DatasetSpec& spec, const pipeline::TrialResult& trial,
                const nlohmann::json& truth);
// key_label_names()'s values.
std::vector<double> key_labels(const DatasetSpec& spec, const pipeline::TrialResult& trial);

}  // namespace gyrorig::dataset::detail
