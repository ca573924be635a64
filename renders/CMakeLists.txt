file(GLOB GYRORIG_RENDERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_renders ${GYRORIG_RENDERS_SOURCES})
add_library(gyrorig::renders ALIAS gyrorig_renders)
target_include_directories(gyrorig_renders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The animation writer (animated GIF): Debian's libgif-dev, see scripts/setup.sh.
find_package(GIF 5 REQUIRED)
# OSMesa only, never libGL: linking GLVND's libGL first sends gl* calls to a dispatcher with
# no current context (shared/pitfalls.md).
target_link_libraries(gyrorig_renders PUBLIC gyrorig::sim PRIVATE SimTKsimbody PkgConfig::OSMESA
                                      PNG::PNG GIF::GIF Threads::Threads)
gyrorig_simbody_cxx17(gyrorig_renders)
gyrorig_target_options(gyrorig_renders)
