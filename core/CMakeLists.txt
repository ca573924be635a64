# The bottom layer: constants, random streams, the input error, typed outcomes, the paper's
# second-order closed form. Standard library and Eigen only.
file(GLOB GYRORIG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_core ${GYRORIG_CORE_SOURCES})
add_library(gyrorig::core ALIAS gyrorig_core)
target_include_directories(gyrorig_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(gyrorig_core PUBLIC Eigen3::Eigen)
gyrorig_target_options(gyrorig_core)
gyrorig_install_library(gyrorig_core core)
