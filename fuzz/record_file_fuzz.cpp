// A dataset's record file (dataset/record_file.hpp): the journal a killed run resumes from and
// the trials a shard publishes, which may come from another machine. The file is scanned as
// a journal (a bad frame ends it) and as a published file (a bad frame is an error), and
// every record a scan indexes is read back (CRC, then the record's own lengths).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "gyrorig/dataset/record_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gyrorig;
  const auto file = fuzz::write_input("trials.records", fuzz::as_text(data, size));
  for (const auto mode : {dataset::ScanMode::kJournal, dataset::ScanMode::kPublished}) {
    fuzz::run_one([&] {
      const auto index = dataset::scan_record_file(file, mode);
      for (const auto& [id, at] : index->records) dataset::read_record(*index, id);
    });
  }
  return 0;
}
