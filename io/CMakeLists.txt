# Every file format gyrorig reads or writes, readers and writers side by side, and the atomic
# file writer. No computation: what a file holds comes in as a struct and goes out as one.
file(GLOB GYRORIG_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_io ${GYRORIG_IO_SOURCES})
add_library(gyrorig::io ALIAS gyrorig_io)
target_include_directories(gyrorig_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyrorig_io PUBLIC gyrorig::core gyrorig::sim gyrorig::sensors gyrorig::calib
                                        gyrorig::scene gyrorig::renders
                                        nlohmann_json::nlohmann_json)
gyrorig_target_options(gyrorig_io)
gyrorig_install_library(gyrorig_io io)
