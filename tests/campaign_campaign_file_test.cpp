// The campaign file (campaign/src/campaign_file.cpp, session_checks.cpp): what it reads, and
// every refusal naming the file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "campaign_fixtures.hpp"
#include "gyrorig/campaign/campaign_file.hpp"
#include "support/scene_error_of.hpp"

namespace gyrorig::campaign {
namespace {

using testing::scene_error_of;
using testing::TempDir;
using testing::write_campaign;

std::string refusal(const TempDir& dir, const std::string& body) {
  const std::string path = write_campaign(dir, body);
  return scene_error_of([&] { read_campaign_file(path); });
}

TEST(CampaignFile, ReadsSessionsWithTheirDefaultsAndScenes) {
  TempDir dir("campaign_file");
  const std::string path = write_campaign(
      dir, testing::two_mountings() +
               "  - {name: z_up, rig: rate_table, mounting: z, repeats: 1}\n"
               "  - {name: yr, rig: pendulum, scene: " +
               testing::shipped_scene("paper_idg300.yaml") + ", release_deg: [-30, -40]}\n" +
               "  - {name: x_up, rig: rate_table, mounting: x, repeats: 3}\n");
  const CampaignSpec spec = read_campaign_file(path);
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.seed, 7u);
  ASSERT_EQ(spec.sessions.size(), 5u);
  EXPECT_EQ(spec.sessions[1].mounting, sim::TableAxis::kMinusY);
  EXPECT_EQ(spec.sessions[1].loaded.table->sensitive_axis, sim::TableAxis::kMinusY);
  EXPECT_EQ(spec.sessions[1].loaded.table->steps.size(), 4u);
  EXPECT_EQ(spec.sessions[1].repeats, 2u);  // the file's default
  EXPECT_EQ(spec.sessions[1].line, 7);
  // The cross-axis mounting about the axis the IDG-300 logs no gyro for runs in a campaign.
  EXPECT_EQ(spec.sessions[2].loaded.table->sensitive_axis, sim::TableAxis::kZ);
  EXPECT_EQ(spec.sessions[2].loaded.table->steps.size(), 12u);  // the base's steps
  EXPECT_FALSE(spec.sessions[3].loaded.table);
  EXPECT_EQ(spec.sessions[3].release_deg, (std::vector<double>{-30.0, -40.0}));
  EXPECT_EQ(spec.trials(), 2u + 2u + 1u + 4u + 3u);
  EXPECT_EQ(session_scene(spec.sessions[3], 1).trial.release_deg, -40.0);
}

TEST(CampaignFile, RefusesBadKeysNamesAndCounts) {
  TempDir dir("campaign_refusals");
  const std::string file = (dir.path() / "c.yaml").string();
  EXPECT_EQ(refusal(dir, "bogus: 1\n" + testing::two_mountings()),
            file +
                ":5: bogus: unknown key (expected one of: base, calibrate, campaign, repeats, "
                "seed, sessions)");
  EXPECT_EQ(refusal(dir, "sessions: []\n"),
            file + ":5: sessions: expected a non-empty list of sessions");
  EXPECT_NE(refusal(dir,
                    "sessions:\n  - {name: a, rig: rate_table}\n  - {name: a, rig: "
                    "rate_table}\n")
                .find(file + ":7: sessions[1].name: 'a' is the name of an earlier session"),
            std::string::npos);
  EXPECT_NE(refusal(dir, "sessions:\n  - {name: ../up, rig: rate_table}\n")
                .find(file + ":6: sessions[0].name: '../up'"),
            std::string::npos);
  EXPECT_EQ(refusal(dir, "sessions:\n  - {name: a, rig: rate_table, repeats: 0}\n"),
            file + ":6: sessions[0].repeats: must be between 1 and 100, got 0");
  EXPECT_EQ(refusal(dir, "sessions:\n  - {name: a, rig: rate_table, repeats: 101}\n"),
            file + ":6: sessions[0].repeats: must be between 1 and 100, got 101");
  EXPECT_EQ(refusal(dir, "sessions:\n  - {name: a, rig: rate_table, mounting: +y}\n"),
            file + ":6: sessions[0].mounting: '+y' is not a mounting (x, y, z, -x, -y or -z)");
  EXPECT_EQ(refusal(dir, "sessions:\n  - {name: a, rig: rate_table, wobble: 1}\n"),
            file +
                ":6: sessions[0].wobble: unknown key (expected one of: mounting, name, "
                "release_deg, repeats, rig, scene, steps, turn_ramp_s, turn_rate_dps, turns)");
  EXPECT_NE(refusal(dir, "sessions:\n  - {name: a, rig: rate_table, steps: [{rate_dps: .nan}]}\n")
                .find(file + ":6: sessions[0].steps[0].rate_dps: must be a finite number"),
            std::string::npos);
  std::string many = "sessions:\n";
  for (int i = 0; i < 101; ++i) many += "  - {name: s" + std::to_string(i) + ", rig: rate_table}\n";
  EXPECT_EQ(refusal(dir, many), file + ":6: sessions: 101 sessions; at most 100");
  // Six pendulum sessions of 20 release angles and 100 repeats: 12000 trials.
  std::string releases = "-30";
  for (int i = 1; i < 20; ++i) releases += ", -30";
  std::string trials = "sessions:\n";
  for (int i = 0; i < 6; ++i) {
    trials += "  - {name: p" + std::to_string(i) + ", rig: pendulum, repeats: 100, scene: " +
              testing::shipped_scene("paper_idg300.yaml") + ", release_deg: [" + releases + "]}\n";
  }
  EXPECT_EQ(refusal(dir, trials),
            file +
                ":6: sessions: 12000 trials (sessions x repeats x release angles); at most "
                "10000");
  EXPECT_NE(refusal(dir, "sessions:\n  - {name: a, rig: rate_table, release_deg: [-30]}\n")
                .find(file + ":6: sessions[0].release_deg: is a key of the pendulum's"),
            std::string::npos);
}

// `calibrate:` takes a sweep's calibration option names for the pendulum sessions.
TEST(CampaignFile, ReadsThePendulumsCalibrateOptionsAndRefusesBadOnes) {
  TempDir dir("campaign_calibrate");
  const std::string file = (dir.path() / "c.yaml").string();
  const std::string pendulum = "sessions:\n  - {name: yr, rig: pendulum, scene: " +
                               testing::shipped_scene("paper_idg300.yaml") + "}\n";
  const CampaignSpec spec = read_campaign_file(
      write_campaign(dir, pendulum + "calibrate: {cutoff_Hz: 3, zero_rate_scale: true}\n"));
  EXPECT_TRUE(spec.calibration.zero_rate_scale);
  EXPECT_EQ(spec.calibration.cutoff_Hz, 3.0);
  ASSERT_EQ(spec.calibrate_given.size(), 2u);
  EXPECT_EQ(spec.calibrate_given[0], (std::pair<std::string, std::string>{"cutoff_Hz", "3"}));
  // Without the block every option is calib's default: the scale at zero rate.
  EXPECT_TRUE(read_campaign_file(write_campaign(dir, pendulum)).calibration.zero_rate_scale);
  EXPECT_FALSE(
      read_campaign_file(write_campaign(dir, pendulum + "calibrate: {zero_rate_scale: false}\n"))
          .calibration.zero_rate_scale);
  EXPECT_NE(refusal(dir, pendulum + "calibrate: {zero_rate: true}\n")
                .find(file + ":7: calibrate.zero_rate: unknown key (expected one of: "),
            std::string::npos);
  EXPECT_EQ(refusal(dir, pendulum + "calibrate: {zero_rate_scale: maybe}\n"),
            file + ":7: calibrate.zero_rate_scale: expected true or false, got 'maybe'");
  EXPECT_NE(refusal(dir, pendulum + "calibrate: {zero_rate_scale: }\n").find(file + ":7:"),
            std::string::npos);
  EXPECT_NE(refusal(dir, pendulum + "calibrate: {cutoff_Hz: .nan}\n")
                .find(file + ":7: calibrate.cutoff_Hz: expected a finite number"),
            std::string::npos);
  EXPECT_NE(refusal(dir, pendulum + "calibrate: [1]\n").find(file + ":7: calibrate:"),
            std::string::npos);
  EXPECT_EQ(refusal(dir, testing::two_mountings() + "calibrate: {zero_rate_scale: true}\n"),
            file +
                ":8: calibrate: the options are the pendulum's estimators'; this campaign has "
                "no pendulum session");
}

TEST(CampaignFile, RefusesARigTheSceneCannotBeAndStepsTooShort) {
  TempDir dir("campaign_rig");
  const std::string file = (dir.path() / "c.yaml").string();
  EXPECT_NE(refusal(dir, "sessions:\n  - {name: a, rig: pendulum}\n")
                .find(file + ":6: sessions[0].rig: the scene " +
                      testing::shipped_scene("rate_table_idg300.yaml") +
                      " is a rate table, not a pendulum"),
            std::string::npos);
  EXPECT_NE(refusal(dir, "sessions:\n  - {name: a, rig: rate_table, scene: " +
                             testing::shipped_scene("paper_idg300.yaml") + "}\n")
                .find("sessions[0].rig: the scene"),
            std::string::npos);
  EXPECT_EQ(refusal(dir,
                    "sessions:\n  - {name: a, rig: rate_table, steps:\n"
                    "      [{rate_dps: 10}, {rate_dps: -10, dwell_s: 2}]}\n"),
            file +
                ":7: sessions[0].steps[1].dwell_s: 2 s is too short for the step's stable "
                "window: the scene drops rig.settle_s = 1 s at each end of a dwell, so it "
                "must be above 2 s");
  EXPECT_EQ(refusal(dir, "sessions:\n  - {name: a, rig: carousel}\n"),
            file + ":6: sessions[0].rig: 'carousel' is not a rig (rate_table or pendulum)");
}

TEST(CampaignFile, MountingsMustDetermineTheMatrixOrKeepToOneAxis) {
  TempDir dir("campaign_matrix");
  const std::string file = (dir.path() / "c.yaml").string();
  EXPECT_EQ(refusal(dir,
                    "sessions:\n  - {name: a, rig: rate_table, mounting: x}\n"
                    "  - {name: b, rig: rate_table, mounting: -y}\n"),
            file +
                ":6: sessions: the table's mountings turn the board about its x and y axes "
                "only, so the misalignment matrix cannot be determined: the board's z axis "
                "is unobservable (no session has it along the table's axis); add a session "
                "with mounting z or -z, or keep to one axis (either sign)");
  // One axis, both signs: a single-axis campaign.
  EXPECT_EQ(read_campaign_file(write_campaign(dir, testing::two_mountings())).sessions.size(), 2u);
}

TEST(CampaignFile, PositionModeSessionsTurnTheirKeysIntoTheScenes) {
  TempDir dir("campaign_turns");
  const CampaignSpec spec = read_campaign_file(write_campaign(dir, testing::steps_and_turns()));
  ASSERT_EQ(spec.sessions.size(), 3u);
  EXPECT_FALSE(spec.sessions[0].position_mode());
  const Session& t = spec.sessions[2];
  EXPECT_TRUE(t.position_mode());
  EXPECT_EQ(t.overrides(),
            (std::vector<std::string>{"rig.sensitive_axis=-y", "rig.steps=[]", "rig.turns=2",
                                      "rig.turn_rate_dps=120", "rig.turn_ramp_s=1"}));
  // The base scene's steps are gone: the loaded scene is in position mode.
  EXPECT_TRUE(t.loaded.table->steps.empty());
  EXPECT_EQ(t.loaded.table->turns, 2);
  EXPECT_EQ(t.loaded.table->turn_rate_dps, 120.0);
  EXPECT_EQ(t.loaded.table->turn_ramp_s, 1.0);
  EXPECT_EQ(t.loaded.table->sensitive_axis, sim::TableAxis::kMinusY);
  // Position-mode sessions do not count toward the matrix's mountings: x in turns beside y
  // in steps is not refused as an x-and-y-only campaign.
  EXPECT_NO_THROW(read_campaign_file(write_campaign(
      dir, testing::two_mountings() + "  - {name: x_turns, rig: rate_table, mounting: x, "
                                      "turns: 3}\n")));
}

TEST(CampaignFile, RefusesBadPositionModeKeys) {
  TempDir dir("campaign_turn_refusals");
  const std::string file = (dir.path() / "c.yaml").string();
  const auto session = [](const std::string& keys) {
    return "sessions:\n  - {name: a, rig: rate_table, " + keys + "}\n";
  };
  EXPECT_EQ(refusal(dir, session("turns: 2, steps: [{rate_dps: 10}, {rate_dps: -10}]")),
            file +
                ":6: sessions[0].turns: give either steps (rate mode) or turns (position "
                "mode), not both");
  EXPECT_EQ(refusal(dir, session("turns: 0")),
            file + ":6: sessions[0].turns: must be between 1 and 100, got 0");
  EXPECT_EQ(refusal(dir, session("turns: 101")),
            file + ":6: sessions[0].turns: must be between 1 and 100, got 101");
  EXPECT_NE(refusal(dir, session("turns: 1.5")).find(file + ":6: sessions[0].turns: "),
            std::string::npos);
  EXPECT_EQ(refusal(dir, session("turns: 2, turn_rate_dps: -60")),
            file + ":6: sessions[0].turn_rate_dps: must be above 0 and at most 5000");
  EXPECT_EQ(refusal(dir, session("turns: 2, turn_ramp_s: 0")),
            file + ":6: sessions[0].turn_ramp_s: must be above 0 and at most 600");
  EXPECT_NE(refusal(dir, session("turns: 2, turn_rate_dps: .nan")).find("turn_rate_dps"),
            std::string::npos);
  EXPECT_EQ(refusal(dir, session("turn_rate_dps: 60")),
            file +
                ":6: sessions[0].turn_rate_dps: is a key of position mode; give the session "
                "`turns` (whole turns each way)");
  EXPECT_EQ(refusal(dir, session("turns: 1, turn_rate_dps: 400, turn_ramp_s: 2")),
            file +
                ":6: sessions[0].turns: 1 turns (360°) are no longer than their two ramps "
                "cover (800° at turn_rate_dps 400 and turn_ramp_s 2): give more turns or a "
                "shorter ramp");
  EXPECT_EQ(refusal(dir, "sessions:\n  - {name: p, rig: pendulum, scene: " +
                             testing::shipped_scene("paper_idg300.yaml") + ", turns: 2}\n"),
            file +
                ":6: sessions[0].turns: is a key of the rate table's sessions; a pendulum's "
                "mounting is its scene's (rig.imu), give that scene with `scene:`");
}

}  // namespace
}  // namespace gyrorig::campaign
