// PLACEHOLDER until the sensors issue lands.
#include "sensors_stage.hpp"
namespace gyrorig::app {
nlohmann::json record_sensors(const scene::Scene&, const sensors::MotionTruth&, std::uint64_t,
                              const std::filesystem::path&) {
  return nlohmann::json::object();
}
}  // namespace gyrorig::app
