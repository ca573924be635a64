// PLACEHOLDER until the sensors issue lands its reader.
#include "sections.hpp"
namespace gyrorig::scene {
sensors::SuiteSpec read_sensors(YamlReader& r, const sim::RigSpec&) {
  r.finish();
  return {};
}
}  // namespace gyrorig::scene
