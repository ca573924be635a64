// design.json and design.csv from a result built by hand: every key and column in place,
// numbers as their shortest exact text, and no NaN in the JSON.
#include "gyrorig/design/report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace gyrorig::design {
namespace {

DesignResult made_result() {
  DesignResult r;
  r.spec.name = "t";
  r.spec.seed = 3;
  r.spec.channel = "idg300_gyro_y";
  Variable v;
  v.key = "sensors.pot_static.trials";
  v.kind = VariableKind::kStepped;
  v.min = 3;
  v.max = 12;
  v.step = 1;
  r.spec.variables = {v};
  Constraint c;
  c.quantity = Quantity::kTimeOnRigS;
  c.max = 300.0;
  r.spec.constraints = {c};
  r.spec.global.name = "GN_DIRECT_L";
  r.spec.local.name = "LN_BOBYQA";
  for (std::size_t i = 0; i < 2; ++i) {
    Evaluation e;
    e.index = i;
    e.phase = i == 0 ? "global" : "base";
    e.ok = true;
    e.feasible = true;
    e.x = i == 0 ? std::vector<double>{12} : std::vector<double>{};
    e.values = i == 0 ? std::vector<std::string>{"12"} : std::vector<std::string>{};
    e.q.fill(0.5);
    e.q[static_cast<std::size_t>(Quantity::kCombinedUncertaintyPct)] = i == 0 ? 0.1 : 0.2;
    e.objective = e.q[0];
    e.margins = {10.0};
    e.budget.dominant = "reference_scale";
    e.budget.kc_V_per_dps = 0.002;
    calib::BudgetLine l;
    l.source = "reference_scale";
    l.contribution_V_per_dps = 0.000002;
    e.budget.lines = {l};
    r.evaluations.push_back(e);
  }
  r.optimum = 0;
  r.sensitivity = {std::nan("")};
  Confirmation best;
  best.evaluation = 0;
  best.predicted_sd_pct = 0.1;
  best.predicted_rms_pct = 0.1;
  best.measured.seeds = 10;
  best.measured.ok = 10;
  best.measured.sd_pct = 0.08;
  best.measured.rms_pct = 0.1;
  r.confirmed = {best};
  r.base = best;
  r.base.evaluation = 1;
  r.base.measured.rms_pct = 0.3;
  return r;
}

TEST(DesignReport, DesignJsonHoldsTheOptimumAndTheBase) {
  const auto j = nlohmann::json::parse(design_json(made_result()));
  EXPECT_EQ(j["format"], "gyrorig-design/1");
  const auto& o = j["optimum"];
  EXPECT_EQ(o["variables"]["sensors.pot_static.trials"], "12");
  EXPECT_EQ(o["predicted"]["sd_pct"], 0.1);
  EXPECT_EQ(o["measured"]["sd_pct"], 0.08);
  EXPECT_DOUBLE_EQ(o["sd_deviation"].get<double>(), 0.1 / 0.08 - 1.0);
  EXPECT_EQ(o["constraint_margins"]["time_on_rig_s"]["margin"], 10.0);
  EXPECT_EQ(o["constraint_margins"]["time_on_rig_s"]["min"], nullptr);
  EXPECT_TRUE(o["sensitivity_per_unit"]["sensors.pot_static.trials"].is_null());  // NaN
  EXPECT_EQ(o["budget"]["dominant"], "reference_scale");
  EXPECT_DOUBLE_EQ(o["budget"]["lines"][0]["contribution_pct"].get<double>(), 0.1);
  EXPECT_EQ(j["base"]["variables"].size(), 0u);
  EXPECT_DOUBLE_EQ(j["rms_improvement"].get<double>(), 3.0);
}

TEST(DesignReport, DesignCsvHasARowPerEvaluation) {
  const std::string csv = design_csv(made_result());
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header,
            "index,phase,sensors.pot_static.trials,status,feasible,objective,"
            "combined_uncertainty_pct,expected_rms_error_pct,peak_rate_fraction,swing_s,"
            "time_on_rig_s,arm_mass_kg,swing_beyond_table_deg,bias_pct,violation,reason");
  EXPECT_NE(csv.find("\n0,global,12,ok,1,0.1,0.1,0.5,0.5,0.5,0.5,0.5,0.5,0,0,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n1,base,base,ok,1,0.2,0.2,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace gyrorig::design
