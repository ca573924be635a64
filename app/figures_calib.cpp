#include "figures_calib.hpp"

#include "plot.hpp"

#include <plplot/plstream.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace gyrorig::app {
namespace {

namespace fs = std::filesystem;
using namespace plot;

// How the gyro's output and its Kc are drawn: an analog gyro's in V and mV/(°/s), a digital
// gyro's in its own °/s and (°/s)/(°/s).
struct Units {
  std::string output = "V";
  std::string scale = "mV/(°/s)";
  double factor = 1e3;  // Kc as drawn
  const char* kc_format = "%.4f";
};

Units units_of(const std::string& output_unit) {
  if (output_unit == "dps") return {"°/s", "(°/s)/(°/s)", 1.0, "%.6f"};
  return {};
}

fs::path figure3(const fs::path& dir, const calib::PotStaticTable& t, const calib::PotFit& p) {
  FigureFile file(dir / "fig3_pot_static.png");
  {
    auto pls = open_png(file.tmp(), 1);
    const double a0 = *std::min_element(t.angle_deg.begin(), t.angle_deg.end());
    const double a1 = *std::max_element(t.angle_deg.begin(), t.angle_deg.end());
    const double v0 = *std::min_element(t.pot_V.begin(), t.pot_V.end());
    const double v1 = *std::max_element(t.pot_V.begin(), t.pot_V.end());
    const Range x = padded(a0, a1), y = padded(v0, v1);
    frame(*pls, x.lo, x.hi, y.lo, y.hi, "protractor angle (°)", "potentiometer output (V)",
          "Figure 3: static calibration of the potentiometer");
    // The points, one colour and symbol per trial, with the hold's standard deviation.
    std::map<int, std::vector<std::size_t>> by_trial;
    for (std::size_t i = 0; i < t.trial.size(); ++i) by_trial[t.trial[i]].push_back(i);
    const int colours[] = {kBlue, kRed, kGreen, kOrange, kPurple};
    const int symbols[] = {2, 5, 9, 17, 4};
    int k = 0;
    std::string legend;
    for (const auto& [trial, rows] : by_trial) {
      std::vector<double> xs, ys, lo, hi;
      for (auto i : rows) {
        // Small horizontal offsets keep overlapping trials apart (0.3 deg per trial).
        xs.push_back(t.angle_deg[i] + 0.3 * (k - 2));
        ys.push_back(t.pot_V[i]);
        const double s = t.pot_std_V.empty() ? 0.0 : t.pot_std_V[i];
        lo.push_back(t.pot_V[i] - s);
        hi.push_back(t.pot_V[i] + s);
      }
      pls->col0(colours[k % 5]);
      pls->erry(static_cast<PLINT>(xs.size()), xs.data(), lo.data(), hi.data());
      pls->poin(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), symbols[k % 5]);
      ++k;
    }
    std::vector<double> lx{x.lo, x.hi},
        ly{p.slope_V_per_deg * x.lo + p.offset_V, p.slope_V_per_deg * x.hi + p.offset_V};
    pls->col0(kInk);
    pls->line(2, lx.data(), ly.data());
    note(*pls, kInk, 3,
         "V = " + fmt("%.6f", p.slope_V_per_deg) + " V/° × θ + " + fmt("%.4f", p.offset_V) + " V",
         true);
    note(*pls, kInk, 2,
         "R² = " + fmt("%.6f", p.r2) + ", nonlinearity " + fmt("%.3f", p.nonlinearity_pct_fs) +
             " % FS",
         true);
    note(*pls, kInk, 1, "max std across trials " + fmt("%.6f", p.max_std_V) + " V", true);
    note(*pls, kInk, 0,
         std::to_string(by_trial.size()) + " trials (colours), bars ±1 std of each hold", true);
  }
  return file.commit();
}

// Every `step`-th sample, so a 60 s trace stays a light file and a legible line.
std::vector<double> thin(const Eigen::VectorXd& v, Eigen::Index step, double scale = 1.0) {
  std::vector<double> out;
  for (Eigen::Index i = 0; i < v.size(); i += step) out.push_back(v(i) * scale);
  return out;
}

fs::path figure4(const fs::path& dir, const calib::CalibrationInput& in,
                 const calib::CalibrationResult& r, std::size_t k, const Units& u) {
  const auto& g = r.gyros[k];
  FigureFile file(dir / ("fig4_" + g.name + ".png"));
  {
    auto pls = open_png(file.tmp(), 2);
    const Eigen::Index step = std::max<Eigen::Index>(1, r.t_s.size() / 6000);
    const auto t = thin(r.t_s, step);
    const auto v = thin(in.gyros[k].V, step);
    const auto vf = thin(g.V_filtered, step);
    const auto w = thin(r.omega_dps, step);
    const Range x{r.t_s(0), r.t_s(r.t_s.size() - 1)};
    const Range yv = padded(in.gyros[k].V.minCoeff(), in.gyros[k].V.maxCoeff(), 0.25);
    frame(*pls, x.lo, x.hi, yv.lo, yv.hi, "time (s)", ("gyro output (" + u.output + ")").c_str(),
          ("Figure 4(a): angular speed, gyro " + g.name).c_str());
    pls->col0(kBlue);
    pls->line(static_cast<PLINT>(t.size()), t.data(), v.data());
    pls->col0(kOrange);
    pls->width(0.8);
    pls->line(static_cast<PLINT>(t.size()), t.data(), vf.data());
    pls->width(1.5);
    note(*pls, kBlue, 0, "raw output");
    note(*pls, kOrange, 1,
         "through the ZPLP; ZB = " + fmt("%.4f", g.zero_bias_V.value) + " " + u.output);
    const Range yw = padded(r.omega_dps.minCoeff(), r.omega_dps.maxCoeff(), 0.15);
    frame(*pls, x.lo, x.hi, yw.lo, yw.hi, "time (s)", "pendulum speed (°/s)",
          "Figure 4(b): angular speed, pendulum (potentiometer, differentiated, ZPLP)");
    pls->col0(kRed);
    pls->line(static_cast<PLINT>(t.size()), t.data(), w.data());
    note(*pls, kInk, 0,
         "ZPLP: Kaiser FIR, " + std::to_string(r.zplp.taps) + " taps, pass " +
             fmt("%.1f", r.zplp.cutoff_Hz) + " Hz, stop " + fmt("%.1f", r.zplp.stop_Hz) + " Hz, " +
             fmt("%.0f", r.zplp.attenuation_dB) + " dB, forward-backward");
  }
  return file.commit();
}

fs::path figure5(const fs::path& dir, const calib::CalibrationResult& r, std::size_t k,
                 const Units& u) {
  const auto& g = r.gyros[k];
  FigureFile file(dir / ("fig5_" + g.name + ".png"));
  {
    auto pls = open_png(file.tmp(), 2);
    const auto& h = g.histogram;
    const double mV = u.factor;
    const std::string kc_axis = "Kc (" + u.scale + ")";
    const Range ky{h.edges(0) * mV, h.edges(h.edges.size() - 1) * mV};
    // Headroom above the Kc cloud for the notes.
    const Range ky_top{ky.lo, ky.hi + 0.45 * (ky.hi - ky.lo)};
    std::vector<double> t, kc;
    for (std::size_t j = 0; j < g.pointwise.index.size(); ++j) {
      t.push_back(r.t_s(g.pointwise.index[j]));
      kc.push_back(
          std::clamp(g.pointwise.kc_V_per_dps(static_cast<Eigen::Index>(j)) * mV, ky.lo, ky.hi));
    }
    const Range x{r.t_s(r.swing_begin), r.t_s(r.swing_end - 1)};
    frame(*pls, x.lo, x.hi, ky_top.lo, ky_top.hi, "time (s)", kc_axis.c_str(),
          ("Figure 5(a): scale factor in a trial, " + g.name).c_str());
    pls->col0(kBlue);
    pls->poin(static_cast<PLINT>(t.size()), t.data(), kc.data(), 1);
    auto hline = [&](double y, int colour) {
      std::vector<double> xs{x.lo, x.hi}, ys{y, y};
      pls->col0(colour);
      pls->line(2, xs.data(), ys.data());
    };
    hline(g.histogram_mode.value * mV, kRed);
    hline(g.least_squares.value * mV, kGreen);
    note(*pls, kBlue, 0,
         "Kc(t) = (V - ZB) / ωp where |ωp| > " + fmt("%.0f", g.pointwise.threshold_dps) +
             " °/s (beyond the histogram's range: clipped)");
    note(*pls, kRed, 1, "mode " + fmt(u.kc_format, g.histogram_mode.value * mV));
    note(*pls, kGreen, 2, "least squares " + fmt(u.kc_format, g.least_squares.value * mV));

    // (b) the frequency distribution, as bars.
    const long peak = *std::max_element(h.counts.begin(), h.counts.end());
    const double top = 1.45 * static_cast<double>(peak);
    frame(*pls, ky.lo, ky.hi, 0.0, top, kc_axis.c_str(), "frequency (samples per bin)",
          "Figure 5(b): frequency distribution");
    pls->col0(kBlue);
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
      const double x0 = h.edges(static_cast<Eigen::Index>(b)) * mV,
                   x1 = h.edges(static_cast<Eigen::Index>(b) + 1) * mV;
      const double c = static_cast<double>(h.counts[b]);
      std::vector<double> xs{x0, x0, x1, x1}, ys{0.0, c, c, 0.0};
      pls->col0(kBlue);
      pls->fill(4, xs.data(), ys.data());
      pls->col0(kInk);
      pls->width(0.5);
      pls->line(4, xs.data(), ys.data());
      pls->width(1.5);
    }
    auto vline = [&](double xv, int colour) {
      std::vector<double> xs{xv, xv}, ys{0.0, 1.05 * static_cast<double>(peak)};
      pls->col0(colour);
      pls->width(2.5);
      pls->line(2, xs.data(), ys.data());
      pls->width(1.5);
    };
    vline(g.histogram_mode.value * mV, kRed);
    vline(g.least_squares.value * mV, kGreen);
    note(*pls, kRed, 0,
         "mode " + fmt(u.kc_format, g.histogram_mode.value * mV) + " [" +
             fmt(u.kc_format, g.histogram_mode.ci95_lo * mV) + ", " +
             fmt(u.kc_format, g.histogram_mode.ci95_hi * mV) + "] " + u.scale);
    note(*pls, kGreen, 1, "least squares " + fmt(u.kc_format, g.least_squares.value * mV));
    note(*pls, kInk, 2,
         h.bin_rule + " bins of " + fmt("%.2g", h.bin_width * mV) + " " + u.scale + ", " +
             std::to_string(g.pointwise.kc_V_per_dps.size()) + " samples");
  }
  return file.commit();
}

}  // namespace

std::vector<fs::path> write_calibration_figures(const fs::path& dir,
                                                const calib::CalibrationInput& in,
                                                const calib::CalibrationResult& r,
                                                const std::function<void(double)>& progress,
                                                const std::string& output_unit) {
  const Units u = units_of(output_unit);
  const std::lock_guard<std::mutex> lock(plplot_mutex());
  std::vector<fs::path> out;
  const double total = 1.0 + 2.0 * static_cast<double>(r.gyros.size());
  double done = 0.0;
  auto tick = [&] {
    done += 1.0;
    if (progress) progress(done / total);
  };
  if (in.pot_static) out.push_back(figure3(dir, *in.pot_static, r.pot));
  tick();
  for (std::size_t k = 0; k < r.gyros.size(); ++k) {
    out.push_back(figure4(dir, in, r, k, u));
    tick();
    out.push_back(figure5(dir, r, k, u));
    tick();
  }
  return out;
}

}  // namespace gyrorig::app
