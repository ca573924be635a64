#include <fmt/core.h>

#include <algorithm>
#include <cstdio>

#include "commands.hpp"
#include "gyrorig/core/interrupt.hpp"
#include "gyrorig/core/version.hpp"

namespace gyrorig::app {

CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const bool digits =
            !s.empty() && s.size() <= 19 &&
            std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits || (s.size() == 19 && s > "9223372036854775807")) {
          return "the seed must be a whole number from 0 to 9223372036854775807, got '" + s + "'";
        }
        return {};
      },
      "SEED");
}

int run_cli(int argc, const char* const* argv) {
  CLI::App app{
      "gyrorig: a physics-based virtual test rig for calibrating MEMS rate gyroscopes on a "
      "compound pendulum (Tee et al.). Simulate the rig, record it with virtual sensors, "
      "calibrate the gyros from the recording alone, and render the rig."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("gyrorig ") + core::kVersion);
  add_simulate_command(app);
  add_calibrate_command(app);
  add_render_command(app);
  add_run_command(app);
  add_sweep_command(app);
  core::clear_interrupt();
  core::install_interrupt_handlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // CLI11 returns 0 for --help; any other parse failure is bad input.
    return code == 0 ? 0 : 2;
  } catch (const core::InputError& e) {
    fmt::print(stderr, "gyrorig: error: {}\n", e.what());
    return 2;
  } catch (const core::Interrupted&) {
    // The output folders unwound unpublished: say so, and exit as a shell expects (128 + N).
    const int sig = core::interrupt_signal();
    fmt::print(stderr, "gyrorig: interrupted; nothing was published\n");
    return 128 + (sig > 0 ? sig : 2);
  } catch (const std::exception& e) {
    fmt::print(stderr, "gyrorig: failed: {}\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace gyrorig::app
