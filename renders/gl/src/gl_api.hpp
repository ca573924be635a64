#pragma once
// OpenGL and OSMesa entry points, loaded at run time from libOSMesa (dlopen) instead of
// linked: gyrorig then starts and runs everything but rendering on a machine without
// OSMesa, and no gl* call can land in GLVND's libGL, whose dispatcher has no current context
// (linked before OSMesa, libGL takes every call: glGetString(GL_VERSION) returns NULL and
// nothing is drawn, silently; tests/renders_gl_context_test.cpp checks it). Entry points
// come from OSMesaGetProcAddress, else from the library's own symbol table.
#include <GL/gl.h>
#include <GL/osmesa.h>

namespace gyrorig::renders {

// Every GL function renders calls, without its gl prefix.
#define GYRORIG_GL_FUNCTIONS(X)                                                                   \
  X(Begin)                                                                                        \
  X(BlendFunc) X(CallList) X(Clear) X(ClearColor) X(Color3d) X(Color4d) X(ColorMask)              \
      X(ColorMaterial) X(DeleteLists) X(DepthFunc) X(DepthMask) X(Disable) X(Enable) X(End)       \
          X(EndList) X(Finish) X(GenLists) X(GetIntegerv) X(GetString) X(LightModelfv)            \
              X(LightModeli) X(Lightfv) X(LineWidth) X(LoadMatrixd) X(Materialf) X(Materialfv)    \
                  X(MatrixMode) X(MultMatrixd) X(NewList) X(Normal3d) X(PointSize) X(PolygonMode) \
                      X(PopMatrix) X(PushMatrix) X(Rotated) X(Scaled) X(ShadeModel) X(Translated) \
                          X(Vertex3d) X(Viewport)

struct GlApi {
  decltype(&::OSMesaCreateContextExt) CreateContextExt = nullptr;
  decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&::OSMesaGetProcAddress) GetProcAddress = nullptr;
#define GYRORIG_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  GYRORIG_GL_FUNCTIONS(GYRORIG_GL_MEMBER)
#undef GYRORIG_GL_MEMBER
};

// Loads the library once per process (GYRORIG_OSMESA_LIBRARY names another file, for tests
// and unusual installs); throws GlUnavailable, with the reason, every time if that failed.
const GlApi& gl();

}  // namespace gyrorig::renders
