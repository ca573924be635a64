#pragma once
// The cases of a sweep as they finish, one case record per line after a header naming the
// sweep: the resume journal of an interrupted run, a shard's cases.jsonl for
// `gyrorig sweep merge`, the cases rank 0 gathered from MPI ranks. A line is written whole
// with one write(2) and the journal ends at its last newline: a run killed while writing
// leaves at most a partial last line, which the reader ignores.
#include <cstddef>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/sweep/engine.hpp"

namespace gyrorig::sweep {

inline constexpr const char* kCaseJournalFormat = "gyrorig-sweep-cases/1";

struct JournalHeader {
  std::string sweep_sha256;  // sweep_identity()
  std::string sweep_file;    // the sweep file's absolute path, for merge
  std::size_t cases = 0;     // the sweep's case count
  std::string shard;         // "K/N", or "" for the whole sweep
};

struct JournalContents {
  JournalHeader header;
  std::vector<CaseResult> cases;  // in the order written; no case twice
};

// The header line (no newline), as the journal and cases.jsonl begin.
std::string journal_header_line(const JournalHeader& header);

// nullopt when `path` does not exist. core::InputError (naming the file and line) for another
// format, a malformed line before the last, a case index out of range or written twice.
std::optional<JournalContents> read_case_journal(const std::filesystem::path& path);

class CaseJournal {
 public:
  // Starts a new journal (truncating) with `header`, or with append, continues one whose
  // header the caller has checked; a partial last line is cut off first.
  CaseJournal(std::filesystem::path path, const JournalHeader& header, bool append);
  ~CaseJournal();
  CaseJournal(const CaseJournal&) = delete;
  CaseJournal& operator=(const CaseJournal&) = delete;

  // Thread-safe; throws std::runtime_error if the line cannot be written whole.
  void append(const CaseResult& result);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace gyrorig::sweep
