#include "figure_model.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gyrorig/core/units.hpp"
#include "gyrorig/sim/second_order_model.hpp"
#include "plot.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;
using namespace plot;

fs::path write_model_figure(const fs::path& dir, const sim::TruthTrace& trace,
                            const sim::RigConstants& c, double release_deg) {
  constexpr double kDeg = core::kDegPerRad;
  const auto model = sim::second_order_model(c, release_deg / kDeg);
  // The first five swings show the shapes; the difference panel shows the whole drift.
  const double first_s = 5.0 * c.damped_period_s;
  // At most ~4000 points a curve: more is invisible at 1200 px and slows the cairo driver.
  const std::size_t step = std::max<std::size_t>(1, trace.size() / 4000);
  std::vector<double> t_first, sim_first, lin_first, t_all, diff_all;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const double t = trace.t_s[k] - trace.release_t_s;
    if (t < 0.0) continue;
    const double sim_deg = trace.theta_rad[k] * kDeg;
    const double lin_deg = model.theta_rad(t) * kDeg;
    if (t <= first_s) {
      t_first.push_back(t);
      sim_first.push_back(sim_deg);
      lin_first.push_back(lin_deg);
    }
    if (k % step == 0) {
      t_all.push_back(t);
      diff_all.push_back(sim_deg - lin_deg);
    }
  }
  FigureFile file(dir / "fig_model_vs_simbody.png");
  {
    const std::lock_guard<std::mutex> lock(plplot_mutex());
    auto pls = open_png(file.tmp(), 2);
    const double a = std::abs(release_deg);
    frame(*pls, 0.0, first_s, -a * 1.1, a * 1.6, "time since release (s)", "angle θ (°)",
          "Pendulum angle: Simbody (nonlinear, all pivot losses) vs the paper's 2nd-order model");
    pls->col0(kBlue);
    pls->line(static_cast<PLINT>(t_first.size()), t_first.data(), sim_first.data());
    pls->col0(kOrange);
    pls->line(static_cast<PLINT>(t_first.size()), t_first.data(), lin_first.data());
    note(*pls, kBlue, 0, "Simbody");
    note(*pls, kOrange, 1,
         "θ'' + 2ωnξθ' + ωn²θ = 0, ωn = " + fmt("%.4f", model.omega_n_rad_s()) +
             " rad/s, ξ = " + fmt("%.5f", model.zeta()) + " (viscous only)");
    double lo = 0.0, hi = 0.0;
    for (double d : diff_all) {
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    const Range y = padded(lo, hi, 0.2);
    const double t_end = t_all.empty() ? 1.0 : std::max(t_all.back(), 1e-3);
    frame(
        *pls, 0.0, t_end, y.lo, y.hi, "time since release (s)", "Simbody − model (°)",
        "Difference over the whole trial (the period grows with amplitude; the model's does not)");
    pls->col0(kRed);
    pls->line(static_cast<PLINT>(t_all.size()), t_all.data(), diff_all.data());
  }
  return file.commit();
}

}  // namespace gyrorig::app
