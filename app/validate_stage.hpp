#pragma once
// `gyrorig validate` after the suite file is read: every case run and judged, the table
// printed, the JUnit XML written, and DIR (report.html, junit.xml, criteria.csv) published
// through io::OutputFolder.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/validate/run_suite.hpp"

namespace gyrorig::app {

struct ValidateCommandOptions {
  std::optional<std::filesystem::path> out;    // DIR
  std::optional<std::filesystem::path> junit;  // --junit FILE
  int threads = 0;
  std::optional<std::string> calibrator;  // --calibrator 'CMD {dir}'
  double calibrator_timeout_s = 60.0;
};

// criteria.csv: suite,case,criterion,measured,limit,pass,known_failure,detail.
std::string criteria_csv(const validate::SuiteOutcome& outcome);

// The suite's report page (io::report_html): the cases' verdicts, then each case's criteria
// and its figure (figures[i] for case i, when given).
std::string suite_report_html(const validate::SuiteOutcome& outcome,
                              const std::vector<std::filesystem::path>& figures = {});

// Runs, prints, writes; returns the outcome (the caller turns it into the exit status).
validate::SuiteOutcome run_validate_command(const validate::SuiteSpec& suite,
                                            const ValidateCommandOptions& options);

}  // namespace gyrorig::app
