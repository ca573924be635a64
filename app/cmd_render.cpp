// PLACEHOLDER: replaced when its issue lands.
#include "commands.hpp"
namespace gyrorig::app {
void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "(not yet available)");
  cmd->callback([] { throw std::runtime_error("'render' is not implemented yet"); });
}
}  // namespace gyrorig::app
