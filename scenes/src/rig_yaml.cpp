// The rig: and trial: sections, read by the field lists of sim/rig_spec.hpp (keys, units,
// defaults and ranges: scenes/README.md, "rig, trial"). Here: the checks across mappings.
#include <set>
#include <sstream>
#include <string>

#include "field_reader.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/sim/rate_table.hpp"
#include "sections.hpp"

namespace gyrorig::scene {

namespace {

// sim's profile checks name their key below rig ("rig.steps[1].dwell_s: ..."): the same
// message, at that key's line.
void check_profile(YamlReader& r, const FieldReader& fields, const sim::RateTableSpec& t) {
  try {
    sim::table_profile(t);
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    if (what.rfind("rig.", 0) == 0) what = what.substr(4);
    const auto colon = what.find(": ");
    const std::string path = what.substr(0, colon), message = what.substr(colon + 2);
    const auto dot = path.rfind('.');
    if (dot == std::string::npos) r.fail(path, message);
    fields.at(path.substr(0, dot)).fail(path.substr(dot + 1), message);
  }
}

sim::RateTableSpec read_rate_table(YamlReader& r) {
  sim::RateTableSpec t;
  FieldReader fields(r);
  visit_fields(fields, t);
  check_profile(r, fields, t);
  r.finish();
  return t;
}

}  // namespace

sim::RigSpec read_rig(YamlReader& r, std::optional<sim::RateTableSpec>& table) {
  // Absent is the pendulum, and then `type` stays out of scene.yaml: every pendulum scene
  // reads, resolves and simulates as it did before the rate table.
  if (r.given("type") && r.choice("type", "pendulum", {"pendulum", "rate_table"}) == "rate_table") {
    table = read_rate_table(r);
    sim::RigSpec s;
    s.imu.board = table->board;  // the sensors' board is the table's
    return s;
  }
  table.reset();
  sim::RigSpec s;
  FieldReader fields(r);
  visit_fields(fields, s);
  std::set<std::string> names{"arm", "bob", "imu_board", "imu_bracket"};
  for (std::size_t i = 0; i < s.dead_weights.size(); ++i) {
    const std::string& name = s.dead_weights[i].name;
    if (!names.insert(name).second) {
      fields.at("dead_weights[" + std::to_string(i) + "]")
          .fail("name", core::excerpt(name) + " names another part");
    }
  }
  if (!(s.frame.pivot_height_m > s.arm.length_m)) {
    std::ostringstream os;
    os << "must exceed rig.arm.length_m (" << s.arm.length_m << " m) or the arm hits the base";
    fields.at("frame").fail("pivot_height_m", os.str());
  }
  r.finish();
  return s;
}

sim::TrialSpec read_trial(YamlReader& r) {
  sim::TrialSpec t;
  FieldReader fields(r);
  visit_fields(fields, t);
  r.finish();
  return t;
}

}  // namespace gyrorig::scene
