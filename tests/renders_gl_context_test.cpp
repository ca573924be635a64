// The GL context (renders/gl/src/gl_context.cpp), seen through the Renderer that owns it.
#include <gtest/gtest.h>

#include <cstring>

#include "gyrorig/renders_gl/renderer.hpp"

namespace gyrorig::renders {
namespace {

TEST(GlContext, ReportsAVersionSoCallsReachOsmesa) {
  // GL_VERSION is NULL when gl* calls go to GLVND's libGL instead of OSMesa (pitfalls.md).
  CameraSpec cam;
  cam.width_px = 64;
  cam.height_px = 48;
  const Renderer r(cam);
  const std::string v = r.gl_version();
  EXPECT_FALSE(v.empty());
  EXPECT_NE(v.find('.'), std::string::npos) << v;  // "major.minor ..."
}

TEST(GlContext, AFrameTooLargeForOsmesaFailsCleanly) {
  CameraSpec cam;
  cam.width_px = 20000;  // beyond OSMesa's largest viewport (16384)
  cam.height_px = 2;
  cam.supersample = 1;
  EXPECT_THROW(Renderer{cam}, GlUnavailable);
}

TEST(GlContext, SeveralContextsLiveSideBySide) {
  CameraSpec cam;
  cam.width_px = 32;
  cam.height_px = 24;
  Renderer a(cam), b(cam);
  EXPECT_EQ(a.render({}).rgb, b.render({}).rgb);
}

}  // namespace
}  // namespace gyrorig::renders
