// The physics of a design, run once and shared (pipeline/src/physics.cpp): the cache keys it
// by rig: and trial: alone, concurrent requests share one simulation, and the shared trace is
// the one a fresh simulation makes.
#include "gyrorig/pipeline/physics.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>
#include <vector>

namespace gyrorig::pipeline {
namespace {

scene::Scene short_scene(const std::vector<std::string>& sets = {}) {
  std::vector<std::string> s = {"trial.max_duration_s=3", "trial.rest_s=1"};
  s.insert(s.end(), sets.begin(), sets.end());
  return scene::load_scene(scene::default_scene_path(), s);
}

TEST(PhysicsCache, SensorsAndSeedsShareOneSimulationTheRigDoesNot) {
  PhysicsCache cache;
  const auto a = cache.get(short_scene());
  const auto b = cache.get(
      short_scene({"seed=9", "sensors.board.gyro.axes.y.noise_density_dps_per_rtHz=0.05"}));
  EXPECT_EQ(a.get(), b.get());
  const auto c = cache.get(short_scene({"rig.bob.mass_kg=0.6"}));
  EXPECT_NE(a.get(), c.get());
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.simulations(), 2u);
  // A heavier bob swings slower: the cache did not hand back the other design's trace.
  EXPECT_NE(a->constants.omega_n_rad_s, c->constants.omega_n_rad_s);
}

TEST(PhysicsCache, RefusesASceneWithoutAKey) {
  PhysicsCache cache;
  scene::Scene s = short_scene();
  s.physics_key.clear();
  EXPECT_THROW(cache.get(s), std::invalid_argument);
  EXPECT_EQ(cache.size(), 0u);
}

TEST(PhysicsCache, ConcurrentRequestsSimulateOnce) {
  PhysicsCache cache;
  const scene::Scene s = short_scene();
  std::vector<std::shared_ptr<const Physics>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) {
    threads.emplace_back([&, i] { got[i] = cache.get(s); });
  }
  for (auto& t : threads) t.join();
  for (const auto& p : got) EXPECT_EQ(p.get(), got[0].get());
  EXPECT_EQ(cache.simulations(), 1u);
}

TEST(PhysicsCache, ABoundedCacheDropsTheLeastRecentlyUsedDesign) {
  PhysicsCache cache(2);
  const scene::Scene a = short_scene(), b = short_scene({"rig.bob.mass_kg=0.6"}),
                     c = short_scene({"rig.bob.mass_kg=0.7"});
  const auto pa = cache.get(a);
  cache.get(b);
  cache.get(a);  // a is now more recent than b
  cache.get(c);  // b goes
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.simulations(), 3u);
  EXPECT_EQ(cache.get(a).get(), pa.get());  // kept
  const auto pb = cache.get(b);             // simulated again, to the same trace
  EXPECT_EQ(cache.simulations(), 4u);
  EXPECT_EQ(pb->trace.theta_rad, simulate_physics(b)->trace.theta_rad);
  EXPECT_EQ(cache.size(), 2u);
}

TEST(Physics, CachedIsTheFreshSimulation) {
  PhysicsCache cache;
  const scene::Scene s = short_scene();
  const auto cached = cache.get(s);
  const auto fresh = simulate_physics(s);
  ASSERT_EQ(cached->trace.size(), fresh->trace.size());
  for (std::size_t k = 0; k < fresh->trace.size(); ++k) {
    ASSERT_EQ(cached->trace.theta_rad[k], fresh->trace.theta_rad[k]) << k;
  }
  // The motion sensors/ reads is the trace, copied.
  ASSERT_EQ(static_cast<std::size_t>(fresh->motion.t_s.size()), fresh->trace.size());
  EXPECT_EQ(fresh->motion.theta_rad(7), fresh->trace.theta_rad[7]);
  EXPECT_EQ(fresh->motion.w_I_rad_s(7, 2), fresh->trace.imu_w_I_rad_s[7][2]);
}

// The comparison with the linear model is made when first asked for, once, from any thread,
// and is the one compare_second_order makes of the trace; its constants are the rig's.
TEST(Physics, TheLinearModelsComparisonIsMadeOnceWhenAskedFor) {
  const scene::Scene s = short_scene();
  const auto p = simulate_physics(s);
  std::vector<const io::SecondOrderComparison*> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) {
    threads.emplace_back([&, i] { got[i] = &p->second_order(); });
  }
  for (auto& t : threads) t.join();
  for (const auto* g : got) EXPECT_EQ(g, got[0]);
  const io::SecondOrderComparison direct =
      compare_second_order(p->constants, p->trace, s.trial.release_deg);
  const io::SecondOrderComparison& lazy = *got[0];
  EXPECT_EQ(lazy.omega_n_rad_s, p->constants.omega_n_rad_s);
  EXPECT_EQ(lazy.zeta, p->constants.zeta);
  EXPECT_EQ(lazy.compared_first_s, direct.compared_first_s);
  EXPECT_EQ(lazy.theta_rms_error_first_deg, direct.theta_rms_error_first_deg);
  EXPECT_EQ(lazy.theta_max_error_first_deg, direct.theta_max_error_first_deg);
  EXPECT_EQ(lazy.theta_max_error_deg, direct.theta_max_error_deg);
  // The nonlinear swing from -40 deg is not the linear one: a comparison was made.
  EXPECT_GT(lazy.theta_max_error_deg, 0.0);
}

}  // namespace
}  // namespace gyrorig::pipeline
