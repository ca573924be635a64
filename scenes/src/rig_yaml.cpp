// PLACEHOLDER until the physics issue lands its reader.
#include "sections.hpp"
namespace gyrorig::scene {
sim::RigSpec read_rig(YamlReader& r) {
  r.finish();
  return {};
}
sim::TrialSpec read_trial(YamlReader& r) {
  r.finish();
  return {};
}
}  // namespace gyrorig::scene
