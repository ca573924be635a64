// The shipped campaign files (scenes/campaigns/) read as their README says: the rate table's
// six mountings of 20 steps each (and the same steps thrice as short ones), three repeats, and
// the pendulum's XR and YR planes at three release angles, three repeats, on the IDG-500 and
// on the table's own IDG-300; and the Y gyro by rate steps and by whole turns.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "campaign_fixtures.hpp"
#include "gyrorig/campaign/campaign_file.hpp"

namespace gyrorig::campaign {
namespace {

TEST(CampaignExamples, TheRateTableCampaignHasSixMountingsOfTwentySteps) {
  const CampaignSpec spec =
      read_campaign_file(testing::shipped_scene("campaigns/rate_table_idg300.yaml"));
  ASSERT_EQ(spec.sessions.size(), 6u);
  std::set<sim::TableAxis> mountings;
  for (const auto& s : spec.sessions) {
    mountings.insert(s.mounting);
    EXPECT_EQ(s.repeats, 3u);
    ASSERT_EQ(s.loaded.table->steps.size(), 20u) << s.name;
    std::set<double> rates;
    for (const auto& step : s.loaded.table->steps) rates.insert(step.rate_dps);
    EXPECT_EQ(rates.size(), 20u) << s.name;
    EXPECT_EQ(*rates.begin(), -300.0);
    EXPECT_EQ(*rates.rbegin(), 300.0);
  }
  EXPECT_EQ(mountings.size(), 6u);
  EXPECT_EQ(spec.trials(), 18u);
}

// The correlation of a step's place in the trial with a figure of its rate.
double correlation_with_time(const std::vector<sim::RateStep>& steps, double (*f)(double)) {
  const double n = double(steps.size()), t_mean = (n - 1.0) / 2.0;
  double y_mean = 0.0;
  for (const auto& s : steps) y_mean += f(s.rate_dps) / n;
  double sty = 0.0, stt = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double dt = double(i) - t_mean, dy = f(steps[i].rate_dps) - y_mean;
    sty += dt * dy;
    stt += dt * dt;
    syy += dy * dy;
  }
  return sty / std::sqrt(stt * syy);
}

// The bias drift over a trial must follow neither |rate| (it would read as asymmetry and
// nonlinearity) nor the rate (as scale): steps rising in |rate|, the profile before,
// correlate 0.96 with time; the shipped order, the smallest and largest left in turn with
// each pair's signs flipped, correlates -0.1 and +0.05. 0.2 holds both and fails the rising.
TEST(CampaignExamples, TheRateTableStepsDoNotFollowTime) {
  for (const char* file : {"rate_table_idg300.yaml", "rate_table_idg300_short_dwells.yaml"}) {
    const CampaignSpec spec =
        read_campaign_file(testing::shipped_scene(std::string("campaigns/") + file));
    for (const auto& s : spec.sessions) {
      const auto& steps = s.loaded.table->steps;
      EXPECT_LT(std::abs(correlation_with_time(steps, [](double r) { return std::abs(r); })), 0.2)
          << file << " " << s.name;
      EXPECT_LT(std::abs(correlation_with_time(steps, [](double r) { return r; })), 0.2)
          << file << " " << s.name;
    }
  }
}

double trial_s(const std::vector<sim::RateStep>& steps) {
  double t = 0.0;
  for (const auto& s : steps) t += s.ramp_s + s.dwell_s;
  return t;
}

// The short dwells' campaign is the shipped one's in the same time on the table, as three
// passes of its 20 steps in their order, each a 1 s ramp and a 3 s dwell, so the two compare
// the pairs' number alone (docs/campaigns.md, "Asymmetry within 50 ppm").
TEST(CampaignExamples, TheShortDwellsAreTheSameStepsThriceInTheSameTime) {
  const CampaignSpec base =
      read_campaign_file(testing::shipped_scene("campaigns/rate_table_idg300.yaml"));
  const CampaignSpec fast =
      read_campaign_file(testing::shipped_scene("campaigns/rate_table_idg300_short_dwells.yaml"));
  ASSERT_EQ(fast.sessions.size(), base.sessions.size());
  EXPECT_EQ(fast.trials(), base.trials());
  for (std::size_t k = 0; k < base.sessions.size(); ++k) {
    const auto &a = base.sessions[k], &b = fast.sessions[k];
    EXPECT_EQ(b.mounting, a.mounting);
    EXPECT_EQ(b.repeats, a.repeats);
    const auto &sa = a.loaded.table->steps, &sb = b.loaded.table->steps;
    ASSERT_EQ(sb.size(), 3 * sa.size()) << b.name;
    for (std::size_t i = 0; i < sb.size(); ++i) {
      EXPECT_EQ(sb[i].rate_dps, sa[i % sa.size()].rate_dps) << b.name << " step " << i;
      EXPECT_EQ(sb[i].ramp_s, 1.0);
      EXPECT_EQ(sb[i].dwell_s, 3.0);
    }
    EXPECT_DOUBLE_EQ(trial_s(sb), trial_s(sa)) << b.name;
  }
}

TEST(CampaignExamples, ThePendulumCampaignsHaveBothPlanesAtThreeReleases) {
  for (const std::string board : {"idg500", "idg300"}) {
    const CampaignSpec spec =
        read_campaign_file(testing::shipped_scene("campaigns/pendulum_" + board + ".yaml"));
    ASSERT_EQ(spec.sessions.size(), 2u);
    EXPECT_EQ(std::filesystem::path(spec.sessions[0].scene).filename(),
              "paper_" + board + "_xr.yaml");
    EXPECT_EQ(std::filesystem::path(spec.sessions[1].scene).filename(), "paper_" + board + ".yaml");
    for (const auto& s : spec.sessions) {
      EXPECT_EQ(s.rig, Rig::kPendulum);
      EXPECT_EQ(s.release_deg, (std::vector<double>{-30.0, -40.0, -50.0}));
    }
    EXPECT_EQ(spec.trials(), 18u);
  }
}

// The two methods' campaign: the base's 12 steps up and down the Y axis, and 3 whole turns
// each way at 120 deg/s up and down, in position mode.
TEST(CampaignExamples, TheTurnsCampaignRunsBothMethodsOnTheYGyro) {
  const CampaignSpec spec =
      read_campaign_file(testing::shipped_scene("campaigns/rate_table_turns_idg300.yaml"));
  ASSERT_EQ(spec.sessions.size(), 4u);
  const std::vector<sim::TableAxis> mountings{sim::TableAxis::kY, sim::TableAxis::kMinusY,
                                              sim::TableAxis::kY, sim::TableAxis::kMinusY};
  for (std::size_t i = 0; i < 4; ++i) {
    const Session& s = spec.sessions[i];
    EXPECT_EQ(s.mounting, mountings[i]);
    EXPECT_EQ(s.repeats, 3u);
    EXPECT_EQ(s.position_mode(), i >= 2) << s.name;
    if (i < 2) {
      EXPECT_EQ(s.loaded.table->steps.size(), 12u);
    } else {
      EXPECT_TRUE(s.loaded.table->steps.empty());
      EXPECT_EQ(s.loaded.table->turns, 3);
      EXPECT_EQ(s.loaded.table->turn_rate_dps, 120.0);
      EXPECT_EQ(s.loaded.table->turn_ramp_s, 2.0);
    }
  }
  EXPECT_EQ(spec.trials(), 12u);
}

}  // namespace
}  // namespace gyrorig::campaign
