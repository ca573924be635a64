// PLACEHOLDER: replaced when its issue lands.
#include "commands.hpp"
namespace gyrorig::app {
void add_calibrate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("calibrate", "(not yet available)");
  cmd->callback([] { throw std::runtime_error("'calibrate' is not implemented yet"); });
}
}  // namespace gyrorig::app
