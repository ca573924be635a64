#include "figures_validate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gyrorig/sweep/results.hpp"
#include "plot.hpp"

namespace gyrorig::app {
namespace fs = std::filesystem;
using namespace plot;

namespace {

struct MethodSeries {
  std::string method;  // a method_keys() name
  std::string label;
  int colour;
  double x_offset;
  std::vector<double> x, err, lo, hi;
  int covered = 0;
};

// The seeds' errors and intervals in % of the truth, for one method of the case's channel.
void collect(MethodSeries& m, const validate::CaseOutcome& c, const std::string& channel) {
  for (std::size_t s = 0; s < c.seeds.size(); ++s) {
    for (const auto& ch : c.seeds[s].channels) {
      if (ch.channel != channel) continue;
      const auto* e = sweep::find_method(&ch, m.method);
      if (e == nullptr || !(ch.truth_scale_V_per_dps != 0.0)) continue;
      // In % of |truth|, as results.csv's scale_err_pct.
      const double t = ch.truth_scale_V_per_dps, k = 100.0 / std::abs(t);
      m.x.push_back(static_cast<double>(s) + m.x_offset);
      m.err.push_back((e->scale_V_per_dps - t) * k);
      m.lo.push_back((e->ci95_lo_V_per_dps - t) * k);
      m.hi.push_back((e->ci95_hi_V_per_dps - t) * k);
      m.covered += e->covers;
    }
  }
}

// Whether a criterion of the case names a metric under this prefix: a case judged against the
// encoder (encoder.*) is drawn so, and one judged over every reference at once
// (all_references.*) adds that method's intervals.
bool judged_on(const validate::CaseOutcome& c, const char* prefix) {
  return std::any_of(
      c.criteria.begin(), c.criteria.end(),
      [prefix](const validate::CriterionResult& r) { return r.label.rfind(prefix, 0) == 0; });
}

}  // namespace

fs::path case_interval_figure(const fs::path& dir, std::size_t index,
                              const validate::CaseOutcome& c, const std::string& channel) {
  const bool encoder = judged_on(c, sweep::kEncoderPrefix);
  const std::string key = encoder ? sweep::kEncoderPrefix : "";
  const std::string against = encoder ? " (encoder)" : "";
  std::vector<MethodSeries> series = {
      {key + "least_squares", "least squares" + against, kBlue, -0.15, {}, {}, {}, {}, 0},
      {key + "histogram_mode", "histogram mode" + against, kRed, 0.15, {}, {}, {}, {}, 0}};
  if (judged_on(c, sweep::kAllReferencesPrefix)) {
    series.push_back({std::string(sweep::kAllReferencesPrefix) + "least_squares",
                      "least squares (all references)",
                      kGreen,
                      0.0,
                      {},
                      {},
                      {},
                      {},
                      0});
  }
  double lo = 0.0, hi = 0.0;
  for (auto& m : series) {
    collect(m, c, channel);
    for (std::size_t i = 0; i < m.x.size(); ++i) {
      if (std::isfinite(m.lo[i])) lo = std::min(lo, m.lo[i]);
      if (std::isfinite(m.hi[i])) hi = std::max(hi, m.hi[i]);
    }
  }
  FigureFile file(dir / fmt::format("fig_case_{:02d}.png", index + 1));
  {
    std::lock_guard<std::mutex> lock(plplot_mutex());
    auto pls = open_png(file.tmp(), 1);
    const double n = static_cast<double>(c.seeds.size());
    const Range yr = padded(lo, hi, 0.25);
    frame(*pls, -0.7, std::max(1.0, n) - 0.3, yr.lo, yr.hi, "seed", "Kc error, % of the true Kc",
          (c.name + " (" + channel + "): Kc per seed").c_str());
    pls->col0(kGrey);
    pls->join(-0.7, 0.0, std::max(1.0, n) - 0.3, 0.0);
    int line = 0;
    for (auto& m : series) {
      pls->col0(m.colour);
      for (std::size_t i = 0; i < m.x.size(); ++i) {
        if (std::isfinite(m.lo[i]) && std::isfinite(m.hi[i])) {
          pls->join(m.x[i], m.lo[i], m.x[i], m.hi[i]);
        }
      }
      if (!m.x.empty()) {
        pls->poin(static_cast<PLINT>(m.x.size()), m.x.data(), m.err.data(), 17);
      }
      note(*pls, m.colour, line++,
           fmt::format("{}: {} of {} intervals hold the truth", m.label, m.covered, m.x.size()));
    }
    note(*pls, kGrey, line, "dots: the estimates; bars: their 95 % intervals; grey: the truth");
  }
  return file.commit();
}

}  // namespace gyrorig::app
