// The JUnit XML (validate/src/junit.cpp): well formed (parsed by Python's XML parser, as a CI
// reader would), one testcase per case and criterion, failures naming the criterion with the
// measured value, known failures skipped, and hostile text escaped.
#include "gyrorig/validate/junit.hpp"

#include <gtest/gtest.h>

#include "support/junit_parse.hpp"

namespace gyrorig::validate {
namespace {

CriterionResult result(const std::string& label, bool pass, const std::string& measured) {
  CriterionResult r;
  r.label = label;
  r.pass = pass;
  r.measured = measured;
  r.limit = "|x| <= 0.5";
  r.detail = "per seed: 1 2 <&>\"'\x01";
  return r;
}

SuiteOutcome outcome() {
  SuiteOutcome o;
  o.name = "s<&>";
  CaseOutcome a;
  a.name = "good";
  a.criteria = {result("least_squares.scale_err_pct abs_max", true, "0.1")};
  CaseOutcome b;
  b.name = "bad";
  b.criteria = {result("zero_bias_err_mV abs_max", false, "0.7"), result("verdict", true, "1/1")};
  CaseOutcome k;
  k.name = "known";
  k.known_failure = true;
  k.criteria = {result("least_squares.covers rate_min", false, "0.2")};
  o.cases = {a, b, k};
  return o;
}

std::string parsed(const std::string& xml) {
  testing::TempDir dir("junit");
  testing::write_text(dir.path() / "j.xml", xml);
  return testing::junit_summary(dir.path() / "j.xml");
}

TEST(Junit, ParsesAndNamesTheFailingCriterion) {
  EXPECT_EQ(parsed(junit_xml(outcome())),
            "4 1 1\n"
            "s<&>.good|least_squares.scale_err_pct abs_max||\n"
            "s<&>.bad|zero_bias_err_mV abs_max|measured 0.7, limit |x| <= 0.5|\n"
            "s<&>.bad|verdict||\n"
            "s<&>.known|least_squares.covers rate_min||skipped\n");
}

TEST(Junit, EscapesMarkupAndDropsControlCharacters) {
  EXPECT_EQ(xml_escape("a<b>&\"'\x01\tc"), "a&lt;b&gt;&amp;&quot;&#39;?\tc");
}

}  // namespace
}  // namespace gyrorig::validate
