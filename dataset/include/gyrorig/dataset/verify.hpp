#pragma once
// `gyrorig dataset verify DIR`: every file manifest.json lists, its size and sha256
// recomputed, so a single changed byte anywhere is found and named; and every file (or empty
// folder) in DIR that it does not list, so nothing added passes either.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace gyrorig::dataset {

struct VerifyReport {
  std::size_t files = 0, bytes = 0;  // checked
  // "dataset.h5: sha256 ... differs from manifest.json's ...", "x.csv: not listed by ...",
  // the listed ones in manifest order, then the unlisted ones sorted.
  std::vector<std::string> problems;
  // What a run in progress or a killed one keeps in DIR (its journal, its staging folder):
  // not the dataset's, named but no problem (the published dataset is whole beside them).
  std::vector<std::string> notes;
  bool ok() const { return problems.empty(); }
};

// Throws core::InputError when DIR has no manifest.json (or an unreadable one) or its last
// publish was interrupted.
VerifyReport verify_folder(const std::filesystem::path& dir);

}  // namespace gyrorig::dataset
