// 20 seeds of the paper scene in memory: the physics runs once, each seed redraws the
// sensors' noise and drift, and each calibration is compared with the as-built truth.
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "gyrorig/pipeline/trial.hpp"

int main(int argc, char** argv) {
  using namespace gyrorig;
  try {
    const scene::Scene s = scene::load_scene(argc > 1 ? argv[1] : scene::default_scene_path());
    const auto physics = pipeline::simulate_physics(s);
    constexpr int kSeeds = 20;
    std::vector<double> err_pct;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      pipeline::TrialOptions o;
      o.physics = physics;
      o.sensor_seed = static_cast<std::uint64_t>(seed);
      o.calibration.seed = static_cast<std::uint64_t>(seed);
      const pipeline::TrialResult r = pipeline::run_trial(s, o);
      err_pct.push_back(r.comparison->channels.front().method("least_squares")->relative_error_pct);
    }
    double mean = 0.0, var = 0.0;
    for (double e : err_pct) mean += e / kSeeds;
    for (double e : err_pct) var += (e - mean) * (e - mean) / (kSeeds - 1);
    std::printf("%s, %d seeds: least-squares Kc error against the truth %+.4f %% +- %.4f %% (sd)\n",
                s.name.c_str(), kSeeds, mean, std::sqrt(var));
    return 0;
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "monte_carlo_seeds: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monte_carlo_seeds: failed: %s\n", e.what());
    return 1;
  }
}
