// PLACEHOLDER until the renders issue lands its reader.
#include "sections.hpp"
namespace gyrorig::scene {
renders::CameraSpec read_camera(YamlReader& r) {
  r.finish();
  return {};
}
}  // namespace gyrorig::scene
