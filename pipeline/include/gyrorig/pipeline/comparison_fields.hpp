#pragma once
// The comparison record's one field list (trial.hpp's ChannelComparison and MethodComparison):
// every writer of it walks these lists (a sweep's cases.jsonl, Python's Trial.comparison,
// a dataset's calibration/ labels), so each field has one name, with its unit in it,
// everywhere. results.csv is not the record: its columns are the sweep's metrics (the scale,
// its error and interval width in % of the truth, coverage; docs/sweeps.md).
#include <array>

#include "gyrorig/pipeline/trial.hpp"

namespace gyrorig::pipeline {

template <class Record>
struct NumberField {
  const char* name;  // in every file
  const char* unit;  // as the dataset's labels write it
  double Record::*member;
};

// In the order the dataset's labels have always been written (its bytes rest on it).
inline constexpr std::array<NumberField<ChannelComparison>, 4> kChannelNumbers{{
    {"truth_scale_V_per_dps", "V/(deg/s)", &ChannelComparison::truth_scale_V_per_dps},
    {"truth_zero_bias_V", "V", &ChannelComparison::truth_zero_bias_V},
    {"zero_bias_V", "V", &ChannelComparison::zero_bias_V},
    {"zero_bias_error_V", "V", &ChannelComparison::zero_bias_error_V},
}};
inline constexpr std::array<NumberField<MethodComparison>, 5> kMethodNumbers{{
    {"scale_V_per_dps", "V/(deg/s)", &MethodComparison::scale_V_per_dps},
    {"error_V_per_dps", "V/(deg/s)", &MethodComparison::error_V_per_dps},
    {"relative_error_pct", "%", &MethodComparison::relative_error_pct},
    {"ci95_lo_V_per_dps", "V/(deg/s)", &MethodComparison::ci95_lo_V_per_dps},
    {"ci95_hi_V_per_dps", "V/(deg/s)", &MethodComparison::ci95_hi_V_per_dps},
}};

// The fields beside the numbers: a method's name and whether its interval holds the truth
// (a 0/1 label in the dataset); a channel's name, verdict and polarity (core/outcomes.hpp's
// words), its methods against the pot and, when the recording has an encoder, against the
// encoder (left out when there are none, so a pot-only trial's files are as they were).
inline constexpr const char* kMethodField = "method";
inline constexpr const char* kCoversField = "covers";
inline constexpr const char* kChannelField = "channel";
inline constexpr const char* kVerdictField = "verdict";
inline constexpr const char* kPolarityField = "polarity";
inline constexpr const char* kMethodsField = "methods";
inline constexpr const char* kEncoderMethodsField = "encoder_methods";
// The least-squares Kc over every reference at once, when the recording has more than one.
inline constexpr const char* kAllReferencesMethodsField = "all_references_methods";

}  // namespace gyrorig::pipeline
