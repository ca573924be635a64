file(GLOB GYRORIG_RENDERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyrorig_renders ${GYRORIG_RENDERS_SOURCES})
add_library(gyrorig::renders ALIAS gyrorig_renders)
target_include_directories(gyrorig_renders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The animation writer (animated GIF): Debian's libgif-dev, see scripts/setup.sh.
find_package(GIF 5 REQUIRED)
# OSMesa is loaded at run time (src/gl_api.cpp: dlopen, entry points from the library
# itself), never linked, and libGL never at all: GLVND's libGL would take the gl* calls to
# a dispatcher with no current context (shared/pitfalls.md). Only OSMesa's headers are used
# at build time. Without the library gyrorig still runs; rendering says why it cannot.
target_include_directories(gyrorig_renders PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(gyrorig_renders PUBLIC gyrorig::core gyrorig::sim PRIVATE SimTKsimbody PNG::PNG GIF::GIF
                                      Threads::Threads ${CMAKE_DL_LIBS})
gyrorig_simbody_cxx17(gyrorig_renders)
gyrorig_target_options(gyrorig_renders)
