// PLACEHOLDER: replaced when its issue lands.
#include "commands.hpp"
namespace gyrorig::app {
void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "(not yet available)");
  cmd->callback([] { throw std::runtime_error("'run' is not implemented yet"); });
}
}  // namespace gyrorig::app
