// The report writer: escaping, base64 against RFC 4648's vectors, the page's structure, and
// a clear error for a malformed table or an image that is not a PNG.
#include "gyrorig/io/html_report.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace gyrorig::io {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The smallest PNG signature-bearing bytes the writer accepts (it checks the signature only;
// the page test in app_report_page_test.cpp renders real images).
const std::string kPng = std::string("\x89PNG\r\n\x1a\n", 8) + "rest";

TEST(HtmlReport, Base64MatchesRfc4648) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");  // high bytes and a NUL
}

TEST(HtmlReport, EscapesEverythingATextCanCarry) {
  EXPECT_EQ(html_escape("<script>alert('x') & \"y\"</script>"),
            "&lt;script&gt;alert(&#39;x&#39;) &amp; &quot;y&quot;&lt;/script&gt;");
  Report r;
  r.title = "<b>sweep</b>";
  r.sections.push_back({"s", {"a < b"}, {{"<t>", {"<h>"}, {{"<c>"}}, {}, {}}}, {}});
  const std::string html = report_html(r);
  EXPECT_EQ(count(html, "<b>"), 0u);
  EXPECT_EQ(count(html, "<t>") + count(html, "<h>") + count(html, "<c>"), 0u);
  EXPECT_EQ(count(html, "&lt;b&gt;sweep&lt;/b&gt;"), 2u);  // the title and the heading
}

TEST(HtmlReport, WritesTablesFiguresAndFactsWithoutNetwork) {
  Report r;
  r.title = "dead weight";
  r.facts = {{"seed", "5"}, {"gyrorig", "0.1.0"}};
  ReportTable t{"ranked", {"point", "err %"}, {{"0", "0.1"}, {"1", "0.3"}, {"2", "0.2"}}, {0}, {1}};
  r.sections.push_back({"Designs", {"text"}, {t}, {{"fig", kPng, 400}}});
  const std::string html = report_html(r);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(html, "<tr>") + count(html, "<tr class=\"best\">"), 4u);  // header + 3 rows
  EXPECT_EQ(count(html, "<tr class=\"best\">"), 1u);
  EXPECT_EQ(count(html, "<td class=\"num\">"), 3u);
  EXPECT_EQ(count(html, "src=\"data:image/png;base64," + base64(kPng) + "\""), 1u);
  EXPECT_EQ(count(html, "width=\"400\""), 1u);
  EXPECT_EQ(count(html, "<dt>seed</dt><dd>5</dd>"), 1u);
  EXPECT_EQ(count(html, "http"), 0u);  // nothing fetched: readable offline
  EXPECT_EQ(count(html, "<script"), 0u);
  EXPECT_EQ(report_html(r), html);  // deterministic
}

TEST(HtmlReport, RefusesARaggedTableABadHighlightAndANonPngImage) {
  Report r;
  r.sections.push_back({"s", {}, {{"t", {"a", "b"}, {{"1"}}, {}, {}}}, {}});
  EXPECT_THROW(report_html(r), std::invalid_argument);
  r.sections[0].tables[0].rows = {{"1", "2"}};
  r.sections[0].tables[0].highlight_rows = {1};
  EXPECT_THROW(report_html(r), std::invalid_argument);
  r.sections[0].tables[0].highlight_rows = {0};
  EXPECT_NO_THROW(report_html(r));
  r.sections[0].images = {{"not a png", "GIF89a...", 0}};
  EXPECT_THROW(report_html(r), std::invalid_argument);
}

}  // namespace
}  // namespace gyrorig::io
