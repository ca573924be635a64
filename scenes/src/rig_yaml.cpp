// The rig: and trial: sections, read by the field lists of sim/rig_spec.hpp (keys, units,
// defaults and ranges: scenes/README.md, "rig, trial"). Here: the checks across mappings.
#include <set>
#include <sstream>
#include <string>

#include "field_reader.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "sections.hpp"

namespace gyrorig::scene {

sim::RigSpec read_rig(YamlReader& r) {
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
