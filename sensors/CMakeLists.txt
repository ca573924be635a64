file(GLOB GYRORIG_SENSORS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_sensors ${GYRORIG_SENSORS_SOURCES})
add_library(gyrorig::sensors ALIAS gyrorig_sensors)
target_include_directories(gyrorig_sensors PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyrorig_sensors PUBLIC gyrorig::core)
gyrorig_target_options(gyrorig_sensors)
gyrorig_install_library(gyrorig_sensors sensors)
