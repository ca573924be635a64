# One trial in memory: physics (cached per rig design), sensors, the recording, calibration
# and the comparison with the truth. No GL, no files written.
gyrorig_library(pipeline)
target_link_libraries(gyrorig_pipeline PUBLIC gyrorig::io gyrorig::scene gyrorig::sim
                                              gyrorig::sensors gyrorig::calib gyrorig::renders
                                              gyrorig::core)
