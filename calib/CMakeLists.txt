file(GLOB GYRORIG_CALIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_calib ${GYRORIG_CALIB_SOURCES})
add_library(gyrorig::calib ALIAS gyrorig_calib)
target_include_directories(gyrorig_calib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyrorig_calib PUBLIC gyrorig::core)
gyrorig_target_options(gyrorig_calib)
gyrorig_install_library(gyrorig_calib calib)
