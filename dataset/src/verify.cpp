#include "gyrorig/dataset/verify.hpp"

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/manifest.hpp"
#include "gyrorig/io/sha256.hpp"

namespace gyrorig::dataset {

VerifyReport verify_folder(const std::filesystem::path& dir) {
  io::require_complete_folder(dir, "verify");
  const auto manifest = io::read_manifest(dir);
  if (!manifest) {
    throw core::InputError(dir.string() + ": no manifest.json (not a folder gyrorig published)");
  }
  VerifyReport report;
  for (const auto& run : manifest->runs) {
    for (const auto& f : run.files) {
      const std::filesystem::path p = dir / f.path;
      ++report.files;
      std::error_code ec;
      const auto size = std::filesystem::file_size(p, ec);
      if (ec) {
        report.problems.push_back(f.path + ": missing (listed by " + run.command + ")");
        continue;
      }
      report.bytes += size;
      if (size != f.bytes) {
        report.problems.push_back(f.path + ": " + std::to_string(size) +
                                  " bytes, manifest.json says " + std::to_string(f.bytes));
        continue;
      }
      // Sizes can agree after a flipped byte: the hash decides.
      const std::string h = io::sha256_file(p);
      if (h != f.sha256) {
        report.problems.push_back(f.path + ": sha256 " + h + " differs from manifest.json's " +
                                  f.sha256);
      }
    }
  }
  return report;
}

}  // namespace gyrorig::dataset
