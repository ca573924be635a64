#pragma once
// A suite's outcome as JUnit XML (the schema Jenkins, GitLab and GitHub's test reporters read):
// one <testsuite> per suite, one <testcase> per case and criterion (classname SUITE.CASE, name
// the criterion), a failing criterion a <failure> with the measured value and the limit in its
// message, a criterion of a known failure that fails a <skipped> ("expected failure"), and the
// per-seed values in <system-out>. Deterministic but for the times.
#include <string>
#include <string_view>

#include "gyrorig/validate/run_suite.hpp"

namespace gyrorig::validate {

std::string junit_xml(const SuiteOutcome& outcome);

// Text for XML content and attributes: &, <, >, " and ' as entities; control characters that
// XML 1.0 does not allow (all below 0x20 but tab, newline and return) as '?'.
std::string xml_escape(std::string_view text);

}  // namespace gyrorig::validate
