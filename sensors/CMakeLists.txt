gyrorig_library(sensors)
target_link_libraries(gyrorig_sensors PUBLIC gyrorig::core)
