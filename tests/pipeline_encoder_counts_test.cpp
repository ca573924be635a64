// The encoder's columns as calib's reference: whole counts, no flagged sample, no step larger
// than the largest count frequency allows, each refused by the recording's line and column;
// and a trial of the encoder scene calibrated against both references.
#include "encoder_counts.hpp"

#include <gtest/gtest.h>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/calibration_json.hpp"
#include "gyrorig/pipeline/trial.hpp"
#include "support/scene_error_of.hpp"

namespace gyrorig::pipeline {
namespace {

using testing::scene_error_of;

struct Columns {
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(5, 0.0, 0.02);  // 200 Hz
  Eigen::VectorXd counts = (Eigen::VectorXd(5) << 0, 3, 8, 12, 12).finished();
  Eigen::VectorXd flags = Eigen::VectorXd::Zero(5);
  std::vector<long> line{2, 3, 4, 5, 6};
  EncoderPlan plan{"encoder_counts", "encoder_overspeed", "channels[3]", 10000, 1000.0, 20.0};
};

std::string error_of(const Columns& c) {
  return scene_error_of([&] { encoder_counts("rec.csv", c.line, c.plan, c.counts, c.flags, c.t); });
}

TEST(EncoderCounts, TheLargestStepFollowsTheCountFrequency) {
  // 1000 lines/s at 200 Hz: 20 counts a sample, 1 % for the clock, 1 for the edges.
  EXPECT_EQ(max_count_step(1000.0, 200.0), 21);
  EXPECT_EQ(max_count_step(360e3, 200.0), 7273);
}

TEST(EncoderCounts, GoodCountsAreTheReference) {
  const Columns c;
  const calib::EncoderCounts e = encoder_counts("rec.csv", c.line, c.plan, c.counts, c.flags, c.t);
  EXPECT_EQ(e.counts_per_rev, 10000);
  EXPECT_EQ(e.counts, c.counts);
}

TEST(EncoderCounts, BadCountsAreRefusedByLineAndColumn) {
  Columns frac;
  frac.counts(2) = 8.5;
  EXPECT_EQ(error_of(frac),
            "rec.csv line 4, column 'encoder_counts': 8.5 is not a whole number of encoder counts");
  Columns flagged;
  flagged.flags(3) = 1.0;
  EXPECT_EQ(error_of(flagged).rfind("rec.csv line 5, column 'encoder_overspeed': the encoder's "
                                    "decoder missed counts here",
                                    0),
            0u);
  Columns two;
  two.flags(1) = 2.0;
  EXPECT_EQ(error_of(two),
            "rec.csv line 3, column 'encoder_overspeed': 2 is not 0 or 1 (the decoder's flag)");
  Columns jump;
  jump.counts(3) = 30;  // 22 counts after 8: one more than 21
  EXPECT_EQ(error_of(jump),
            "rec.csv line 5, column 'encoder_counts': the count moves by 22 from the line "
            "before, more than the 21 counts a sample that channels[3].max_count_frequency_Hz "
            "= 1000 Hz allows: a corrupted count, or samples missing between the lines");
  jump.counts(3) = 29;
  EXPECT_EQ(error_of(jump), "(no error)");
  // No limit known: any step is taken.
  jump.counts(3) = 3000;
  jump.plan.max_count_frequency_Hz.reset();
  EXPECT_EQ(error_of(jump), "(no error)");
}

// The encoder scene in memory: the recording carries the counts, every gyro is calibrated
// against them beside the pot, and the two references agree on Kc within their intervals.
TEST(EncoderCounts, TheEncoderSceneIsCalibratedAgainstBothReferences) {
  const scene::Scene s =
      scene::load_scene(std::string(GYRORIG_SCENES_DIR) + "/paper_idg300_encoder.yaml");
  TrialOptions o;
  o.calibration.bootstrap_replicates = 40;
  const TrialResult r = run_trial(s, o);
  ASSERT_TRUE(r.sensors.recording.encoder.has_value());
  EXPECT_EQ(r.sensors.recording.encoder->missed_counts, 0);
  ASSERT_TRUE(r.calibration->encoder.has_value());
  const auto& enc = *r.calibration->encoder;
  EXPECT_EQ(enc.counts_per_rev, 10000);
  ASSERT_EQ(enc.gyros.size(), r.calibration->gyros.size());
  const ChannelComparison& c = r.comparison->channels.front();
  ASSERT_EQ(c.encoder_methods.size(), c.methods.size());
  const MethodComparison& ls = c.encoder_methods[1];
  EXPECT_EQ(ls.method, "least_squares");
  // Against the encoder Kc is within 0.2 % of the truth (the line's bend is about +0.1 %).
  EXPECT_LT(std::abs(ls.relative_error_pct), 0.2);
  EXPECT_TRUE(r.comparison->channels.front().method("least_squares") != nullptr);
  // calibration.json: the encoder's block per gyro beside the pot's, and what it is.
  const nlohmann::json j = io::calibration_json(r.inputs->sources, *r.calibration, o.calibration);
  EXPECT_EQ(j["encoder"]["counts_per_rev"], 10000);
  EXPECT_EQ(j["encoder"]["column"], "encoder_counts");
  const nlohmann::json& g = j["gyros"]["idg300_gyro_y"];
  EXPECT_EQ(g["encoder"]["reference"], "encoder");
  EXPECT_EQ(g["encoder"]["scale_V_per_dps"]["least_squares"]["value"], ls.scale_V_per_dps);
  EXPECT_FALSE(g.contains("reference"));  // the pot's block is as it was
}

// Above its largest count frequency the decoder misses counts and flags the samples: the
// trial's recording is refused by calibrate at the first flagged line, not calibrated on.
TEST(EncoderCounts, MissedCountsInATrialAreRefused) {
  const scene::Scene s =
      scene::load_scene(std::string(GYRORIG_SCENES_DIR) + "/paper_idg300_encoder.yaml",
                        {"sensors.encoder.max_count_frequency_Hz=100"});  // 14.4 deg/s
  TrialOptions o;
  o.calibration.bootstrap_replicates = 40;
  o.calibrate = false;
  const TrialResult r = run_trial(s, o);
  int flagged = 0;
  for (const auto f : r.sensors.recording.encoder->overspeed) flagged += f;
  EXPECT_GT(flagged, 100);  // every fast stretch of the early swings
  EXPECT_NE(r.sensors.recording.encoder->missed_counts, 0);
  o.physics = r.physics;
  o.calibrate = true;
  const std::string e = scene_error_of([&] { run_trial(s, o); });
  EXPECT_EQ(e.rfind("recording.csv line ", 0), 0u) << e;
  EXPECT_NE(e.find(", column 'encoder_overspeed': the encoder's decoder missed counts here"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace gyrorig::pipeline
