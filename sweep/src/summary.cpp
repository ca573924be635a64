#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyrorig/sweep/number_text.hpp"
#include "gyrorig/sweep/results.hpp"

namespace gyrorig::sweep {

namespace {

const char* const kStats[] = {"abs_scale_err_pct_mean", "abs_scale_err_pct_sd",
                              "abs_scale_err_pct_p95",  "scale_err_pct_mean",
                              "ci95_width_pct_mean",    "coverage"};

// Linear interpolation between order statistics (Hyndman and Fan's type 7).
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return kNoValue;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

std::size_t column_index(const std::vector<std::string>& columns, const std::string& name) {
  return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) -
                                  columns.begin());
}

// The point's stats from its ok cases' metric rows.
std::vector<double> point_stats(const std::vector<std::vector<double>>& rows,
                                const std::vector<std::string>& columns,
                                const std::vector<std::string>& channels, bool encoder) {
  std::vector<double> stats;
  for (const auto& ch : channels) {
    for (const auto& m : method_keys(encoder)) {
      const std::string p = ch + "." + m + ".";
      const auto ie = column_index(columns, p + "scale_err_pct");
      const auto iw = column_index(columns, p + "ci95_width_pct");
      const auto ic = column_index(columns, p + "covers");
      std::vector<double> err, abs_err, width, covers;
      for (const auto& r : rows) {
        if (std::isfinite(r[ie])) {
          err.push_back(r[ie]);
          abs_err.push_back(std::abs(r[ie]));
        }
        if (std::isfinite(r[iw])) width.push_back(r[iw]);
        if (std::isfinite(r[ic])) covers.push_back(r[ic]);
      }
      stats.insert(stats.end(),
                   {sample_mean(abs_err), sample_sd(abs_err), percentile(abs_err, 0.95),
                    sample_mean(err), sample_mean(width), sample_mean(covers)});
    }
  }
  return stats;
}

// Each point's objective against the best's (ranked.front()), by seed when they are common.
void compare_with_best(std::vector<PointSummary>& ranked, bool common_seeds) {
  if (ranked.empty()) return;
  const std::vector<double> best = ranked.front().objective_by_seed;
  for (auto& p : ranked) {
    if (p.rank == 1) {
      p.diff_to_best.mean = std::isfinite(p.objective) ? 0.0 : kNoValue;
      continue;
    }
    p.diff_to_best = common_seeds ? paired_difference95(p.objective_by_seed, best)
                                  : welch_difference95(p.objective_by_seed, best);
  }
}

}  // namespace

bool ranks_by_magnitude(const std::string& column) {
  const auto ends = [&](const std::string& s) {
    return column.size() >= s.size() && column.compare(column.size() - s.size(), s.size(), s) == 0;
  };
  return ends("_err_pct") || ends("_err_mV");
}

std::vector<std::string> summary_stat_columns(const std::vector<std::string>& channels,
                                              bool encoder) {
  std::vector<std::string> out;
  for (const auto& ch : channels) {
    for (const auto& m : method_keys(encoder)) {
      for (const char* s : kStats) out.push_back(ch + "." + m + "." + s);
    }
  }
  return out;
}

std::vector<PointSummary> summarize(const SweepPlan& plan, const std::vector<CaseResult>& cases) {
  const auto& spec = plan.spec();
  const auto columns = metric_columns(spec.channels, spec.encoder);
  const auto io = column_index(columns, spec.objective.column);
  const bool magnitude = ranks_by_magnitude(spec.objective.column);
  std::vector<PointSummary> out(plan.design().points.size());
  std::vector<std::vector<std::vector<double>>> rows(out.size());
  for (auto& p : out) p.objective_by_seed.assign(spec.seeds, kNoValue);
  for (const auto& c : cases) {
    PointSummary& p = out[c.id.point];
    if (c.status == core::TrialStatus::kOk) {
      ++p.ok;
      rows[c.id.point].push_back(case_metrics(c, spec.channels, spec.encoder));
      const double v = rows[c.id.point].back()[io];
      p.objective_by_seed.at(c.id.seed) = magnitude ? std::abs(v) : v;
    } else if (c.status != core::TrialStatus::kNotRun) {
      ++p.failed;
    }
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].point = k;
    out[k].objective_ci95 = mean_interval95(out[k].objective_by_seed);
    out[k].objective = out[k].objective_ci95.mean;
    out[k].stats = point_stats(rows[k], columns, spec.channels, spec.encoder);
  }
  const bool minimize = spec.objective.minimize;
  std::stable_sort(out.begin(), out.end(), [&](const PointSummary& a, const PointSummary& b) {
    const bool fa = std::isfinite(a.objective), fb = std::isfinite(b.objective);
    if (fa != fb) return fa;
    if (!fa) return false;
    return minimize ? a.objective < b.objective : a.objective > b.objective;
  });
  for (std::size_t r = 0; r < out.size(); ++r) out[r].rank = r + 1;
  compare_with_best(out, spec.common_seeds);
  return out;
}

std::string summary_csv(const SweepPlan& plan, const std::vector<PointSummary>& ranked) {
  const auto& spec = plan.spec();
  std::vector<std::string> header = {"rank", "point"};
  for (const auto& k : plan.design().keys) header.push_back(k);
  header.insert(header.end(),
                {"cases_ok", "cases_failed",
                 (ranks_by_magnitude(spec.objective.column) ? "mean_abs(" : "mean(") +
                     spec.objective.column + ")",
                 "objective_ci95_lo", "objective_ci95_hi", "diff_to_best", "diff_to_best_ci95_lo",
                 "diff_to_best_ci95_hi", "indistinguishable_from_best"});
  for (const auto& s : summary_stat_columns(spec.channels, spec.encoder)) header.push_back(s);
  std::string out;
  const auto cell = [](double v) { return std::isnan(v) ? std::string() : number_text(v); };
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) out += ',';
    out.append(csv_field(header[i]));
  }
  out += '\n';
  for (const auto& p : ranked) {
    std::vector<std::string> f = {std::to_string(p.rank), std::to_string(p.point)};
    for (const auto& v : plan.design().points[p.point]) f.push_back(csv_field(v));
    const auto& d = p.diff_to_best;
    const bool judged = p.rank > 1 && std::isfinite(d.lo);
    f.insert(f.end(),
             {std::to_string(p.ok), std::to_string(p.failed), cell(p.objective),
              cell(p.objective_ci95.lo), cell(p.objective_ci95.hi), cell(d.mean), cell(d.lo),
              cell(d.hi), judged ? (p.indistinguishable_from_best() ? "1" : "0") : ""});
    for (double v : p.stats) f.push_back(cell(v));
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (i) out += ',';
      out.append(f[i]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace gyrorig::sweep
