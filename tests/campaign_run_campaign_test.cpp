// A campaign's trials (campaign/src/run_campaign.cpp): their order and seeds, the same
// outcomes on one thread and two, each gyro's fit and truth on the table, and the own-axis
// gyro's figures beyond the line in its own rate sign.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "campaign_fixtures.hpp"
#include "gyrorig/campaign/combine.hpp"
#include "gyrorig/campaign/run_campaign.hpp"
#include "gyrorig/pipeline/trial.hpp"
#include "gyrorig/sensors/sensors.hpp"

namespace gyrorig::campaign {
namespace {

using testing::TempDir;

TEST(RunCampaign, TrialsAreSeededByIndexAndAgreeOnOneThreadAndTwo) {
  TempDir dir("campaign_run");
  const CampaignSpec spec =
      read_campaign_file(testing::write_campaign(dir, testing::two_mountings()));
  const auto ids = campaign_trials(spec);
  ASSERT_EQ(ids.size(), 4u);
  EXPECT_EQ(ids[3].session, 1u);
  EXPECT_EQ(ids[3].repeat, 1u);
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = run_campaign(spec, one), b = run_campaign(spec, two);
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].seeds.sensors, batch::case_seeds(7, k).sensors);
    ASSERT_EQ(a[k].table.size(), b[k].table.size());
    for (std::size_t g = 0; g < a[k].table.size(); ++g) {
      EXPECT_EQ(a[k].table[g].fit.scale_V_per_dps.value, b[k].table[g].fit.scale_V_per_dps.value);
      EXPECT_EQ(a[k].table[g].fit.bias_V.value, b[k].table[g].fit.bias_V.value);
    }
  }
  // The repeats draw their own noise and table error: they differ.
  EXPECT_NE(a[0].table[1].fit.scale_V_per_dps.value, a[1].table[1].fit.scale_V_per_dps.value);
  // Position-mode trials too agree on one thread and two.
  const CampaignSpec turns =
      read_campaign_file(testing::write_campaign(dir, testing::steps_and_turns(), "t.yaml"));
  const auto c = run_campaign(turns, one), d = run_campaign(turns, two);
  ASSERT_EQ(c.size(), 6u);
  for (std::size_t k = 2; k < c.size(); ++k) {
    ASSERT_TRUE(c[k].turns && d[k].turns);
    EXPECT_TRUE(c[k].table.empty());
    EXPECT_EQ(c[k].turns->fit.scale_V_per_dps.value, d[k].turns->fit.scale_V_per_dps.value);
    EXPECT_EQ(c[k].turns->fit.integral_Vs, d[k].turns->fit.integral_Vs);
  }
}

// The file's `calibrate:` reaches every pendulum trial: its Kc per method is the one
// pipeline::run_trial gives the session's scene with the same seeds and options (an
// independent route through the scene), and with `zero_rate_scale: false` the line's slope,
// which sits above the scale at zero rate (the default) by the IDG-300's cubic bend (about
// 0.15 % on a 40 deg swing; docs/calibrate.md, "The cubic bend").
TEST(RunCampaign, ThePendulumsCalibrateOptionsReachItsTrials) {
  TempDir dir("campaign_calibrate");
  const std::string session = "sessions:\n  - {name: yr, rig: pendulum, repeats: 1, scene: " +
                              testing::shipped_scene("paper_idg300.yaml") + "}\n";
  const CampaignSpec with = read_campaign_file(testing::write_campaign(
      dir, session + "calibrate: {zero_rate_scale: true, bootstrap_replicates: 50}\n", "z.yaml"));
  const CampaignSpec without = read_campaign_file(testing::write_campaign(
      dir, session + "calibrate: {zero_rate_scale: false, bootstrap_replicates: 50}\n", "l.yaml"));
  RunOptions one;
  one.threads = 1;
  const auto a = run_campaign(with, one), b = run_campaign(without, one);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_TRUE(a[0].pendulum && b[0].pendulum);
  pipeline::TrialOptions o;
  o.calibration.zero_rate_scale = true;
  o.calibration.bootstrap_replicates = 50;
  o.calibration.seed = a[0].seeds.calibration;
  const scene::Scene sc =
      session_scene(with.sessions[0], 0, {"seed=" + std::to_string(a[0].seeds.sensors)});
  const auto direct = pipeline::run_trial(sc, o).comparison;
  ASSERT_TRUE(direct);
  const auto* ls = a[0].pendulum->channels.at(0).method("least_squares");
  const auto* line = b[0].pendulum->channels.at(0).method("least_squares");
  ASSERT_TRUE(ls && line);
  EXPECT_EQ(ls->scale_V_per_dps, direct->channels.at(0).method("least_squares")->scale_V_per_dps);
  const double shift = line->scale_V_per_dps / ls->scale_V_per_dps - 1.0;
  EXPECT_GT(shift, 0.0005);
  EXPECT_LT(shift, 0.003);
}

TEST(RunCampaign, EveryLoggedGyroIsFittedAndTheMountingsSignIsTheTruths) {
  TempDir dir("campaign_fits");
  const CampaignSpec spec =
      read_campaign_file(testing::write_campaign(dir, testing::two_mountings()));
  const TrialOutcome up = run_campaign_trial(spec, campaign_trials(spec)[0]);
  const TrialOutcome down = run_campaign_trial(spec, campaign_trials(spec)[2]);
  ASSERT_EQ(up.table.size(), 2u);  // the IDG-300's x and y
  EXPECT_EQ(up.table[1].channel, "idg300_gyro_y");
  EXPECT_EQ(up.table[1].axis, 1);
  // Up the axis the Y gyro reads +K, down it -K; both near the as-built 1.9 mV/(deg/s).
  EXPECT_NEAR(up.table[1].fit.scale_V_per_dps.value, 0.0019, 2e-5);
  EXPECT_NEAR(down.table[1].fit.scale_V_per_dps.value, -0.0019, 2e-5);
  EXPECT_GT(up.table[1].truth_line_scale_V_per_dps, 0.0);
  EXPECT_LT(down.table[1].truth_line_scale_V_per_dps, 0.0);
  EXPECT_NEAR(up.table[1].truth_line_scale_V_per_dps, -down.table[1].truth_line_scale_V_per_dps,
              1e-12);
  // The X gyro sees the table's rate through the chip's misalignment only.
  EXPECT_LT(std::abs(up.table[0].fit.scale_V_per_dps.value), 1e-4);
  // Only the gyro along the table's axis has the figures beyond the line, in its own sign:
  // the scale at zero rate positive down the axis as up it.
  EXPECT_FALSE(up.table[0].figures);
  ASSERT_TRUE(up.table[1].figures && down.table[1].figures && up.table[1].truth_figures);
  EXPECT_NEAR(up.table[1].figures->zero_rate_scale_V_per_dps.value, 0.0019, 2e-5);
  EXPECT_NEAR(down.table[1].figures->zero_rate_scale_V_per_dps.value, 0.0019, 2e-5);
  EXPECT_GT(up.table[1].truth_figures->nonlinearity_ppm_fs, 100.0);  // the preset's cubic
  EXPECT_NEAR(down.table[1].truth_figures->zero_rate_scale_V_per_dps,
              up.table[1].truth_figures->zero_rate_scale_V_per_dps, 1e-12);
}

// The combined asymmetry and nonlinearity against their as-built truth over five campaign
// seeds of the two short mountings (4 trials each): the expanded intervals should hold the truth
// about 95 % of the time, so each must on at least four of the five (a miss on two or more
// has about a 2 % chance for an honest interval; the seeds are fixed, so the test is
// deterministic, and a bias that the intervals do not cover fails it).
TEST(RunCampaign, TheCombinedAsymmetryAndNonlinearityHoldTheirTruth) {
  TempDir dir("campaign_figures");
  CampaignSpec spec = read_campaign_file(testing::write_campaign(dir, testing::two_mountings()));
  int asymmetry_held = 0, nonlinearity_held = 0, scale_held = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    spec.seed = seed;
    const CampaignFigures f = combine_campaign(spec, run_campaign(spec));
    const TableFigures& y = f.table.at(1).combined;
    ASSERT_EQ(y.asymmetry_ppm.count, 4u);
    const auto held = [](const Combined& c, double truth) {
      return std::abs(c.value - truth) <= c.expanded();
    };
    asymmetry_held += held(y.asymmetry_ppm, y.truth_asymmetry_ppm);
    nonlinearity_held += held(y.nonlinearity_ppm_fs, y.truth_nonlinearity_ppm_fs);
    scale_held += held(y.zero_rate_scale_V_per_dps, y.truth_zero_rate_scale_V_per_dps);
  }
  EXPECT_GE(asymmetry_held, 4);
  EXPECT_GE(nonlinearity_held, 4);
  EXPECT_GE(scale_held, 4);
}

// Six short mountings give the matrix: each channel's misalignment toward the other axes and
// its g-sensitivity where both signs are mounted, against the as-built values within their
// expanded intervals, the angles' with the table's wobble in them (the fixture's seed 7 put the
// y gyro toward z 0.015 degrees off against a fit-only U of 0.009: the platter's 0.02 degree
// wobble), and the 0.05 degree target.
TEST(RunCampaign, SixMountingsGiveTheMisalignmentAgainstItsTruth) {
  TempDir dir("campaign_six");
  const CampaignSpec spec =
      read_campaign_file(testing::write_campaign(dir, testing::six_mountings()));
  const CampaignFigures f = combine_campaign(spec, run_campaign(spec));
  const MisalignmentFigures& m = f.misalignment;
  ASSERT_TRUE(m.not_determined.empty()) << m.not_determined;
  ASSERT_EQ(m.channels.size(), 2u);
  for (std::size_t i = 0; i < m.channels.size(); ++i) {
    const calib::ChannelMisalignment& c = m.channels[i];
    for (int j = 0; j < 3; ++j) {
      if (j == c.own_axis) continue;
      const double truth_deg = std::atan(m.truth_T_row[i](j)) * 57.29577951308232;
      const calib::Estimate& a = c.misalignment_deg[std::size_t(j)];
      EXPECT_LE(std::abs(a.value - truth_deg), 2.0 * a.std_error) << c.name << " toward " << j;
      EXPECT_LT(std::abs(a.value - truth_deg), 0.05) << c.name << " toward " << j;
    }
    for (int u = 0; u < 3; ++u) {
      const auto& g = c.g_sensitivity_dps_per_g[std::size_t(u)];
      ASSERT_TRUE(g);  // all three axes mounted both ways
      const double truth = m.truth_g_sensitivity_dps_per_g[i][std::size_t(u)];
      EXPECT_LE(std::abs(g->value - truth), 2.0 * g->std_error) << c.name << " g along " << u;
    }
  }
}

// The position method on a table whose rate is off by 2000 ppm rms (slow, seeded): the same
// seeds on a table without rate error give the gyro the same noise, so the change of each
// trial's scale is what the rate error does to it. The rate-step line moves by hundreds of
// ppm (the 3 s windows average the slow error only partly: 316 to 3898 ppm over five seeds
// measured), the integral over whole turns barely (at most 38 ppm over the same five seeds:
// what the moves' changed timing does to the drifting bias), and the combined position scale
// keeps its truth within its expanded interval. Were the position scale made from the steps, it
// would move with the line and fail the second bound by a factor of five at least.
TEST(RunCampaign, ThePositionMethodIsFreeOfTheTablesRateError) {
  TempDir dir("campaign_turns");
  const auto scene_with = [&](double ppm) {
    std::ifstream in(testing::shipped_scene("rate_table_idg300.yaml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string key = "rate_stability_ppm: 10 ";
    const auto at = text.find(key);
    EXPECT_NE(at, std::string::npos);
    text.replace(at, key.size(), fmt::format("rate_stability_ppm: {:g} ", ppm));
    const auto path = dir.path() / fmt::format("table_{:g}.yaml", ppm);
    std::ofstream(path) << text;
    return path.string();
  };
  const auto run = [&](double ppm) {
    CampaignSpec spec = read_campaign_file(
        testing::write_campaign(dir, testing::steps_and_turns(), fmt::format("c{:g}.yaml", ppm)));
    // The sessions' scene is the base: swap in the table with this rate stability.
    for (auto& s : spec.sessions) s.scene = scene_with(ppm);
    return run_campaign(spec);
  };
  const std::vector<TrialOutcome> still = run(0.0), drifting = run(2000.0);
  double line_shift = 0.0, turns_shift = 0.0;
  for (std::size_t i = 0; i < still.size(); ++i) {
    if (still[i].turns) {
      turns_shift = std::max(turns_shift, std::abs(drifting[i].turns->own_scale_V_per_dps /
                                                       still[i].turns->own_scale_V_per_dps -
                                                   1.0));
    } else {
      const auto& a = still[i].table.at(1).fit.scale_V_per_dps.value;
      const auto& b = drifting[i].table.at(1).fit.scale_V_per_dps.value;
      line_shift += std::abs(b / a - 1.0) / 2.0;  // the two repeats' mean
    }
  }
  EXPECT_GT(line_shift, 300e-6);
  EXPECT_LT(turns_shift, 60e-6);
  TempDir again("campaign_turns_spec");
  CampaignSpec spec =
      read_campaign_file(testing::write_campaign(again, testing::steps_and_turns()));
  for (auto& s : spec.sessions) s.scene = scene_with(2000.0);
  const CampaignFigures f = combine_campaign(spec, drifting);
  const GyroFigures& y = f.table.at(1);
  EXPECT_EQ(y.channel, "idg300_gyro_y");
  EXPECT_EQ(y.position_scale_V_per_dps.count, 4u);
  EXPECT_EQ(y.position_sessions, (std::vector<std::size_t>{1, 2}));
  EXPECT_LE(std::abs(y.position_scale_V_per_dps.value - y.truth_position_scale_V_per_dps),
            y.position_scale_V_per_dps.expanded());
  // The rate-step figures come from the step session's two trials only.
  EXPECT_EQ(y.combined.trials.size(), 2u);
  EXPECT_EQ(y.combined.asymmetry_ppm.count, 2u);
  // The combined figures, against the same campaign on the still table: the line moves, the
  // position scale stays. The interval alone would not tell: on this seed the line's 700 ppm
  // shift happens to land it within the position scale's interval of its own truth.
  const GyroFigures& y0 = combine_campaign(spec, still).table.at(1);
  const auto moved = [](const Combined& a, const Combined& b) {
    return std::abs(a.value / b.value - 1.0);
  };
  EXPECT_GT(moved(y.combined.scale_V_per_dps, y0.combined.scale_V_per_dps), 300e-6);
  EXPECT_LT(moved(y.position_scale_V_per_dps, y0.position_scale_V_per_dps), 60e-6);
}

}  // namespace
}  // namespace gyrorig::campaign
