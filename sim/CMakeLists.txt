# Sources are globbed so that adding a file needs no edit here.
file(GLOB GYRORIG_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_sim ${GYRORIG_SIM_SOURCES})
add_library(gyrorig::sim ALIAS gyrorig_sim)
target_include_directories(gyrorig_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Simbody stays private: public headers are plain C++ and usable from C++20 code.
target_link_libraries(gyrorig_sim PUBLIC gyrorig::core PRIVATE SimTKsimbody)
gyrorig_simbody_cxx17(gyrorig_sim)
gyrorig_target_options(gyrorig_sim)
gyrorig_install_library(gyrorig_sim sim)
