# gyrorig::renders: what a picture of the rig is, without drawing it (no OSMesa, libpng or
# giflib), so scenes/ and whatever only describes or projects a frame link it alone.
# gyrorig::renders_gl (gl/) draws and encodes. renders/README.md says what each one owns.
file(GLOB GYRORIG_RENDERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_renders ${GYRORIG_RENDERS_SOURCES})
add_library(gyrorig::renders ALIAS gyrorig_renders)
target_include_directories(gyrorig_renders PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(gyrorig_renders PUBLIC gyrorig::core gyrorig::sim PRIVATE SimTKsimbody)
gyrorig_simbody_cxx17(gyrorig_renders)
gyrorig_target_options(gyrorig_renders)
gyrorig_install_library(gyrorig_renders renders)

add_subdirectory(gl)
