// gyrorig campaign end to end (app/cmd_campaign.cpp, campaign_stage.cpp, campaign_json.cpp,
// certificate_json.cpp, certificate_html.cpp, figures_campaign.cpp): a small campaign of two
// short mountings publishes its folder, the same bytes on one thread and two; bad input is
// refused with exit status 2 and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app_run_cli.hpp"
#include "campaign_fixtures.hpp"
#include "gyrorig/renders_gl/png.hpp"
#include "support/chromium.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_text;
using testing::TempDir;

TEST(AppCampaign, PublishesTheCertificateTheSameOnOneThreadAndTwo) {
  TempDir dir("app_campaign");
  const std::string file = testing::write_campaign(dir, testing::two_mountings());
  const fs::path one = dir.path() / "one", two = dir.path() / "two";
  const auto a =
      test::run_cli_captured({"campaign", file, "--out", one.string(), "--threads", "1"});
  ASSERT_EQ(a.status, 0) << a.err;
  const auto b =
      test::run_cli_captured({"campaign", file, "--out", two.string(), "--threads", "2"});
  ASSERT_EQ(b.status, 0) << b.err;
  for (const char* f : {"campaign.json", "certificate.json", "certificate.html",
                        "campaign_idg300_gyro_y.png", "manifest.json"}) {
    ASSERT_TRUE(fs::exists(one / f)) << f;
    EXPECT_EQ(read_text(one / f), read_text(two / f)) << f;
  }
  const json c = json::parse(read_text(one / "certificate.json"));
  EXPECT_EQ(c["format"], "gyrorig-certificate/1");
  const json& y = c["results"]["rate_table"]["idg300_gyro_y"];
  EXPECT_EQ(y["scale_factor_V_per_dps"]["estimates"], 4);
  EXPECT_EQ(y["scale_factor_V_per_dps"]["coverage_factor_k"], 2);
  EXPECT_NEAR(y["scale_factor_V_per_dps"]["value"].get<double>(), 0.0019, 2e-5);
  EXPECT_EQ(y["per_session"].size(), 2u);
  EXPECT_EQ(y["asymmetry_ppm"]["estimates"], 4);
  EXPECT_EQ(y["nonlinearity_ppm_fs"]["estimates"], 4);
  EXPECT_EQ(y["polynomial_degree"], 3);
  EXPECT_FALSE(c["results"]["rate_table"]["idg300_gyro_x"].contains("asymmetry_ppm"));
  // Mountings along y alone: a single-axis calibration, no matrix.
  EXPECT_EQ(c["results"]["misalignment"]["status"],
            "not determined: mountings along one axis only");
  EXPECT_EQ(c["results"]["g_sensitivity"]["status"],
            "not determined: mountings along one axis only");
  // The noise from each own-axis trial's first rest (5 s: three 1 s clusters and more).
  EXPECT_EQ(y["angle_random_walk_deg_per_rth"]["estimates"], 4);
  EXPECT_EQ(y["bias_instability_dps"]["estimates"], 4);
  EXPECT_TRUE(y["bias_instability_dps"].contains("upper_bound"));
  // Where it is only a bound, the truth is judged against it as a bound too: at or below
  // value + U (the 5 s rests' lowest point holds white noise, so the value reads high).
  const json& bi = c["against_truth"]["rate_table"]["idg300_gyro_y"]["bias_instability_dps"];
  ASSERT_EQ(bi.value("upper_bound", false), y["bias_instability_dps"]["upper_bound"].get<bool>());
  if (bi.value("upper_bound", false)) {
    EXPECT_EQ(bi["bound_holds"].get<bool>(),
              bi["as_built"].get<double>() <=
                  bi["value"].get<double>() + bi["expanded_uncertainty"].get<double>());
  }
  EXPECT_NE(c["results"]["noise"]["status"].get<std::string>().find("under rate_table"),
            std::string::npos);
  // The X gyro was never along the table: its slopes in both sessions are cross-axis terms.
  EXPECT_EQ(c["results"]["rate_table"]["idg300_gyro_x"]["cross_axis"].size(), 2u);
  const json& t = c["against_truth"]["rate_table"]["idg300_gyro_y"]["scale_factor_V_per_dps"];
  EXPECT_TRUE(t.contains("as_built"));
  EXPECT_TRUE(t.contains("interval_holds"));
  EXPECT_EQ(c["reference"]["rate_table"]["rate_stability_ppm"], 10.0);
  const json cj = json::parse(read_text(one / "campaign.json"));
  EXPECT_EQ(cj["trials"].size(), 4u);
  EXPECT_EQ(cj["campaign"]["text"], read_text(file));
  EXPECT_EQ(cj["trials"][0]["gyros"]["idg300_gyro_y"]["steps"].size(), 4u);
  const std::string html = read_text(one / "certificate.html");
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find("Against the truth"), std::string::npos);
  // The truth table has its rows (a loop over a temporary's items() once left it empty).
  EXPECT_NE(html.find(">cross-axis y_up<"), std::string::npos);
  EXPECT_NE(html.find(">scale_factor_V_per_dps<"), std::string::npos);
  EXPECT_NE(html.find(">asymmetry_ppm<"), std::string::npos);
  EXPECT_NE(html.find(">nonlinearity_ppm_fs<"), std::string::npos);
  EXPECT_NE(html.find(">angle_random_walk_deg_per_rth<"), std::string::npos);
  EXPECT_NE(html.find(">angle_random_walk_deg_per_rth, as logged<"), std::string::npos);
  // The gyro's ARW and what the 200 Hz, 12-bit logger records of it (about 1.6 times).
  const json& arw =
      c["against_truth"]["rate_table"]["idg300_gyro_y"]["angle_random_walk_deg_per_rth"];
  EXPECT_GT(arw["as_logged"].get<double>(), 1.4 * arw["as_built"].get<double>());
  EXPECT_TRUE(arw.contains("interval_holds_as_logged"));
  EXPECT_NE(html.find("angle random walk (°/√h)"), std::string::npos);
  if (bi.value("upper_bound", false)) {
    EXPECT_NE(html.find("; as the upper bound it is, "), std::string::npos);
  }
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
}

// A campaign of one rig says only that rig's method and, with no table, no table noise.
TEST(AppCampaign, APendulumCampaignsCertificateNamesThePendulumAlone) {
  TempDir dir("app_campaign_pendulum");
  const std::string file = testing::write_campaign(
      dir, "sessions:\n  - {name: yr, rig: pendulum, repeats: 1, scene: " +
               testing::shipped_scene("paper_idg300.yaml") +
               "}\ncalibrate: {zero_rate_scale: true, bootstrap_replicates: 50}\n");
  const fs::path out = dir.path() / "out";
  const auto r = test::run_cli_captured({"campaign", file, "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = json::parse(read_text(out / "certificate.json"));
  const json& p = c["procedure"];
  EXPECT_FALSE(p.contains("rate_table_method"));
  EXPECT_TRUE(p.contains("pendulum_method"));
  EXPECT_EQ(p["pendulum_calibrate"],
            (json{{"zero_rate_scale", true}, {"bootstrap_replicates", 50}}));
  EXPECT_EQ(c["results"]["noise"]["status"], "no table sessions");
  const std::string html = read_text(out / "certificate.html");
  EXPECT_EQ(html.find("Rate table: IEEE"), std::string::npos);
  EXPECT_NE(
      html.find("Pendulum calibration options: bootstrap_replicates = 50, zero_rate_scale = true."),
      std::string::npos);
}

// A table-only campaign names no pendulum method or options.
TEST(AppCampaign, ATableCampaignsCertificateNamesTheTableAlone) {
  TempDir dir("app_campaign_table");
  const std::string file = testing::write_campaign(dir, testing::two_mountings());
  const fs::path out = dir.path() / "out";
  const auto r = test::run_cli_captured({"campaign", file, "--out", out.string(), "--no-figures"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json p = json::parse(read_text(out / "certificate.json"))["procedure"];
  EXPECT_TRUE(p.contains("rate_table_method"));
  EXPECT_FALSE(p.contains("pendulum_method"));
  EXPECT_FALSE(p.contains("pendulum_calibrate"));
}

TEST(AppCampaign, RefusesBadInputWritingNothing) {
  TempDir dir("app_campaign_bad");
  const fs::path out = dir.path() / "out";
  const std::string dup = testing::write_campaign(
      dir, "sessions:\n  - {name: a, rig: rate_table}\n  - {name: a, rig: rate_table}\n",
      "dup.yaml");
  const auto r = test::run_cli_captured({"campaign", dup, "--out", out.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dup + ":7: sessions[1].name: 'a' is the name of an earlier session"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  const std::string matrix =
      testing::write_campaign(dir,
                              "sessions:\n  - {name: a, rig: rate_table, mounting: z}\n"
                              "  - {name: b, rig: rate_table, mounting: y}\n",
                              "matrix.yaml");
  const auto m = test::run_cli_captured({"campaign", matrix, "--out", out.string()});
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("the board's x axis is unobservable"), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(out));
  const auto s = test::run_cli_captured({"campaign", dup, "--out", out.string(), "--seed", "-1"});
  EXPECT_EQ(s.status, 2);
}

// Position-mode sessions: the position method named in the procedure, its scale in the
// results and against its truth, in both files; a campaign of turns alone runs too.
TEST(AppCampaign, ThePositionMethodsRowsInTheCertificate) {
  TempDir dir("app_campaign_turns");
  const std::string file = testing::write_campaign(dir, testing::steps_and_turns());
  const fs::path out = dir.path() / "out";
  const auto r = test::run_cli_captured({"campaign", file, "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = json::parse(read_text(out / "certificate.json"));
  EXPECT_TRUE(c["procedure"].contains("rate_table_position_method"));
  EXPECT_EQ(c["procedure"]["sessions"][1]["turns"], 2);
  EXPECT_EQ(c["procedure"]["sessions"][1]["turn_rate_dps"], 120.0);
  const json& y = c["results"]["rate_table"]["idg300_gyro_y"];
  ASSERT_TRUE(y.contains("position_scale_V_per_dps"));
  EXPECT_EQ(y["position_scale_V_per_dps"]["estimates"], 4);
  EXPECT_EQ(y["position_scale_V_per_dps"]["sessions"], (json{"y_turns", "y_turns_down"}));
  const json& t = c["against_truth"]["rate_table"]["idg300_gyro_y"]["position_scale_V_per_dps"];
  EXPECT_EQ(t["value"], y["position_scale_V_per_dps"]["value"]);
  EXPECT_GT(t["as_built"].get<double>(), 0.0);
  const std::string html = read_text(out / "certificate.html");
  EXPECT_NE(html.find("position method&#39;s scale factor"), std::string::npos);
  EXPECT_NE(html.find("2 turns each way at ±120"), std::string::npos);
  EXPECT_NE(html.find("position_scale_V_per_dps</td>"), std::string::npos);
  // The position method's own figure: both sessions' points (blue, red) and the as-built
  // scale's line (green) drawn; listed in the certificate, so embedded in its page.
  const std::string position_png = "campaign_idg300_gyro_y_position.png";
  EXPECT_NE(std::find(c["figures"].begin(), c["figures"].end(), position_png), c["figures"].end());
  const auto png = renders::read_png(out / position_png);
  EXPECT_GT(testing::pixels_of(png, 31, 119, 180), 100u);
  EXPECT_GT(testing::pixels_of(png, 214, 39, 40), 100u);
  EXPECT_GT(testing::pixels_of(png, 44, 160, 44), 300u);

  const std::string alone = testing::write_campaign(
      dir, "sessions:\n  - {name: t, rig: rate_table, mounting: y, turns: 2, turn_ramp_s: 1}\n",
      "alone.yaml");
  const fs::path out2 = dir.path() / "out2";
  const auto a = test::run_cli_captured({"campaign", alone, "--out", out2.string()});
  ASSERT_EQ(a.status, 0) << a.err;
  const json c2 = json::parse(read_text(out2 / "certificate.json"));
  const json& y2 = c2["results"]["rate_table"]["idg300_gyro_y"];
  EXPECT_TRUE(y2.contains("position_scale_V_per_dps"));
  EXPECT_FALSE(y2.contains("scale_factor_V_per_dps"));
  EXPECT_FALSE(c2["procedure"].contains("rate_table_method"));  // no rate steps run
  EXPECT_TRUE(c2["procedure"].contains("rate_table_position_method"));
  EXPECT_NE(read_text(out2 / "certificate.html").find("Rate table, position mode: "),
            std::string::npos);
  // Turns alone: no step figure to draw, the position figure all the same.
  EXPECT_FALSE(fs::exists(out2 / "campaign_idg300_gyro_y.png"));
  EXPECT_EQ(c2["figures"], json::array({position_png}));
}

}  // namespace
}  // namespace gyrorig::app
