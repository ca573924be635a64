// The `sensors:` section, read by the field lists of sensors/suite_fields.hpp (every key:
// scenes/README.md). Defaults come from the presets (sensors/presets.hpp): the paper rig's
// potentiometer, op-amp, logger and static calibration, and the board's datasheet parts,
// as-built equal to nominal until an axis says otherwise.
#include "field_reader.hpp"
#include "gyrorig/core/error.hpp"
#include "gyrorig/sensors/presets.hpp"
#include "scene_fields.hpp"
#include "sections.hpp"

namespace gyrorig::scene {

void check_mapping(YamlReader& r, const sensors::FilterSpec& f) {
  if (f.order > 0 && !(f.corner_Hz > 0.0)) {
    r.fail("corner_Hz", "must be above 0 Hz when the order is above 0");
  }
}

sensors::SuiteSpec read_sensors(YamlReader& r, const sim::RigSpec& rig) {
  SensorsSection section{false, sensors::paper_suite(rig.imu.board)};
  FieldReader fields(r);
  visit_fields(fields, section);
  sensors::SuiteSpec& s = section.suite;
  if (s.board.name != rig.imu.board) {
    fields.at("board").fail(
        "name", "board '" + s.board.name + "' is not the rig's IMU board rig.imu.board = '" +
                    rig.imu.board + "' (the sensors describe the board on the arm)");
  }
  r.finish();
  if (section.ideal) s = sensors::make_ideal(s);
  // Checks across keys (rails in order, tau_max above tau_min, ...); the internal-rate checks
  // (filters below Nyquist) run when the trial is simulated.
  try {
    sensors::validate_bounds(s);
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    r.fail(what.substr(0, colon), what.substr(colon + 2));
  }
  return s;
}

}  // namespace gyrorig::scene
