#include "gyrorig/sweep/case_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/sweep/case_record.hpp"

namespace gyrorig::sweep {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

std::string journal_header_line(const JournalHeader& h) {
  return json({{"format", kCaseJournalFormat},
               {"sweep_sha256", h.sweep_sha256},
               {"sweep_file", h.sweep_file},
               {"cases", h.cases},
               {"shard", h.shard}})
      .dump();
}

namespace {

JournalHeader parse_header(const std::string& line, const std::string& where) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error&) {
    throw InputError(where + ": not a gyrorig sweep case file");
  }
  if (!j.is_object() || j.value("format", "") != kCaseJournalFormat)
    throw InputError(where + ": not a gyrorig sweep case file (format " + kCaseJournalFormat + ")");
  JournalHeader h;
  try {
    h.sweep_sha256 = j.at("sweep_sha256").get<std::string>();
    h.sweep_file = j.at("sweep_file").get<std::string>();
    h.cases = j.at("cases").get<std::size_t>();
    h.shard = j.at("shard").get<std::string>();
  } catch (const json::exception&) {
    throw InputError(where + ": malformed header");
  }
  return h;
}

// The bytes up to and including the last newline: what was written whole.
std::string whole_lines(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text.resize(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
  return text;
}

}  // namespace

std::optional<JournalContents> read_case_journal(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::istringstream in(whole_lines(path));
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string() + ": empty (no header)");
  JournalContents out;
  out.header = parse_header(line, path.string() + ":1");
  std::set<std::size_t> seen;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::string where = path.string() + ":" + std::to_string(number);
    CaseResult r = parse_case_record(line, where);
    if (r.id.index >= out.header.cases)
      throw InputError(where + ": case " + std::to_string(r.id.index) + " is not in the sweep");
    if (!seen.insert(r.id.index).second)
      throw InputError(where + ": case " + std::to_string(r.id.index) + " written twice");
    out.cases.push_back(std::move(r));
  }
  return out;
}

CaseJournal::CaseJournal(fs::path path, const JournalHeader& header, bool append)
    : path_(std::move(path)) {
  if (append) {
    const std::string kept = whole_lines(path_);
    std::error_code ec;
    fs::resize_file(path_, kept.size(), ec);
    if (ec) throw std::runtime_error("cannot continue " + path_.string() + ": " + ec.message());
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd_ < 0)
    throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(errno));
  if (!append) io::write_all(fd_, journal_header_line(header) + "\n", path_);
}

CaseJournal::~CaseJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void CaseJournal::append(const CaseResult& result) {
  const std::string line = case_record(result) + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  io::write_all(fd_, line, path_);
}

}  // namespace gyrorig::sweep
