#include "gyrorig/io/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "gyrorig/core/error.hpp"

namespace gyrorig::io {

using core::InputError;
namespace fs = std::filesystem;

std::string read_text(const fs::path& file, const std::string& what_to_do) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be read; " + what_to_do);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

std::vector<std::string_view> split(std::string_view line) {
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

}  // namespace

CsvColumns read_csv(const fs::path& file, const std::vector<ColumnRequest>& wanted) {
  CsvColumns csv;
  csv.file = file;
  const std::string text = read_text(file, "check the path");
  std::vector<int> index;
  std::vector<std::vector<double>> cols(wanted.size());
  long line_no = 0;
  std::size_t pos = 0;
  bool have_header = false;
  std::size_t fields = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line(text.data() + pos,
                                (nl == std::string::npos ? text.size() : nl) - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++line_no;
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto f = split(line);
    if (!have_header) {
      have_header = true;
      fields = f.size();
      for (auto h : f) csv.header.emplace_back(h);
      for (const auto& w : wanted) {
        const auto it = std::find(csv.header.begin(), csv.header.end(), w.name);
        if (it == csv.header.end()) {
          std::string names;
          for (const auto& h : csv.header) names += (names.empty() ? "" : ", ") + h;
          throw InputError(file.string() + ": no column '" + w.name +
                           "' (the header has: " + names + "); " + w.hint);
        }
        // Two columns of one name: which one is meant cannot be known (a logger that
        // labels two axes alike would otherwise calibrate the wrong one without a word).
        if (std::find(it + 1, csv.header.end(), w.name) != csv.header.end()) {
          throw InputError(file.string() + ":" + std::to_string(line_no) + ": column '" + w.name +
                           "' appears twice in the header; rename one");
        }
        index.push_back(static_cast<int>(it - csv.header.begin()));
      }
      continue;
    }
    if (f.size() != fields) {
      throw InputError(file.string() + " line " + std::to_string(line_no) + ": " +
                       std::to_string(f.size()) + " fields where the header has " +
                       std::to_string(fields) + "; repair or delete the line");
    }
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      const std::string_view s = f[static_cast<std::size_t>(index[k])];
      double v = 0.0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) {
        throw InputError(file.string() + " line " + std::to_string(line_no) + ", column '" +
                         wanted[k].name + "': '" + std::string(s) +
                         "' is not a finite number; repair or delete the line");
      }
      cols[k].push_back(v);
    }
    csv.line.push_back(line_no);
  }
  if (!have_header) throw InputError(file.string() + ": empty file (no header line)");
  for (auto& c : cols) {
    csv.columns.push_back(
        Eigen::Map<Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size())));
  }
  return csv;
}

}  // namespace gyrorig::io
