gyrorig_library(calib)
target_link_libraries(gyrorig_calib PUBLIC gyrorig::core)
