#pragma once
// gyrorig's command line run in process (run_cli), with what it prints to stderr captured.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "commands.hpp"

namespace gyrorig::app::test {

struct CliOutcome {
  int status = -1;  // the exit status
  std::string err;  // stderr
};

// `words` after "gyrorig", e.g. {"calibrate", DIR, "-q"}.
inline CliOutcome run_cli_captured(const std::vector<std::string>& words) {
  std::vector<const char*> argv{"gyrorig"};
  for (const auto& w : words) argv.push_back(w.c_str());
  ::testing::internal::CaptureStderr();
  CliOutcome o;
  o.status = run_cli(static_cast<int>(argv.size()), argv.data());
  o.err = ::testing::internal::GetCapturedStderr();
  return o;
}

}  // namespace gyrorig::app::test
