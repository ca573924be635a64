// The ranked table, the best point and sensitivity.csv (results.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyrorig/sweep/number_text.hpp"
#include "gyrorig/sweep/results.hpp"
#include "gyrorig/sweep/sensitivity.hpp"

namespace gyrorig::sweep {

namespace {

std::string short_number(double v) {
  if (std::isnan(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The objective channel's least-squares stats: |err| mean, width mean, coverage.
std::vector<std::size_t> headline_stats(const SweepSpec& spec) {
  const auto cols = summary_stat_columns(spec.channels, spec.encoder);
  const std::string& col = spec.objective.column;
  const std::string ch = col.substr(0, col.find('.'));
  // An objective against the encoder heads the report with least squares against it too.
  const std::string encoder = ch + "." + kEncoderPrefix;
  const std::string method =
      col.rfind(encoder, 0) == 0 ? encoder + "least_squares." : ch + ".least_squares.";
  std::vector<std::size_t> idx;
  for (const char* s : {"abs_scale_err_pct_mean", "ci95_width_pct_mean", "coverage"}) {
    const auto it = std::find(cols.begin(), cols.end(), method + s);
    idx.push_back(static_cast<std::size_t>(it - cols.begin()));
  }
  return idx;
}

std::string padded(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows) {
    width.resize(std::max(width.size(), r.size()), 0);
    for (std::size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  }
  std::string out;
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i) line.append(2, ' ');
      line.append(width[i] - r[i].size(), ' ');
      line.append(r[i]);
    }
    out += line + '\n';
  }
  return out;
}

// "the other point", "all 7 other points", "3 of the 7 other points".
std::string of_others(std::size_t n, std::size_t others) {
  if (others == 1) return "the other point";
  if (n == others) return "all " + std::to_string(others) + " other points";
  return std::to_string(n) + " of the " + std::to_string(others) + " other points";
}

// Whether the best point stands out: how many of the others its seeds cannot tell from it.
std::string distinction_line(const SweepSpec& spec, const std::vector<PointSummary>& ranked) {
  std::size_t others = 0, judged = 0, tied = 0;
  for (const auto& p : ranked) {
    if (p.rank == 1 || !std::isfinite(p.objective)) continue;
    ++others;
    judged += std::isfinite(p.diff_to_best.lo);
    tied += p.indistinguishable_from_best();
  }
  if (others == 0) return "";
  const std::string how =
      spec.common_seeds ? "paired over common seeds" : "Welch's, the seeds not common";
  std::string out;
  if (tied > 0) {
    out = "the best is NOT distinguishable from " + of_others(tied, others) +
          ": the 95 % interval of the difference to it (" + how + ") holds 0";
  } else if (judged > 0) {
    out = "the best is distinguishable from " + of_others(judged, others) +
          ": the 95 % interval of the difference to it (" + how + ") excludes 0";
  }
  if (judged < others) {
    out += (out.empty() ? "" : "; ") + of_others(others - judged, others) +
           (others - judged == 1 ? " has" : " have") +
           " too few ok seeds (two needed) to be told from the best";
  }
  return out + "\n";
}

}  // namespace

std::string ranked_table(const SweepPlan& plan, const std::vector<PointSummary>& ranked,
                         std::size_t max_rows) {
  const auto& spec = plan.spec();
  const auto idx = headline_stats(spec);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> h = {"rank", "point"};
  for (const auto& k : plan.design().keys) h.push_back(k);
  h.insert(h.end(),
           {"ok",
            std::string(spec.objective.minimize ? "min " : "max ") +
                (ranks_by_magnitude(spec.objective.column) ? "|" : "") + spec.objective.column +
                (ranks_by_magnitude(spec.objective.column) ? "|" : ""),
            "LS |err| %", "LS ci95 %", "LS covers"});
  rows.push_back(h);
  for (std::size_t r = 0; r < ranked.size() && r < max_rows; ++r) {
    const auto& p = ranked[r];
    std::vector<std::string> row = {std::to_string(p.rank), std::to_string(p.point)};
    for (const auto& v : plan.design().points[p.point]) row.push_back(v);
    row.push_back(std::to_string(p.ok) + "/" + std::to_string(p.ok + p.failed));
    row.push_back(short_number(p.objective));
    for (auto i : idx) row.push_back(i < p.stats.size() ? short_number(p.stats[i]) : "-");
    rows.push_back(row);
  }
  std::string out = padded(rows);
  if (ranked.size() > max_rows) {
    out.append("(").append(std::to_string(ranked.size() - max_rows));
    out.append(" more points in summary.csv)\n");
  }
  return out;
}

std::string best_point(const SweepPlan& plan, const std::vector<PointSummary>& ranked,
                       const std::function<std::string(const std::string&)>& shown) {
  if (ranked.empty() || std::isnan(ranked.front().objective)) {
    return "no design point has a value of the objective (every case failed)\n";
  }
  const auto& p = ranked.front();
  std::string out = "best point " + std::to_string(p.point) + ":";
  const auto& keys = plan.design().keys;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string& value = plan.design().points[p.point][k];
    out += " " + keys[k] + "=" + (shown ? shown(value) : value);
  }
  if (keys.empty()) out += " (the base scene)";
  out += "; " + plan.spec().objective.column + " " + short_number(p.objective) + " over " +
         std::to_string(p.ok) + " seeds";
  if (std::isfinite(p.objective_ci95.lo)) {
    out += " (95 % interval " + short_number(p.objective_ci95.lo) + " ... " +
           short_number(p.objective_ci95.hi) + ")";
  }
  return out + "\n" + distinction_line(plan.spec(), ranked);
}

namespace {

// Each sample row's objective for grid combination g, in sample order.
std::vector<double> sample_outputs(const SweepPlan& plan, const std::vector<PointSummary>& ranked,
                                   std::size_t g) {
  std::vector<double> by_point(plan.design().points.size(), kNoValue);
  for (const auto& p : ranked) by_point[p.point] = p.objective;
  std::vector<double> y;
  for (std::size_t s = 0; s < plan.design().sample_points; ++s) {
    y.push_back(by_point[plan.design().point(s, g)]);
  }
  return y;
}

}  // namespace

std::string sensitivity_csv(const SweepPlan& plan, const std::vector<PointSummary>& ranked) {
  const auto& spec = plan.spec();
  const auto method = spec.sample.method;
  if (method != SampleMethod::kSobol && method != SampleMethod::kMorris) return "";
  const auto& design = plan.design();
  const std::size_t d = spec.sample.params.size();
  const auto cell = [](double v) { return std::isnan(v) ? std::string() : number_text(v); };
  std::string out;
  for (const auto& k : spec.grid) out += csv_field(k.key) + ",";
  out += method == SampleMethod::kSobol ? "metric,parameter,S1,S1_lo,S1_hi,ST,ST_lo,ST_hi\n"
                                        : "metric,parameter,mu,mu_star,sigma,effects\n";
  for (std::size_t g = 0; g < design.grid_points; ++g) {
    const auto y = sample_outputs(plan, ranked, g);
    std::string prefix;
    for (std::size_t k = 0; k < spec.grid.size(); ++k) {
      prefix += csv_field(design.points[design.point(0, g)][k]) + ",";
    }
    prefix += csv_field(spec.objective.column) + ",";
    if (method == SampleMethod::kSobol) {
      const SobolIndices s = sobol_indices(y, spec.sample.count, d, 1000, spec.sample.seed);
      for (std::size_t i = 0; i < d; ++i) {
        const auto &f = s.first_order[i], &t = s.total[i];
        out += prefix + csv_field(spec.sample.params[i].key) + "," + cell(f.value) + "," +
               cell(f.ci95_lo) + "," + cell(f.ci95_hi) + "," + cell(t.value) + "," +
               cell(t.ci95_lo) + "," + cell(t.ci95_hi) + "\n";
      }
    } else {
      const auto m = morris_indices(*design.morris, y);
      for (std::size_t i = 0; i < d; ++i) {
        out += prefix + csv_field(spec.sample.params[i].key) + "," + cell(m[i].mu) + "," +
               cell(m[i].mu_star) + "," + cell(m[i].sigma) + "," + std::to_string(m[i].effects) +
               "\n";
      }
    }
  }
  return out;
}

}  // namespace gyrorig::sweep
