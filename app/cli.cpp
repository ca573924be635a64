#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/core/interrupt.hpp"
#include "gyrorig/core/version.hpp"
#include "gyrorig/io/output_path.hpp"

namespace gyrorig::app {

CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const bool digits =
            !s.empty() && s.size() <= 19 &&
            std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits || (s.size() == 19 && s > "9223372036854775807")) {
          return "the seed must be a whole number from 0 to 9223372036854775807, got " +
                 core::excerpt(s);
        }
        return {};
      },
      "SEED");
}

CLI::Validator domain_validator(const io::Domain& domain) {
  return CLI::Validator(
      [domain](std::string& s) -> std::string {
        double v = 0.0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
          return core::excerpt(s) + " is not a number";
        }
        return io::domain_problem(v, domain);
      },
      "NUMBER");
}

CLI::Validator output_file_validator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::path p(s);
        if (s.empty()) return "give a file name";
        if (fs::is_directory(p, ec)) {
          return core::excerpt(s) + " is a folder; give a file name in it, e.g. " +
                 (p / "calibration.json").string();
        }
        if (const std::string why = io::replace_problem(p); !why.empty()) {
          return core::excerpt(s) + " " + why;
        }
        const fs::path parent = p.parent_path().empty() ? fs::path(".") : p.parent_path();
        if (!fs::is_directory(parent, ec)) {
          return "the folder " + core::excerpt(parent.string()) + " does not exist";
        }
        return {};
      },
      "FILE");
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
  add_dataset_command(app);
  add_validate_command(app);
  core::clear_interrupt();
  core::install_interrupt_handlers();
  // CLI11 says "A subcommand is required" for a mistyped one: name it and the choices.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == argv[1];
    }
    if (!known) {
      fmt::print(stderr, "gyrorig: error: unknown command {}; commands: {} (gyrorig --help)\n",
                 core::excerpt(argv[1]), names);
      return 2;
    }
  }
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
