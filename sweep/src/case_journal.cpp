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
#include "gyrorig/io/crc32.hpp"
#include "gyrorig/sweep/case_record.hpp"

namespace gyrorig::sweep {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

namespace {

// {"crc32":"xxxxxxxx", — what a sealed line begins with, before the rest of the object.
constexpr std::string_view kSealOpen = "{\"crc32\":\"";
constexpr std::size_t kSealBytes = kSealOpen.size() + 8 + 2;

}  // namespace

std::string sealed_line(std::string_view json_object) {
  std::string line(kSealOpen);
  line += io::crc32_hex(json_object);
  line += "\",";
  line += json_object.substr(1);
  return line;
}

std::optional<std::string> unsealed(std::string_view line) {
  if (line.size() <= kSealBytes || line.substr(0, kSealOpen.size()) != kSealOpen ||
      line.substr(kSealBytes - 2, 2) != "\",")
    return std::nullopt;
  std::string object(1, '{');
  object.append(line.data() + kSealBytes, line.size() - kSealBytes);
  if (io::crc32_hex(object) != line.substr(kSealOpen.size(), 8)) return std::nullopt;
  return object;
}

std::string journal_header_line(const JournalHeader& h) {
  return sealed_line(json({{"format", kCaseJournalFormat},
                           {"sweep_sha256", h.sweep_sha256},
                           {"sweep_file", h.sweep_file},
                           {"cases", h.cases},
                           {"shard", h.shard}})
                         .dump());
}

std::string journal_line(const CaseResult& result) { return sealed_line(case_record(result)); }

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
  if (!unsealed(line))
    throw InputError(where + ": the header differs from its CRC-32 (it was changed)");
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

// One record line: its case, or nullopt (kResume) with the reason added to `dropped`.
std::optional<CaseResult> record_of(const std::string& line, const std::string& where,
                                    JournalRead mode, std::vector<std::string>& dropped) {
  const auto object = unsealed(line);
  try {
    if (!object) throw InputError(where + ": the line differs from its CRC-32 (it was changed)");
    return parse_case_record(*object, where);
  } catch (const InputError& e) {
    if (mode == JournalRead::kPublished) throw;
    dropped.push_back(e.what());
    return std::nullopt;
  }
}

}  // namespace

JournalContents parse_case_journal(const std::string& text, const std::string& name,
                                   JournalRead mode) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(name + ": empty (no header)");
  JournalContents out;
  out.header = parse_header(line, name + ":1");
  std::set<std::size_t> seen;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::string where = name + ":" + std::to_string(number);
    auto r = record_of(line, where, mode, out.dropped);
    if (!r) continue;
    if (r->id.index >= out.header.cases)
      throw InputError(where + ": case " + std::to_string(r->id.index) + " is not in the sweep");
    if (!seen.insert(r->id.index).second)
      throw InputError(where + ": case " + std::to_string(r->id.index) + " written twice");
    out.cases.push_back(std::move(*r));
  }
  return out;
}

std::optional<JournalContents> read_case_journal(const fs::path& path, JournalRead mode) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  return parse_case_journal(whole_lines(path), path.string(), mode);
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
  const std::string line = journal_line(result) + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  io::write_all(fd_, line, path_);
}

}  // namespace gyrorig::sweep
