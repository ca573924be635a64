#pragma once
// /index: one compound row per trial (id, split, status, each drawn parameter, the key
// labels), the table pandas reads as a DataFrame: pd.DataFrame(f["index"][()]).
#include <H5Cpp.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gyrorig/dataset/spec.hpp"
#include "gyrorig/dataset/trial_record.hpp"

namespace gyrorig::dataset {

struct IndexRow {
  std::int64_t id = 0;
  std::string split, status;
  std::vector<std::string> drawn;  // per spec param, as text
  std::vector<double> key_labels;  // key_label_names()
};

IndexRow index_row(const TrialRecord& r);

// Writes /index into `root`; a numeric parameter is a float64 column, a list of text a
// fixed-length text column.
void write_index(const H5::Group& root, const DatasetSpec& spec, const std::vector<IndexRow>& rows);

// Whether every value a param can take is a number (its index column is float64).
bool numeric_param(const sweep::SweptKey& key);

}  // namespace gyrorig::dataset
