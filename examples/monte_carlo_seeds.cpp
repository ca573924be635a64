// Seeds of a scene in memory (20 unless a second argument says): the physics runs once, each
// seed redraws the sensors' noise and drift, and each calibration is compared with the
// as-built truth. A scene with an encoder (scenes/paper_idg300_encoder.yaml) also reports
// least squares against the encoder, the same estimator on the second reference. Beside each
// reference: the recording's own Cramer-Rao bound on Kc and every method's efficiency,
// (bound / sd over the seeds)^2. Then every method's mean error, sd, rms and the coverage of its
// 95 % interval; the anharmonic self-calibration, which needs no reference, also says on how
// many seeds it was absent. And the least-squares Kc's uncertainty budget, each line's rms over
// the seeds beside the spread it should explain, and how often Kc +- U holds the truth. With
// the encoder, the least-squares Kc over both references at once and how often they were
// flagged as disagreeing (an honest flag: about 5 % of seeds). Each method's mean standard
// error over its sd and its mean NEES ((error / SE)^2, 1 for an honest SE) say whether its
// interval is as wide as its error. A fourth argument names a CSV file that gets one row per
// seed, reference and method (the error, the standard error, the bound and the rest noise).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "gyrorig/calib/method_scales.hpp"
#include "gyrorig/pipeline/trial.hpp"

namespace {

// The estimate the calibration states for a method's Kc (nullptr for a method it lacks).
const gyrorig::calib::ScaleEstimate* estimate_of(const gyrorig::calib::GyroCalibration& g,
                                                 const std::string& method) {
  return gyrorig::calib::method_scale(g, method);
}

double std_error_of(const gyrorig::calib::GyroCalibration& g, const std::string& method) {
  const auto* e = estimate_of(g, method);
  return e != nullptr ? e->std_error : std::nan("");
}

// Each method's relative errors, and the bound's relative variance, of one reference.
struct Spread {
  std::map<std::string, std::vector<double>> err_pct;
  std::map<std::string, int> covers;  // seeds whose 95 % interval holds the truth
  std::map<std::string, std::vector<double>> se_pct, nees;  // the stated standard error
  std::vector<double> bound_var_pct2;
  int seeds = 0;
  std::map<std::string, std::vector<double>> budget_var_pct2;  // per line, and "combined"
  int budget_covered = 0;

  void add(const std::vector<gyrorig::pipeline::MethodComparison>& methods,
           const gyrorig::calib::GyroCalibration& g) {
    for (const auto& m : methods) {
      err_pct[m.method].push_back(m.relative_error_pct);
      covers[m.method] += m.covers ? 1 : 0;
      const double se = 100.0 * std_error_of(g, m.method) / std::abs(m.scale_V_per_dps);
      se_pct[m.method].push_back(se);
      nees[m.method].push_back(std::pow(m.relative_error_pct / se, 2));
    }
    // The bound on the Kc reported: at zero rate (the default) the line and its cubic's.
    const auto& crb = g.cramer_rao;
    bound_var_pct2.push_back(
        std::pow(100.0 * (crb.reported_at_zero_rate ? crb.zero_rate_kc_sd_rel : crb.kc_sd_rel), 2));
    ++seeds;
    const gyrorig::calib::UncertaintyBudget& b = g.uncertainty_budget;
    const double kc = std::abs(b.kc_V_per_dps);
    for (const auto& l : b.lines)
      budget_var_pct2[l.source].push_back(std::pow(100.0 * l.contribution_V_per_dps / kc, 2));
    budget_var_pct2["combined"].push_back(std::pow(100.0 * b.combined_V_per_dps / kc, 2));
    for (const auto& m : methods) {
      if (m.method == "least_squares" &&
          std::abs(m.relative_error_pct) <= 100.0 * b.expanded_V_per_dps / kc)
        ++budget_covered;
    }
  }
};

double mean_of(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m += v / static_cast<double>(x.size());
  return m;
}

double variance_of(const std::vector<double>& x) {
  const double m = mean_of(x);
  double var = 0.0;
  for (double v : x) var += (v - m) * (v - m) / (static_cast<double>(x.size()) - 1.0);
  return var;
}

void report(const std::string& what, const Spread& s) {
  const std::vector<double>& ls = s.err_pct.at("least_squares");
  double ms = 0.0;
  for (double e : ls) ms += e * e / static_cast<double>(ls.size());
  std::printf(
      "%s: least-squares Kc error against the truth %+.4f %% +- %.4f %% (sd), rms %.4f %%, "
      "95 %% coverage %.2f\n",
      what.c_str(), mean_of(ls), std::sqrt(variance_of(ls)), std::sqrt(ms),
      s.covers.at("least_squares") / static_cast<double>(ls.size()));
  const double bound_var = mean_of(s.bound_var_pct2);
  std::printf("    Cramer-Rao bound %.5f %% (rms over seeds); efficiency (bound / sd)^2:",
              std::sqrt(bound_var));
  for (const auto& [method, err] : s.err_pct) {
    std::printf(" %s %.3g", method.c_str(), bound_var / variance_of(err));
  }
  std::printf("\n");
  for (const auto& [method, err] : s.err_pct) {
    double mean_square = 0.0;
    for (double e : err) mean_square += e * e / static_cast<double>(err.size());
    const double sd = err.size() > 1 ? std::sqrt(variance_of(err)) : 0.0;
    std::printf(
        "    %-20s mean %+.4f %%, sd %.4f %%, rms %.4f %%, covered %d/%zu; mean SE %.4f %% "
        "(%.2f of the sd), NEES %.2f",
        method.c_str(), mean_of(err), sd, std::sqrt(mean_square), s.covers.at(method), err.size(),
        mean_of(s.se_pct.at(method)), mean_of(s.se_pct.at(method)) / sd,
        mean_of(s.nees.at(method)));
    if (static_cast<int>(err.size()) < s.seeds) {
      std::printf(", absent on %d", s.seeds - static_cast<int>(err.size()));
    }
    std::printf("\n");
  }
  std::printf("    uncertainty budget (rms over seeds, %%):");
  for (const auto& [source, var] : s.budget_var_pct2) {
    if (mean_of(var) > 0.0) std::printf(" %s %.5f", source.c_str(), std::sqrt(mean_of(var)));
  }
  std::printf("\n    Kc +- U (budget) holds the truth %d / %zu\n", s.budget_covered, ls.size());
}

// The least-squares Kc over the pot and the encoder at once: its errors, how often its interval
// holds the truth, and how often the two references were flagged as disagreeing.
struct Combined {
  std::vector<double> err_pct, u_pct, encoder_weight;
  int covers = 0, flagged = 0;

  void add(const gyrorig::calib::CombinedScale& c, double truth) {
    if (!c.absent_reason.empty()) return;
    const gyrorig::calib::Estimate& e = c.kc_V_per_dps;
    err_pct.push_back(100.0 * (e.value - truth) / truth);
    u_pct.push_back(100.0 * e.std_error / std::abs(truth));
    encoder_weight.push_back(c.weights.back());
    covers += e.ci95_lo <= truth && truth <= e.ci95_hi ? 1 : 0;
    flagged += c.consistent ? 0 : 1;
  }

  void report() const {
    if (err_pct.empty()) return;
    double ms = 0.0;
    for (double e : err_pct) ms += e * e / static_cast<double>(err_pct.size());
    std::printf(
        "  every reference at once (least squares): mean %+.4f %%, sd %.4f %%, rms %.4f %%, "
        "stated u %.4f %% (mean), covered %d/%zu; encoder's weight %.3f; references "
        "flagged as disagreeing on %d/%zu\n",
        mean_of(err_pct), std::sqrt(variance_of(err_pct)), std::sqrt(ms), mean_of(u_pct), covers,
        err_pct.size(), mean_of(encoder_weight), flagged, err_pct.size());
  }
};

// One row per method of one seed and reference: what the CSV file (the fourth argument) holds.
void write_rows(std::FILE* csv, int seed, const char* reference,
                const std::vector<gyrorig::pipeline::MethodComparison>& methods,
                const gyrorig::calib::GyroCalibration& g) {
  if (csv == nullptr) return;
  const auto& crb = g.cramer_rao;
  const double bound =
      100.0 * (crb.reported_at_zero_rate ? crb.zero_rate_kc_sd_rel : crb.kc_sd_rel);
  for (const auto& m : methods) {
    const auto* e = estimate_of(g, m.method);
    std::fprintf(csv, "%d,%s,%s,%.9g,%.9g,%.6g,%d,%.9g,%.9g\n", seed, reference, m.method.c_str(),
                 m.relative_error_pct,
                 100.0 * std_error_of(g, m.method) / std::abs(m.scale_V_per_dps),
                 e != nullptr ? e->dof : std::nan(""), m.covers ? 1 : 0, bound, crb.noise_V);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gyrorig;
  try {
    const scene::Scene s = scene::load_scene(argc > 1 ? argv[1] : scene::default_scene_path());
    const int seeds = argc > 2 ? std::atoi(argv[2]) : 20;
    if (seeds < 2 || seeds > 100000) throw core::InputError("seeds: give 2 to 100000");
    // A third argument "line-slope": every Kc the line's slope over the swing instead of the
    // scale at zero rate (the default; "zero-rate-scale" says so explicitly).
    const std::string mode = argc > 3 ? argv[3] : "zero-rate-scale";
    if (mode != "zero-rate-scale" && mode != "line-slope")
      throw core::InputError("third argument: zero-rate-scale (the default) or line-slope");
    const bool zero_rate = mode == "zero-rate-scale";
    std::FILE* csv = argc > 4 ? std::fopen(argv[4], "w") : nullptr;
    if (argc > 4 && csv == nullptr) throw core::InputError(std::string("cannot write ") + argv[4]);
    if (csv != nullptr)
      std::fprintf(csv,
                   "seed,reference,method,error_pct,std_error_pct,dof,covers,bound_pct,noise_V\n");
    const auto physics = pipeline::simulate_physics(s);
    Spread pot, encoder;
    Combined combined;
    for (int seed = 1; seed <= seeds; ++seed) {
      pipeline::TrialOptions o;
      o.physics = physics;
      o.sensor_seed = static_cast<std::uint64_t>(seed);
      o.calibration.seed = static_cast<std::uint64_t>(seed);
      o.calibration.zero_rate_scale = zero_rate;
      const pipeline::TrialResult r = pipeline::run_trial(s, o);
      const pipeline::ChannelComparison& c = r.comparison->channels.front();
      pot.add(c.methods, r.calibration->gyros.front());
      write_rows(csv, seed, "pot", c.methods, r.calibration->gyros.front());
      if (!c.encoder_methods.empty()) {
        encoder.add(c.encoder_methods, r.calibration->encoder->gyros.front());
        write_rows(csv, seed, "encoder", c.encoder_methods, r.calibration->encoder->gyros.front());
      }
      if (!r.calibration->combined.empty())
        combined.add(r.calibration->combined.front(), c.truth_scale_V_per_dps);
    }
    report(s.name + ", " + std::to_string(seeds) + " seeds", pot);
    if (!encoder.err_pct.empty()) report("  against the encoder", encoder);
    combined.report();
    if (csv != nullptr && std::fclose(csv) != 0) throw core::InputError("cannot write the CSV");
    return 0;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "monte_carlo_seeds: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monte_carlo_seeds: failed: %s\n", e.what());
    return 1;
  }
}
