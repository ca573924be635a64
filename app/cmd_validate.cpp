// gyrorig validate: a suite file's cases (validate/suite_file.hpp), each a one-point sweep of
// its scene over its seeds, judged criterion by criterion; the table on stdout, JUnit XML with
// --junit, DIR/report.html with --out. Exit status 0 when every case passes (known failures
// failing as expected), 1 when any fails, 2 for a bad suite file.
#include <fmt/core.h>

#include <optional>
#include <stdexcept>

#include "commands.hpp"
#include "gyrorig/validate/suite_file.hpp"
#include "validate_stage.hpp"

namespace gyrorig::app {

namespace {

struct ValidateArgs {
  std::string file;
  std::string out, junit;
  int threads = 0;
  std::string calibrator;
  double calibrator_timeout_s = 60.0;
};

}  // namespace

void add_validate_command(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  auto* cmd = app.add_subcommand(
      "validate",
      "Validation suite: every case of a suite file (a scene, its overrides, seeds and\n"
      "expectations) simulated, recorded, calibrated and judged against the truth; prints\n"
      "case, criterion, measured, limit, pass/fail. Exit status 0: all pass, 1: a case failed,\n"
      "2: a bad suite file. Keys and criteria: docs/validate.md.");
  cmd->add_option("suite", args->file, "The suite file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out,
                  "Output folder for report.html, junit.xml and criteria.csv");
  cmd->add_option("--junit", args->junit, "Write the JUnit XML here")
      ->check(output_file_validator());
  cmd->add_option("--threads", args->threads, "Threads (0: one per core)")
      ->check(whole_number_validator(0, 1024));
  cmd->add_option("--calibrator", args->calibrator,
                  "An external calibrator: 'CMD {dir}' run per seed on its recording folder\n"
                  "(recording.csv, recording.json, pot_static.csv); it writes\n"
                  "{dir}/calibration.json (schema: docs/validate.md)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            // CLI11 reads '' as the option left out: the built-in calibrator would be
            // judged in place of the user's without a word.
            if (s.find_first_not_of(" \t\n") == std::string::npos)
              return "is empty: give the command, e.g. 'python3 my_calibration.py {dir}'";
            return {};
          },
          "CMD"));
  cmd->add_option("--calibrator-timeout", args->calibrator_timeout_s,
                  "Seconds per seed before the calibrator is killed (default 60)")
      ->check(CLI::Range(0.1, 86400.0));
  cmd->callback([args] {
    // Everything is checked before a case runs or a file is written.
    const validate::SuiteSpec suite = validate::read_suite_file(args->file);
    ValidateCommandOptions o;
    o.threads = args->threads;
    if (!args->out.empty()) o.out = args->out;
    if (!args->junit.empty()) o.junit = args->junit;
    if (!args->calibrator.empty()) o.calibrator = args->calibrator;
    o.calibrator_timeout_s = args->calibrator_timeout_s;
    const validate::SuiteOutcome outcome = run_validate_command(suite, o);
    if (!outcome.passed()) {
      // Any exception but InputError is exit status 1 (cli.cpp).
      throw std::runtime_error(fmt::format("suite {}: {} of {} cases failed", outcome.name,
                                           outcome.failed_cases(), outcome.cases.size()));
    }
  });
}

}  // namespace gyrorig::app
