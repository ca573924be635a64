#pragma once
// The gyrorig subcommands. Each file cmd_<name>.cpp registers one on the CLI11 app; its
// callback throws InputError (exit status 2) for bad input, or any other exception (1).
#include <CLI/CLI.hpp>
#include <stdexcept>

namespace gyrorig::app {

// Bad input from the user: a file, an option or a value. Exit status 2, one-line message.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void add_simulate_command(CLI::App& app);   // cmd_simulate.cpp
void add_calibrate_command(CLI::App& app);  // cmd_calibrate.cpp
void add_render_command(CLI::App& app);     // cmd_render.cpp
void add_run_command(CLI::App& app);        // cmd_run.cpp

// Runs gyrorig with argv as the command line would; returns the exit status. Used by main()
// and by in-process tests.
int run_cli(int argc, const char* const* argv);

}  // namespace gyrorig::app
