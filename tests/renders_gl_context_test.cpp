// The GL context (renders/gl/src/gl_context.cpp), seen through the Renderer that owns it.
#include <gtest/gtest.h>

#include <cstring>
#include <future>
#include <memory>
#include <thread>

#include "gyrorig/renders_gl/renderer.hpp"

namespace gyrorig::renders {
namespace {

TEST(GlContext, ReportsAVersionSoCallsReachOsmesa) {
  // GL_VERSION is NULL when gl* calls go to GLVND's libGL instead of OSMesa (libGL linked
  // before OSMesa: its dispatcher has no current context).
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

// A thread pool's threads outlive the renderers they drew with, which another thread may
// destroy: the drawing thread must not be left bound to a freed context.
TEST(GlContext, ADrawingThreadOutlivesARendererDestroyedElsewhere) {
  CameraSpec cam;
  cam.width_px = 32;
  cam.height_px = 24;
  auto first = std::make_unique<Renderer>(cam);
  std::promise<void> drew, destroyed;
  RgbImage a, b;
  std::thread worker([&] {
    a = first->render({});
    drew.set_value();
    destroyed.get_future().wait();
    b = Renderer(cam).render({});
  });
  drew.get_future().wait();
  first.reset();
  destroyed.set_value();
  worker.join();
  EXPECT_EQ(a.rgb, b.rgb);
}

}  // namespace
}  // namespace gyrorig::renders
