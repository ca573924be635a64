#pragma once
// A self-contained HTML report: tables and PNG figures embedded as data: URLs, one inline
// style sheet, no script and no network, so it reads offline and can be mailed as one file.
// The sweep, the validation suites and the datasets each build a Report and write it here.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gyrorig::io {

struct ReportTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
  std::vector<std::size_t> highlight_rows;     // e.g. the best design point
  std::vector<std::size_t> numeric_columns;    // right-aligned
};

struct ReportImage {
  std::string caption;
  std::string png;   // the PNG file's bytes
  int width_px = 0;  // 0: as drawn; otherwise the width shown
};

struct ReportSection {
  std::string title;
  std::vector<std::string> paragraphs;  // plain text (escaped)
  std::vector<ReportTable> tables;
  std::vector<ReportImage> images;
};

struct Report {
  std::string title;
  // A short list of facts under the title: the command, the seed, the gyrorig version.
  std::vector<std::pair<std::string, std::string>> facts;
  std::vector<ReportSection> sections;
};

// The page. Deterministic (no time stamp). Throws std::invalid_argument for a row whose
// length differs from its header, an index out of range or an image that is not a PNG.
std::string report_html(const Report& report);

// &, <, >, " and ' as entities.
std::string html_escape(std::string_view text);

// RFC 4648 base64 with padding.
std::string base64(std::string_view bytes);

}  // namespace gyrorig::io
