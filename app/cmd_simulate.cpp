// PLACEHOLDER: written next.
#include "commands.hpp"
namespace gyrorig::app {
void add_simulate_command(CLI::App& app) { app.add_subcommand("simulate", "(soon)"); }
}  // namespace gyrorig::app
