#include "gyrorig/validate/criteria.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "gyrorig/calib/distributions.hpp"
#include "gyrorig/calib/stats.hpp"
#include "gyrorig/core/outcomes.hpp"
#include "gyrorig/sweep/results.hpp"

namespace gyrorig::validate {

std::string to_string(CriterionKind k) {
  switch (k) {
    case CriterionKind::kAbsMax:
      return "abs_max";
    case CriterionKind::kMax:
      return "max";
    case CriterionKind::kMin:
      return "min";
    case CriterionKind::kRateMin:
      return "rate_min";
    case CriterionKind::kNees:
      return "chi2_band";
    case CriterionKind::kPolarity:
      return "polarity";
    case CriterionKind::kVerdict:
      return "verdict";
  }
  return "?";
}

std::string Criterion::label() const {
  if (kind == CriterionKind::kPolarity || kind == CriterionKind::kVerdict) return metric;
  return metric + " " + to_string(kind);
}

std::string short_number(double v) { return fmt::format("{:.4g}", v); }

NeesBand nees_band(std::size_t seeds, double p) {
  const double n = static_cast<double>(seeds);
  return {calib::chi_square_quantile(0.5 * (1.0 - p), n) / n,
          calib::chi_square_quantile(0.5 * (1.0 + p), n) / n};
}

double nees_of(const pipeline::MethodComparison& m) {
  const double sigma = 0.5 * (m.ci95_hi_V_per_dps - m.ci95_lo_V_per_dps) / calib::kZ95;
  if (!(sigma > 0.0)) return std::numeric_limits<double>::infinity();
  const double z = m.error_V_per_dps / sigma;
  return z * z;
}

namespace {

// The not-ok seeds, as a reason ("" when every seed finished).
std::string unfinished(const std::vector<sweep::CaseResult>& seeds) {
  std::size_t bad = 0;
  std::string first;
  for (const auto& s : seeds) {
    if (s.status == core::TrialStatus::kOk) continue;
    if (bad++ == 0)
      first =
          "seed " + std::to_string(s.id.seed) + ": " + core::to_string(s.status) + ": " + s.reason;
  }
  if (bad == 0) return {};
  return fmt::format("{} of {} seeds did not finish ({})", bad, seeds.size(), first);
}

// The per-seed values of a numeric metric (NaN where the case lacks it).
std::vector<double> metric_values(const std::string& metric,
                                  const std::vector<sweep::CaseResult>& seeds,
                                  const std::string& channel) {
  // Every column a case can have, encoder's included: the metric is found by its name.
  const auto columns = sweep::metric_columns({channel}, true);
  std::size_t col = columns.size();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == metric || columns[i] == channel + "." + metric) col = i;
  }
  std::vector<double> v;
  for (const auto& s : seeds) {
    const auto m = sweep::case_metrics(s, {channel}, true);
    v.push_back(col < m.size() ? m[col] : sweep::kNoValue);
  }
  return v;
}

std::string values_text(const std::vector<double>& v) {
  std::string out;
  for (double x : v) {
    if (!out.empty()) out += ' ';
    out += short_number(x);
  }
  return "per seed: " + out;
}

CriterionResult judge_numeric(const Criterion& c, const std::vector<double>& v) {
  CriterionResult r;
  r.detail = values_text(v);
  if (std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); })) {
    r.measured = "n/a";
    r.limit = to_string(c.kind) + " " + short_number(c.limit);
    r.detail = "a seed has no value of " + c.metric + "; " + r.detail;
    return r;
  }
  double measured = 0.0;
  switch (c.kind) {
    case CriterionKind::kAbsMax:
      for (double x : v) measured = std::max(measured, std::abs(x));
      r.pass = measured <= c.limit;
      r.limit = "|x| <= " + short_number(c.limit);
      break;
    case CriterionKind::kMax:
      measured = *std::max_element(v.begin(), v.end());
      r.pass = measured <= c.limit;
      r.limit = "<= " + short_number(c.limit);
      break;
    case CriterionKind::kMin:
      measured = *std::min_element(v.begin(), v.end());
      r.pass = measured >= c.limit;
      r.limit = ">= " + short_number(c.limit);
      break;
    default:  // kRateMin
      for (double x : v) measured += x / static_cast<double>(v.size());
      r.pass = measured >= c.limit;
      r.limit = "rate >= " + short_number(c.limit);
      break;
  }
  r.measured = short_number(measured);
  return r;
}

CriterionResult judge_nees(const Criterion& c, const std::vector<sweep::CaseResult>& seeds,
                           const std::string& channel) {
  const std::string method = c.metric.substr(0, c.metric.size() - 5);  // without ".nees"
  CriterionResult r;
  std::vector<double> per_seed;
  double sum = 0.0;
  for (const auto& s : seeds) {
    const pipeline::MethodComparison* m = nullptr;
    for (const auto& ch : s.channels) {
      if (ch.channel == channel) m = sweep::find_method(&ch, method);
    }
    per_seed.push_back(m ? nees_of(*m) : sweep::kNoValue);
    sum += per_seed.back();
  }
  const NeesBand band = nees_band(seeds.size(), c.limit);
  const double mean = sum / static_cast<double>(seeds.size());
  r.measured = short_number(mean);
  r.limit = "in [" + short_number(band.lo) + ", " + short_number(band.hi) + "]";
  r.pass = mean >= band.lo && mean <= band.hi;  // false for NaN
  r.detail = "mean NEES over " + std::to_string(seeds.size()) + " seeds; " + values_text(per_seed);
  return r;
}

CriterionResult judge_word(const Criterion& c, const std::vector<sweep::CaseResult>& seeds,
                           const std::string& channel) {
  CriterionResult r;
  std::size_t match = 0;
  std::string words;
  for (const auto& s : seeds) {
    std::string w = "none";
    for (const auto& ch : s.channels) {
      if (ch.channel != channel) continue;
      w = c.kind == CriterionKind::kPolarity ? core::to_string(ch.polarity)
                                             : core::to_string(ch.verdict);
    }
    match += w == c.expected;
    if (!words.empty()) words += ' ';
    words += w;
  }
  r.measured = fmt::format("{}/{} {}", match, seeds.size(), c.expected);
  r.limit = "every seed " + c.expected;
  r.pass = match == seeds.size();
  r.detail = "per seed: " + words;
  return r;
}

}  // namespace

CriterionResult judge(const Criterion& c, const std::vector<sweep::CaseResult>& seeds,
                      const std::string& channel) {
  CriterionResult r;
  if (const std::string why = unfinished(seeds); !why.empty() || seeds.empty()) {
    r.measured = "n/a";
    r.limit = c.label();
    r.detail = seeds.empty() ? "no seeds ran" : why;
  } else if (c.kind == CriterionKind::kNees) {
    r = judge_nees(c, seeds, channel);
  } else if (c.kind == CriterionKind::kPolarity || c.kind == CriterionKind::kVerdict) {
    r = judge_word(c, seeds, channel);
  } else {
    r = judge_numeric(c, metric_values(c.metric, seeds, channel));
  }
  r.label = c.label();
  return r;
}

}  // namespace gyrorig::validate
