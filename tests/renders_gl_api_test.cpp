// Loading OSMesa at run time (renders/gl/src/gl_api.cpp). The missing-library path is tested
// through the command (tests/app_cmd_render_test.cpp): the library is loaded once per process.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "gyrorig/renders_gl/renderer.hpp"

namespace gyrorig::renders {
namespace {

TEST(GlApi, OsmesaLoadsOnceFromAnyThread) {
  // Several threads asking at once get the same answer, and contexts work afterwards.
  std::vector<std::thread> pool;
  std::vector<int> ok(4, 0);
  for (std::size_t i = 0; i < ok.size(); ++i) {
    pool.emplace_back([&, i] {
      try {
        require_gl();
        ok[i] = 1;
      } catch (const GlUnavailable&) {
        ok[i] = -1;  // reported below instead of terminating the thread
      }
    });
  }
  for (auto& t : pool) t.join();
  for (int v : ok) EXPECT_EQ(v, 1);
  CameraSpec cam;
  cam.width_px = 32;
  cam.height_px = 24;
  EXPECT_FALSE(Renderer(cam).gl_version().empty());
}

}  // namespace
}  // namespace gyrorig::renders
