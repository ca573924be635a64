#include "gyrorig/validate/junit.hpp"

#include <fmt/core.h>

#include "gyrorig/io/html_report.hpp"

namespace gyrorig::validate {

std::string xml_escape(std::string_view text) {
  // XML's five entities are HTML's; XML 1.0 also has no way to write most control characters.
  std::string clean(text);
  for (char& ch : clean) {
    if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') ch = '?';
  }
  return io::html_escape(clean);
}

namespace {

std::string testcase(const std::string& suite, const CaseOutcome& c, const CriterionResult& r,
                     double time_s) {
  const std::string message = "measured " + r.measured + ", limit " + r.limit;
  std::string x = fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"{:.3f}\">\n",
                              xml_escape(suite + "." + c.name), xml_escape(r.label), time_s);
  if (!r.pass && c.known_failure) {
    x += fmt::format("      <skipped message=\"expected failure: {}\"/>\n", xml_escape(message));
  } else if (!r.pass) {
    x += fmt::format("      <failure type=\"criterion\" message=\"{}\">{}</failure>\n",
                     xml_escape(message), xml_escape(r.detail));
  }
  x += fmt::format("      <system-out>{}; {}</system-out>\n", xml_escape(message),
                   xml_escape(r.detail));
  return x + "    </testcase>\n";
}

}  // namespace

std::string junit_xml(const SuiteOutcome& outcome) {
  std::size_t tests = 0, failures = 0, skipped = 0;
  std::string body;
  for (const auto& c : outcome.cases) {
    // The case's time shared among its criteria, so the suite's total adds up.
    const double each_s =
        c.criteria.empty() ? 0.0 : c.wall_s / static_cast<double>(c.criteria.size());
    for (const auto& r : c.criteria) {
      ++tests;
      failures += !r.pass && !c.known_failure;
      skipped += !r.pass && c.known_failure;
      body += testcase(outcome.name, c, r, each_s);
    }
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += fmt::format(
      "<testsuites name=\"gyrorig validate\" tests=\"{}\" failures=\"{}\" errors=\"0\" "
      "skipped=\"{}\" time=\"{:.3f}\">\n",
      tests, failures, skipped, outcome.wall_s);
  x += fmt::format(
      "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"{}\" "
      "time=\"{:.3f}\">\n",
      xml_escape(outcome.name), tests, failures, skipped, outcome.wall_s);
  return x + body + "  </testsuite>\n</testsuites>\n";
}

}  // namespace gyrorig::validate
