// A case record reads back as the very case: every field, NaN included, so results.csv from a
// journal, a shard or an MPI rank is byte for byte the one the case gives here.
#include "gyrorig/sweep/case_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "gyrorig/core/error.hpp"
#include "gyrorig/pipeline/comparison_fields.hpp"

namespace gyrorig::sweep {
namespace {

CaseResult sample_case() {
  CaseResult c;
  c.id = {7, 3, 1};
  c.status = core::TrialStatus::kOk;
  c.reason = "a \"quoted\", multi\nline reason";
  c.omega_n_rad_s = 4.783300000000001;  // needs all 17 digits
  c.zeta = 0.1 + 0.2;
  c.swing_s = kNoValue;
  c.peak_rate_dps = -1e-300;
  pipeline::ChannelComparison ch;
  ch.channel = "idg300_gyro_y";
  ch.truth_scale_V_per_dps = 0.0019;
  ch.truth_zero_bias_V = 1.5;
  ch.zero_bias_V = 1.4999999999999998;
  ch.zero_bias_error_V = -2.220446049250313e-16;
  ch.verdict = core::Verdict::kOutOfSpec;
  ch.polarity = core::Polarity::kInverted;
  ch.methods.push_back({"least_squares", 0.00188, -2e-5, -1.05, 0.00187, 0.00189, true});
  ch.methods.push_back({"histogram_mode", kNoValue, kNoValue, kNoValue, kNoValue, kNoValue, false});
  c.channels.push_back(ch);
  return c;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(CaseRecord, ReadsBackEveryFieldExactly) {
  const CaseResult c = sample_case();
  const std::string line = case_record(c);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const CaseResult r = parse_case_record(line, "t");
  EXPECT_EQ(r.id.index, 7u);
  EXPECT_EQ(r.id.point, 3u);
  EXPECT_EQ(r.id.seed, 1u);
  EXPECT_EQ(r.status, c.status);
  EXPECT_EQ(r.reason, c.reason);
  EXPECT_TRUE(same(r.omega_n_rad_s, c.omega_n_rad_s));
  EXPECT_TRUE(same(r.zeta, c.zeta));
  EXPECT_TRUE(std::isnan(r.swing_s));
  EXPECT_TRUE(same(r.peak_rate_dps, c.peak_rate_dps));
  ASSERT_EQ(r.channels.size(), 1u);
  const auto& a = r.channels[0];
  const auto& b = c.channels[0];
  EXPECT_EQ(a.channel, b.channel);
  EXPECT_TRUE(same(a.zero_bias_V, b.zero_bias_V));
  EXPECT_TRUE(same(a.zero_bias_error_V, b.zero_bias_error_V));
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.polarity, b.polarity);
  ASSERT_EQ(a.methods.size(), 2u);
  EXPECT_TRUE(same(a.methods[0].ci95_hi_V_per_dps, b.methods[0].ci95_hi_V_per_dps));
  EXPECT_TRUE(a.methods[0].covers);
  EXPECT_TRUE(std::isnan(a.methods[1].scale_V_per_dps));
  EXPECT_FALSE(a.methods[1].covers);
  EXPECT_EQ(case_record(r), line);  // a fixed point: written again, the same bytes
}

TEST(CaseRecord, NamesTheComparisonsFieldsAsPythonAndTheDatasetDo) {
  const auto j = nlohmann::json::parse(case_record(sample_case()));
  std::set<std::string> channel_keys, method_keys;
  for (const auto& [k, v] : j.at("channels").at(0).items()) channel_keys.insert(k);
  for (const auto& [k, v] : j.at("channels").at(0).at("methods").at(0).items())
    method_keys.insert(k);
  std::set<std::string> want_channel{pipeline::kChannelField, pipeline::kVerdictField,
                                     pipeline::kPolarityField, pipeline::kMethodsField};
  for (const auto& f : pipeline::kChannelNumbers) want_channel.insert(f.name);
  std::set<std::string> want_method{pipeline::kMethodField, pipeline::kCoversField};
  for (const auto& f : pipeline::kMethodNumbers) want_method.insert(f.name);
  EXPECT_EQ(channel_keys, want_channel);
  EXPECT_EQ(method_keys, want_method);
  EXPECT_EQ(method_keys.count("scale_V_per_dps"), 1u);
}

// The methods against the encoder, and least squares over every reference at once: each list
// only when it has entries, and read back to the same line.
TEST(CaseRecord, CarriesTheEncodersAndAllReferencesMethodsOnlyWhenThereAreSome) {
  using Methods = std::vector<pipeline::MethodComparison> pipeline::ChannelComparison::*;
  CaseResult c = sample_case();
  for (const auto& [field, member, covers] :
       {std::tuple{pipeline::kEncoderMethodsField,
                   Methods{&pipeline::ChannelComparison::encoder_methods}, true},
        std::tuple{pipeline::kAllReferencesMethodsField,
                   Methods{&pipeline::ChannelComparison::all_references_methods}, false}}) {
    EXPECT_EQ(case_record(c).find(field), std::string::npos) << field;
    (c.channels[0].*member)
        .push_back({"least_squares", 0.0019001, 1e-7, 0.005, 0.00189, 0.00191, covers});
    const std::string line = case_record(c);
    const CaseResult r = parse_case_record(line, "t");
    ASSERT_EQ((r.channels[0].*member).size(), 1u) << field;
    EXPECT_EQ((r.channels[0].*member)[0].scale_V_per_dps, 0.0019001);
    EXPECT_EQ((r.channels[0].*member)[0].covers, covers);
    EXPECT_EQ(case_record(r), line);
  }
}

TEST(CaseRecord, RefusesAStatusThatIsNoFinishedCase) {
  std::string line = case_record(sample_case());
  const auto at = line.find("\"ok\"");
  ASSERT_NE(at, std::string::npos);
  for (const char* word : {"\"not_run\"", "\"maybe\"", "\"OK\""}) {
    std::string bad = line;
    bad.replace(at, 4, word);
    EXPECT_THROW(parse_case_record(bad, "t"), core::InputError) << word;
  }
  line.replace(at, 4, "\"error\"");
  EXPECT_EQ(parse_case_record(line, "t").status, core::TrialStatus::kError);
}

TEST(CaseRecord, RefusesWhatIsNotARecord) {
  const std::string good = case_record(sample_case());
  for (const std::string& bad :
       {std::string("{"), std::string("[]"), std::string("{\"case\": 1}"),
        good.substr(0, good.size() / 2), std::string("{\"case\": -1, \"point\": 0}")}) {
    EXPECT_THROW(parse_case_record(bad, "journal:3"), core::InputError) << bad;
  }
  try {
    parse_case_record("{", "journal:3");
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("journal:3"), std::string::npos);
  }
}

}  // namespace
}  // namespace gyrorig::sweep
