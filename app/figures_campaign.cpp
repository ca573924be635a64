#include "figures_campaign.hpp"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "plot.hpp"

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using namespace plot;

struct Points {
  std::vector<double> rate_dps, out_V, residual_ppm;
};

// A session's steps over its repeats, the rate in the gyro's own sign.
Points session_points(const campaign::CampaignSpec& spec,
                      const std::vector<campaign::TrialOutcome>& outcomes, std::size_t session,
                      const std::string& channel) {
  Points p;
  const double sign = sim::table_axis_sign(spec.sessions[session].mounting);
  for (const auto& t : outcomes) {
    if (t.id.session != session) continue;
    for (const auto& g : t.table) {
      if (g.channel != channel) continue;
      for (const auto& s : g.fit.steps) {
        p.rate_dps.push_back(sign * s.rate_dps);
        p.out_V.push_back(s.mean_V);
        p.residual_ppm.push_back(s.residual_ppm_fs);
      }
    }
  }
  return p;
}

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(const std::vector<double>& v) {
    for (double x : v) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
};

fs::path gyro_figure(const fs::path& dir, const campaign::CampaignSpec& spec,
                     const campaign::GyroFigures& g,
                     const std::vector<campaign::TrialOutcome>& outcomes) {
  std::vector<Points> pts;
  Extent xr, yr, rr;
  for (std::size_t s : g.own_sessions) {
    pts.push_back(session_points(spec, outcomes, s, g.channel));
    xr.add(pts.back().rate_dps);
    yr.add(pts.back().out_V);
    rr.add(pts.back().residual_ppm);
  }
  const int colours[] = {kBlue, kRed, kGreen, kOrange, kPurple, kGrey};
  const int symbols[] = {2, 5, 9, 17, 4, 13};
  FigureFile file(dir / ("campaign_" + g.channel + ".png"));
  {
    auto pls = open_png(file.tmp(), 2);
    const Range x = padded(xr.lo, xr.hi), y = padded(yr.lo, yr.hi, 0.25);
    const std::string title = g.channel + ": output against the rate along its own axis";
    frame(*pls, x.lo, x.hi, y.lo, y.hi, "table rate along the gyro's axis (°/s)", "output (V)",
          title.c_str());
    const campaign::Combined& k = g.combined.scale_V_per_dps;
    const double b = g.combined.bias_V.value;
    std::vector<double> lx{x.lo, x.hi}, ly{k.value * x.lo + b, k.value * x.hi + b};
    pls->col0(kInk);
    pls->line(2, lx.data(), ly.data());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      pls->col0(colours[i % 6]);
      pls->poin(static_cast<PLINT>(pts[i].rate_dps.size()), pts[i].rate_dps.data(),
                pts[i].out_V.data(), symbols[i % 6]);
      note(*pls, colours[i % 6], static_cast<double>(i),
           "mounting " + spec.sessions[g.own_sessions[i]].name);
    }
    note(*pls, kInk, 0,
         "K = " + fmt("%.7g", k.value) + " ± " + fmt("%.2g", k.expanded()) +
             " V/(°/s) (k = " + fmt("%.3g", k.coverage_factor()) + ")",
         true);
    const double span = std::max(std::abs(rr.lo), std::abs(rr.hi));
    const Range r = padded(-span, span);
    frame(*pls, x.lo, x.hi, r.lo, r.hi, "table rate along the gyro's axis (°/s)",
          "residual (ppm of full scale)", "residuals from each trial's line");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      pls->col0(colours[i % 6]);
      pls->poin(static_cast<PLINT>(pts[i].rate_dps.size()), pts[i].rate_dps.data(),
                pts[i].residual_ppm.data(), symbols[i % 6]);
    }
    note(*pls, kInk, 0,
         "nonlinearity (the cubic's) " + fmt("%.0f", g.combined.nonlinearity_ppm_fs.value) + " ± " +
             fmt("%.0f", g.combined.nonlinearity_ppm_fs.expanded()) + " ppm FS",
         true);
  }
  return file.commit();
}

}  // namespace

std::vector<fs::path> write_campaign_figures(const fs::path& dir,
                                             const campaign::CampaignSpec& spec,
                                             const campaign::CampaignFigures& figures,
                                             const std::vector<campaign::TrialOutcome>& outcomes) {
  const std::lock_guard<std::mutex> lock(plplot_mutex());
  std::vector<fs::path> out;
  for (const auto& g : figures.table) {
    if (!g.combined.trials.empty()) out.push_back(gyro_figure(dir, spec, g, outcomes));
  }
  return out;
}

}  // namespace gyrorig::app
