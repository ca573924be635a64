#pragma once
// External calibrators (`gyrorig validate --calibrator 'CMD {dir}'`): a lab's own calibration
// code judged case by case. Each seed's recording folder holds only what a lab's logger has
// (recording.csv, recording.json, pot_static.csv; the truth stays in memory here) and is
// handed to the command, which must write {dir}/calibration.json in gyrorig's layout
// (docs/validate.md: the JSON Schema). The command runs under /bin/sh in its own process
// group with a time limit (the whole group is killed when it runs over); its stderr is kept.
// A missing, malformed or incomplete calibration.json, a non-zero exit, a crash or a time-out
// is a failed seed with its reason, never an aborted suite.
#include <filesystem>
#include <string>

#include "gyrorig/calib/calibrate.hpp"
#include "gyrorig/sweep/engine.hpp"

namespace gyrorig::validate {

struct ExternalCalibrator {
  std::string command;         // "{dir}" replaced by the folder; else the folder appended
  double timeout_s = 60;       // per seed
  std::filesystem::path work;  // where the seeds' folders are made (kept: a user reads them)
};

struct ProcessResult {
  int exit_status = -1;  // the shell's exit status; -1 when killed by a signal or timed out
  int signal = 0;        // the signal that ended it, if any
  bool timed_out = false;
  std::string stderr_text;  // the first 64 KiB
};

// Runs `command_line` under /bin/sh -c in a new process group, stdin from /dev/null, stdout
// and stderr into `log`; after `timeout_s` kills the group (SIGKILL). Throws
// std::runtime_error if it cannot fork.
ProcessResult run_with_timeout(const std::string& command_line, double timeout_s,
                               const std::filesystem::path& log);

// The command with every {dir} replaced by the folder, or the folder appended. The folder is
// put in bare: it must be made of A-Z a-z 0-9 . _ - / only (core::InputError otherwise),
// which no shell quoting changes, so 'CMD {dir}', "CMD '{dir}'" and 'CMD "{dir}"' all hand
// the command the same path, and no case name can inject a command.
std::string command_for(const std::string& command, const std::filesystem::path& dir);

// A new private folder for the seeds' folders (mkdtemp): under $TMPDIR when its path is
// absolute and portable, else under /tmp, so its path is one command_for accepts. Throws
// std::runtime_error if it cannot be made.
std::filesystem::path make_calibrator_work();

// The gyros of calibration.json, as far as the comparison with the truth reads them (per gyro:
// each method's value and 95 % interval, ZB, polarity, verdict). Throws core::InputError
// naming the file and the key for anything missing or malformed.
calib::CalibrationResult read_external_calibration(const std::filesystem::path& file);

// One seed of a suite case through the external calibrator: simulated and recorded as the
// sweep does (its seeds), the folder written under calibrator.work, the command run, its
// calibration compared with the truth. `log` receives the command's stderr.
sweep::CaseResult run_external_case(const sweep::SweepPlan& plan, std::size_t index,
                                    const ExternalCalibrator& calibrator, std::string& log);

}  // namespace gyrorig::validate
