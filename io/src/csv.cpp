#include "gyrorig/io/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/input_limits.hpp"

namespace gyrorig::io {

using core::InputError;
using core::Where;
namespace fs = std::filesystem;

std::string read_text(const fs::path& file, const std::string& what_to_do,
                      std::uintmax_t max_bytes) {
  return core::read_input_file(file, max_bytes, what_to_do);
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '"'))
    s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '"')) {
    s.remove_suffix(1);
  }
  return s;
}

// Runs of spaces and tabs separate the fields; leading and trailing ones separate nothing.
std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (true) {
    k = line.find_first_not_of(" \t\r", k);
    if (k == std::string_view::npos) break;
    const std::size_t end = line.find_first_of(" \t\r", k);
    out.push_back(trim(line.substr(k, end == std::string_view::npos ? line.npos : end - k)));
    if (end == std::string_view::npos) break;
    k = end;
  }
  return out;
}

std::vector<std::string_view> split(std::string_view line, bool whitespace) {
  if (whitespace) return split_whitespace(line);
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// Reads a file line by line with every line bounded (core::kMaxLineBytes): a one-line file of
// 200 MB is refused at its first 64 KiB instead of being read whole.
class LineReader {
 public:
  explicit LineReader(const fs::path& file) : file_(file), in_(file, std::ios::binary) {
    if (const std::string why = core::input_file_problem(file, core::kMaxCsvFileBytes);
        !why.empty()) {
      throw InputError(Where{file.string(), 0, ""}, why);
    }
    if (!in_) throw InputError(Where{file.string(), 0, ""}, "cannot be read; check the path");
  }

  // The next line without its '\n' (and, on line 1, without a UTF-8 byte order mark, which
  // spreadsheet programs put before the header); false at the end of the file.
  bool next(std::string& line) {
    line.clear();
    std::streambuf& buf = *in_.rdbuf();
    int c = 0;
    while ((c = buf.sbumpc()) != std::char_traits<char>::eof() && c != '\n') {
      if (line.size() == core::kMaxLineBytes) {
        throw InputError(Where{file_.string(), static_cast<int>(number_ + 1), ""},
                         "line longer than " + core::format_bytes(core::kMaxLineBytes) +
                             " (docs/formats.md, Limits): is this a CSV file?");
      }
      line.push_back(static_cast<char>(c));
    }
    if (c == std::char_traits<char>::eof() && line.empty()) return false;
    if (++number_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    return true;
  }
  long number() const { return number_; }

 private:
  fs::path file_;
  std::ifstream in_;
  long number_ = 0;
};

}  // namespace

namespace {

// The index of each wanted column in a line of `fields` fields: by position ("#N"), or by the
// header's name; throws on a missing, doubled or ambiguous one, or a name without a header.
std::vector<int> column_indices(const fs::path& file, long line_no,
                                const std::vector<std::string>& header, std::size_t fields,
                                const std::vector<ColumnRequest>& wanted, bool has_header) {
  std::vector<int> index;
  for (const auto& w : wanted) {
    if (const auto pos = column_position(w.name)) {
      if (static_cast<std::size_t>(*pos) > fields) {
        throw InputError(file.string() + ":" + std::to_string(line_no) + ": column " + w.name +
                         " asked for, but the line has " + std::to_string(fields) + " fields; " +
                         w.hint);
      }
      if (std::find(header.begin(), header.end(), w.name) != header.end()) {
        throw InputError(file.string() + ":" + std::to_string(line_no) +
                         ": the header names a "
                         "column " +
                         core::excerpt(w.name) + " too: position or name? rename it");
      }
      index.push_back(*pos - 1);
      continue;
    }
    if (!has_header) {
      throw InputError(file.string() + ": no header line to find column " + core::excerpt(w.name) +
                       " by; give it by position (#1 is the first " +
                       "field), or say the file has a header");
    }
    const auto it = std::find(header.begin(), header.end(), w.name);
    if (it == header.end()) {
      std::string names;
      for (const auto& h : header) names += (names.empty() ? "" : ", ") + h;
      throw InputError(file.string() + ": no column " + core::excerpt(w.name) +
                       " (the header has: " + core::excerpt(names) + "); " + w.hint);
    }
    // Two columns of one name: which one is meant cannot be known (a logger that
    // labels two axes alike would otherwise calibrate the wrong one without a word).
    if (std::find(it + 1, header.end(), w.name) != header.end()) {
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": column " +
                       core::excerpt(w.name) + " appears twice in the header; rename one");
    }
    index.push_back(static_cast<int>(it - header.begin()));
  }
  return index;
}

double parse_field(std::string_view s, const fs::path& file, long line_no,
                   const std::string& column) {
  double v = 0.0;
  // from_chars refuses the '+' that some loggers write before positive numbers.
  const std::string_view digits = s.size() > 1 && s[0] == '+' && s[1] != '-' ? s.substr(1) : s;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (r.ec != std::errc() || r.ptr != digits.data() + digits.size() || !std::isfinite(v)) {
    throw InputError(file.string() + " line " + std::to_string(line_no) + ", column '" + column +
                     "': " + (s.empty() ? std::string("an empty field") : core::excerpt(s)) +
                     " is not a finite number; repair or delete the line");
  }
  return v;
}

// Digits with an optional sign: what an integer column's writer writes.
void check_whole(std::string_view s, const fs::path& file, long line_no,
                 const std::string& column) {
  const std::string_view digits = !s.empty() && (s[0] == '-' || s[0] == '+') ? s.substr(1) : s;
  if (digits.empty() || digits.size() > 15 ||
      digits.find_first_not_of("0123456789") != std::string_view::npos) {
    throw InputError(file.string() + " line " + std::to_string(line_no) + ", column '" + column +
                     "': " + (s.empty() ? std::string("an empty field") : core::excerpt(s)) +
                     " is not a whole number of at most 15 digits (the column holds integers); "
                     "repair or delete the line");
  }
}

}  // namespace

std::optional<int> column_position(const std::string& request) {
  if (request.size() < 2 || request.size() > 5 || request[0] != '#') return std::nullopt;
  int n = 0;
  const auto r = std::from_chars(request.data() + 1, request.data() + request.size(), n);
  if (r.ec != std::errc() || r.ptr != request.data() + request.size() || n < 1) {
    return std::nullopt;
  }
  return n;
}

CsvColumns read_csv(const fs::path& file, const std::vector<ColumnRequest>& wanted,
                    const CsvLayout& layout) {
  CsvColumns csv;
  csv.file = file;
  LineReader reader(file);
  std::vector<int> index;
  std::vector<std::vector<double>> cols(wanted.size());
  bool have_header = false;
  std::size_t fields = 0;
  std::string line;
  while (reader.next(line)) {
    const long line_no = reader.number();
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto f = split(line, layout.whitespace);
    if (!have_header) {
      // Without a header the first line of data sets the number of fields.
      have_header = true;
      fields = f.size();
      if (layout.header) {
        for (auto h : f) csv.header.emplace_back(h);
      }
      index = column_indices(file, line_no, csv.header, fields, wanted, layout.header);
      if (layout.header) continue;
    }
    if (f.size() != fields) {
      throw InputError(file.string() + " line " + std::to_string(line_no) + ": " +
                       std::to_string(f.size()) + " fields where " +
                       (layout.header ? "the header has " : "the first line has ") +
                       std::to_string(fields) + "; repair or delete the line");
    }
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      const std::string_view field = f[static_cast<std::size_t>(index[k])];
      if (wanted[k].whole) check_whole(field, file, line_no, wanted[k].name);
      cols[k].push_back(parse_field(field, file, line_no, wanted[k].name));
    }
    csv.line.push_back(line_no);
  }
  if (!have_header) {
    throw InputError(file.string() +
                     (layout.header ? ": empty file (no header line)" : ": empty file (no data)"));
  }
  for (auto& c : cols) {
    csv.columns.push_back(
        Eigen::Map<Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size())));
  }
  return csv;
}

}  // namespace gyrorig::io
