# gyrorig::renders_gl: the Renderer (OSMesa), PNG and GIF. Its headers expose only the plain
# types of gyrorig::renders (CameraSpec, FrameScene, RgbImage), hence that one PUBLIC; the
# libraries behind them stay PRIVATE. No Simbody here, so it builds as C++20.
gyrorig_library(renders_gl)
# OSMesa is loaded at run time (src/gl_api.cpp: dlopen, entry points from the library
# itself), never linked, and libGL never at all: GLVND's libGL would take the gl* calls to
# a dispatcher with no current context (glGetString(GL_VERSION) NULL, nothing drawn). Only OSMesa's headers are used
# at build time. Without the library gyrorig still runs; rendering says why it cannot.
target_include_directories(gyrorig_renders_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(gyrorig_renders_gl PUBLIC gyrorig::renders PRIVATE PNG::PNG GIF::GIF
                                         Threads::Threads ${CMAKE_DL_LIBS})
