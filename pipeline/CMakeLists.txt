# One trial in memory: physics (cached per rig design), sensors, the recording, calibration
# and the comparison with the truth. No GL, no files written.
file(GLOB GYRORIG_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_pipeline ${GYRORIG_PIPELINE_SOURCES})
add_library(gyrorig::pipeline ALIAS gyrorig_pipeline)
target_include_directories(gyrorig_pipeline PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyrorig_pipeline PUBLIC gyrorig::io gyrorig::scene gyrorig::sim
                                              gyrorig::sensors gyrorig::calib gyrorig::renders
                                              gyrorig::core)
gyrorig_target_options(gyrorig_pipeline)
gyrorig_install_library(gyrorig_pipeline pipeline)
