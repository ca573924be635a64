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

struct Bars {
  std::vector<double> trial, ppm, lo, hi;
};

// Each position-mode trial's scale in ppm of the combined one, grouped by its session, with
// bars of k = 2 on its own fit error (the combined value's U also carries the repeats' spread).
std::vector<Bars> position_bars(const campaign::GyroFigures& g,
                                const std::vector<campaign::TrialOutcome>& outcomes, Extent& ppm) {
  const double to_ppm = 1e6 / g.position_scale_V_per_dps.value;
  std::vector<Bars> bars(g.position_sessions.size());
  double n = 0.0;
  for (const auto& t : outcomes) {
    if (!t.turns || t.turns->channel != g.channel) continue;
    const auto at = std::find(g.position_sessions.begin(), g.position_sessions.end(), t.id.session);
    Bars& b = bars[static_cast<std::size_t>(at - g.position_sessions.begin())];
    const double y = (t.turns->own_scale_V_per_dps - g.position_scale_V_per_dps.value) * to_ppm;
    const double e = 2.0 * t.turns->fit.scale_V_per_dps.std_error * std::abs(to_ppm);
    b.trial.push_back(n += 1.0);
    b.ppm.push_back(y);
    b.lo.push_back(y - e);
    b.hi.push_back(y + e);
    ppm.add({y - e, y + e});
  }
  return bars;
}

// The position method's figure: one point per trial, the combined scale's expanded band and,
// as the campaign is simulated, the as-built scale the method would find without noise.
fs::path position_figure(const fs::path& dir, const campaign::CampaignSpec& spec,
                         const campaign::GyroFigures& g,
                         const std::vector<campaign::TrialOutcome>& outcomes) {
  const campaign::Combined& k = g.position_scale_V_per_dps;
  const double to_ppm = 1e6 / k.value;
  Extent yr;
  const std::vector<Bars> bars = position_bars(g, outcomes, yr);
  const double band = k.expanded() * std::abs(to_ppm);
  const double truth = (g.truth_position_scale_V_per_dps - k.value) * to_ppm;
  yr.add({-band, band, truth});
  const int colours[] = {kBlue, kRed, kOrange, kPurple, kGrey};
  const int symbols[] = {2, 5, 17, 4, 13};
  FigureFile file(dir / ("campaign_" + g.channel + "_position.png"));
  {
    auto pls = open_png(file.tmp(), 1);
    const Range x = padded(0.5, static_cast<double>(k.count) + 0.5);
    const Range y = padded(yr.lo, yr.hi, 0.12 * static_cast<double>(bars.size() + 4));
    const std::string title = g.channel + ": the position method's scale, trial by trial";
    frame(*pls, x.lo, x.hi, y.lo, y.hi, "trial (the campaign's order)",
          "scale against the combined one (ppm)", title.c_str());
    std::vector<double> lx{x.lo, x.hi}, zero{0.0, 0.0}, up{band, band}, down{-band, -band};
    pls->col0(kInk);
    pls->line(2, lx.data(), zero.data());
    pls->lsty(2);
    pls->line(2, lx.data(), up.data());
    pls->line(2, lx.data(), down.data());
    std::vector<double> at_truth{truth, truth};
    pls->lsty(3);
    pls->col0(kGreen);
    pls->line(2, lx.data(), at_truth.data());
    pls->lsty(1);
    for (std::size_t i = 0; i < bars.size(); ++i) {
      const auto m = static_cast<PLINT>(bars[i].trial.size());
      pls->col0(colours[i % 5]);
      pls->erry(m, bars[i].trial.data(), bars[i].lo.data(), bars[i].hi.data());
      pls->poin(m, bars[i].trial.data(), bars[i].ppm.data(), symbols[i % 5]);
      note(*pls, colours[i % 5], static_cast<double>(i),
           "session " + spec.sessions[g.position_sessions[i]].name);
    }
    const auto below = static_cast<double>(bars.size());
    note(*pls, kInk, below, "bars: ± 2 × each trial's fit error (white noise only)");
    note(*pls, kInk, below + 1.0, "combined K = " + fmt("%.7g", k.value) + " V/(°/s)");
    note(*pls, kInk, below + 2.0,
         "dashed: its ± U, " + fmt("%.3g", band) + " ppm (k = " + fmt("%.3g", k.coverage_factor()) +
             ")");
    note(*pls, kGreen, below + 3.0, "green: as built, " + fmt("%+.1f", truth) + " ppm");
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
    if (g.position_scale_V_per_dps.count > 0)
      out.push_back(position_figure(dir, spec, g, outcomes));
  }
  return out;
}

}  // namespace gyrorig::app
