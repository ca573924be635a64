// What the camera would see, without GL (pipeline/src/frames.cpp): the state between the
// trace's samples against the trace's own quintic resampling, exact at the samples, and one
// scene per frame with the markers where the arm is.
#include "gyrorig/pipeline/frames.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyrorig/pipeline/trial.hpp"

namespace gyrorig::pipeline {
namespace {

scene::Scene short_paper() {
  return scene::load_scene(scene::default_scene_path(), {"trial.max_duration_s=4"});
}

TEST(Frames, PendulumBetweenSamplesMatchesTheQuinticTrace) {
  const auto physics = simulate_physics(short_paper());
  const sim::TruthTrace& tr = physics->trace;
  // At the samples: the sample itself.
  EXPECT_EQ(pendulum_at(tr, tr.t_s[1234]).theta_rad, tr.theta_rad[1234]);
  // Between them: the trace resampled at 3 kHz (quintic Hermite, sim/) agrees to 1e-8 rad,
  // the cubic's h^4 error bound at 2 kHz with the swing's fourth derivative.
  const sim::TruthTrace q = sim::resample(tr, 1500.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    worst = std::max(worst, std::abs(pendulum_at(tr, q.t_s[k]).theta_rad - q.theta_rad[k]));
  }
  EXPECT_LT(worst, 1e-8);
}

// One rule for where a swing's frames fall, for render and datasets alike: from half a second
// before the release, one each 1/fps, none past the trace's end.
TEST(Frames, TimesStartBeforeTheReleaseAndStopAtTheTracesEnd) {
  sim::TruthTrace tr;
  tr.t_s = {0.0, 1.0, 2.0, 3.0};
  tr.release_t_s = 2.0;
  EXPECT_EQ(default_frames_start_s(tr), 1.5);
  tr.release_t_s = 0.2;
  EXPECT_EQ(default_frames_start_s(tr), 0.0);  // never before the trace
  const std::vector<double> t = swing_frame_times(tr, 1.5, 4.0, 100);
  ASSERT_EQ(t.size(), 7u);  // 1.5, 1.75, ..., 3.0
  EXPECT_DOUBLE_EQ(t.back(), 3.0);
  EXPECT_EQ(swing_frame_times(tr, 1.5, 4.0, 3).size(), 3u);
  EXPECT_TRUE(swing_frame_times(tr, 3.5, 4.0, 3).empty());
}

TEST(Frames, RunTrialDescribesEachFrame) {
  TrialOptions o;
  o.calibrate = false;
  o.frame_times_s = {5.0, 5.5, 6.0};
  const TrialResult r = run_trial(short_paper(), o);
  ASSERT_EQ(r.frames.size(), 3u);
  for (const TrialFrame& f : r.frames) {
    EXPECT_FALSE(f.scene.items.empty());
    // The arm marker sits on the arm: along its direction from the pivot marker.
    const double dx = f.markers.arm_G[0] - f.markers.pivot_G[0];
    const double dy = f.markers.arm_G[1] - f.markers.pivot_G[1];
    EXPECT_NEAR(std::atan2(dx, -dy), f.truth.theta_rad, 1e-9) << f.t_s;
  }
  EXPECT_NE(r.frames[0].truth.theta_rad, r.frames[1].truth.theta_rad);
}

}  // namespace
}  // namespace gyrorig::pipeline
