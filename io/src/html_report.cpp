#include "gyrorig/io/html_report.hpp"

#include <algorithm>
#include <stdexcept>

namespace gyrorig::io {

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (const std::size_t left = bytes.size() - i; left > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (left == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += left == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

// Readable on screen and in print; the header colour is the figures' blue.
const char* const kStyle =
    R"(body{font-family:sans-serif;margin:2em auto;padding:0 1.5em;max-width:75em;color:#222}
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;margin-top:2em}
dl.facts{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}
dl.facts dt{font-weight:bold}dl.facts dd{margin:0;font-family:monospace}
table{border-collapse:collapse;margin:1em 0;font-size:.9em}
caption{text-align:left;font-weight:bold;padding:.3em 0}
th{background:#1f77b4;color:#fff;padding:.3em .6em;text-align:left}
td{border-bottom:1px solid #ddd;padding:.25em .6em}td.num{text-align:right;font-family:monospace}
tr.best td{background:#fff3c4;font-weight:bold}
figure{display:inline-block;margin:1em 1em 1em 0;vertical-align:top}
figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.9em;color:#555}
)";

bool is_png(const std::string& bytes) {
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

void check_table(const ReportTable& t) {
  for (const auto& r : t.rows) {
    if (r.size() != t.header.size()) {
      throw std::invalid_argument("report table '" + t.caption + "': a row has " +
                                  std::to_string(r.size()) + " cells, the header " +
                                  std::to_string(t.header.size()));
    }
  }
  for (const std::size_t k : t.highlight_rows) {
    if (k >= t.rows.size())
      throw std::invalid_argument("report table '" + t.caption + "': highlighted row " +
                                  std::to_string(k) + " does not exist");
  }
}

// A column's name escaped, with a break opportunity after each '.' and '_': a dotted key
// (sensors.pot_static.accelerometer.reference) wraps at its parts, so a table of them fits the
// page, while short names (rank, failed) stay whole.
std::string breakable_name(std::string_view name) {
  std::string out;
  for (const char c : name) {
    out += html_escape(std::string_view(&c, 1));
    if (c == '.' || c == '_') out += "<wbr>";
  }
  return out;
}

std::string table_html(const ReportTable& t) {
  check_table(t);
  const auto numeric = [&](std::size_t c) {
    return std::count(t.numeric_columns.begin(), t.numeric_columns.end(), c) > 0;
  };
  std::string out = "<table>\n";
  if (!t.caption.empty()) out += "<caption>" + html_escape(t.caption) + "</caption>\n";
  out += "<tr>";
  for (const auto& h : t.header) out += "<th>" + breakable_name(h) + "</th>";
  out += "</tr>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const bool best = std::count(t.highlight_rows.begin(), t.highlight_rows.end(), r) > 0;
    out += best ? "<tr class=\"best\">" : "<tr>";
    for (std::size_t c = 0; c < t.rows[r].size(); ++c)
      out += (numeric(c) ? "<td class=\"num\">" : "<td>") + html_escape(t.rows[r][c]) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string image_html(const ReportImage& im) {
  if (!is_png(im.png))
    throw std::invalid_argument("report image '" + im.caption + "' is not a PNG file");
  std::string out = "<figure><img alt=\"" + html_escape(im.caption) + "\"";
  if (im.width_px > 0) out += " width=\"" + std::to_string(im.width_px) + "\"";
  out += " src=\"data:image/png;base64," + base64(im.png) + "\">";
  if (!im.caption.empty()) out += "<figcaption>" + html_escape(im.caption) + "</figcaption>";
  return out + "</figure>\n";
}

}  // namespace

std::string report_html(const Report& report) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<title>" + html_escape(report.title) + "</title>\n<style>\n" + kStyle +
         "</style>\n</head>\n<body>\n<h1>" + html_escape(report.title) + "</h1>\n";
  if (!report.facts.empty()) {
    out += "<dl class=\"facts\">\n";
    for (const auto& [k, v] : report.facts)
      out += "<dt>" + html_escape(k) + "</dt><dd>" + html_escape(v) + "</dd>\n";
    out += "</dl>\n";
  }
  for (const auto& s : report.sections) {
    out += "<section>\n<h2>" + html_escape(s.title) + "</h2>\n";
    for (const auto& p : s.paragraphs) out += "<p>" + html_escape(p) + "</p>\n";
    for (const auto& t : s.tables) out += table_html(t);
    for (const auto& im : s.images) out += image_html(im);
    out += "</section>\n";
  }
  return out + "</body>\n</html>\n";
}

}  // namespace gyrorig::io
