#pragma once
// A suite's run: each case is a one-point sweep (SuiteCase::sweep) run on sweep/'s engine, so
// its seeds, streams and determinism are a sweep's (case k's seed index k of the point), then
// judged criterion by criterion. A case passes when every criterion does; a known failure is
// expected to fail, and counts as a failure of the suite neither way.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/validate/criteria.hpp"
#include "gyrorig/validate/external.hpp"
#include "gyrorig/validate/suite_file.hpp"

namespace gyrorig::validate {

enum class CaseVerdict { kPass, kFail, kExpectedFailure, kUnexpectedPass };
std::string to_string(CaseVerdict v);  // pass, FAIL, expected failure, unexpected pass

struct CaseOutcome {
  std::string name;
  bool known_failure = false;
  std::vector<sweep::CaseResult> seeds;  // by seed index
  std::vector<CriterionResult> criteria;
  std::vector<std::string> calibrator_logs;  // an external calibrator's output, by seed
  double wall_s = 0.0;
  bool all_pass() const;
  CaseVerdict verdict() const;
};

struct SuiteOutcome {
  std::string name, description, file;
  std::vector<CaseOutcome> cases;
  double wall_s = 0.0;
  std::size_t failed_cases() const;  // kFail only
  bool passed() const { return failed_cases() == 0; }
};

struct SuiteRunOptions {
  int threads = 0;  // 0: one per core
  // After each case: its index and the cases' count.
  std::function<void(std::size_t done, std::size_t cases)> progress;
  // Set: every seed calibrated by this command instead of the built-in calibration, its
  // folders under calibrator->work / <case name>.
  std::optional<ExternalCalibrator> calibrator;
};

// Judges a case's finished seeds.
CaseOutcome judge_case(const SuiteCase& c, std::vector<sweep::CaseResult> seeds);

SuiteOutcome run_suite(const SuiteSpec& suite, const SuiteRunOptions& options = {});

// The table a terminal shows: case, criterion, measured, limit, pass/fail; and a last line.
std::string suite_table(const SuiteOutcome& outcome);

}  // namespace gyrorig::validate
