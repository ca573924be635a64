#include "campaign_stage.hpp"

#include <fmt/format.h>

#include <mutex>

#include "campaign_json.hpp"
#include "commands.hpp"
#include "figures_campaign.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "progress.hpp"
#include "publish.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<fs::path> input_files(const campaign::CampaignSpec& spec) {
  std::vector<fs::path> files{spec.file};
  for (const auto& s : spec.sessions) {
    if (std::find(files.begin(), files.end(), fs::path(s.scene)) == files.end()) {
      files.emplace_back(s.scene);
    }
  }
  return files;
}

std::vector<campaign::TrialOutcome> run_trials(const campaign::CampaignSpec& spec, int threads) {
  Progress progress("campaign", spec.trials());
  std::mutex mutex;
  campaign::RunOptions ro;
  ro.threads = threads;
  ro.on_done = [&](std::size_t n) {
    const std::lock_guard<std::mutex> lock(mutex);
    progress.items_done(n);
  };
  auto outcomes = campaign::run_campaign(spec, ro);
  progress.done();
  return outcomes;
}

std::string summary(const campaign::CampaignSpec& spec, const campaign::CampaignFigures& f) {
  std::string out = fmt::format("campaign {}: {} trials\n", spec.name, spec.trials());
  for (const auto& g : f.table) {
    if (g.combined.trials.empty()) continue;
    const auto& c = g.combined;
    out += fmt::format(
        "  {}: K {:.7g} +- {:.2g} V/(deg/s) (95.45 %, {:+.0f} ppm from the truth), bias {:.6g} "
        "+- {:.2g} V, nonlinearity {:.0f} +- {:.0f} ppm FS, asymmetry {:.0f} +- {:.0f} ppm, "
        "repeatability {:.1f} ppm\n",
        g.channel, c.scale_V_per_dps.value, c.scale_V_per_dps.expanded(),
        1e6 * (c.scale_V_per_dps.value / c.truth_scale_V_per_dps - 1.0), c.bias_V.value,
        c.bias_V.expanded(), c.nonlinearity_ppm_fs.value, c.nonlinearity_ppm_fs.expanded(),
        c.asymmetry_ppm.value, c.asymmetry_ppm.expanded(), c.repeatability_ppm());
  }
  for (const auto& g : f.table) {
    const auto& k = g.position_scale_V_per_dps;
    if (k.count == 0) continue;
    out += fmt::format(
        "  {}: position method K {:.7g} +- {:.2g} V/(deg/s) (95.45 %, {:+.0f} ppm from the "
        "truth), {} trials\n",
        g.channel, k.value, k.expanded(), 1e6 * (k.value / g.truth_position_scale_V_per_dps - 1.0),
        k.count);
  }
  for (const auto& p : f.pendulum) {
    out += fmt::format("  {} {}: Kc {:.7g} +- {:.2g} V/(deg/s) (95.45 %)\n", p.channel, p.method,
                       p.combined.value, p.combined.expanded());
  }
  return out;
}

}  // namespace

json run_campaign_command(const std::string& file, const CampaignCommandOptions& o) {
  campaign::CampaignSpec spec = campaign::read_campaign_file(file);
  if (o.seed) spec.seed = *o.seed;
  io::OutputFolder out(o.out, "campaign", {"--out", {"*"}});
  add_file_inputs(out, input_files(spec));
  const std::vector<campaign::TrialOutcome> outcomes = run_trials(spec, o.threads);
  const campaign::CampaignFigures figures = campaign::combine_campaign(spec, outcomes);
  const fs::path dir = out.staging();
  io::write_file_atomic(dir / "campaign.json", campaign_json(spec, outcomes).dump(2) + "\n");
  std::vector<std::string> names;
  if (o.figures) {
    for (const auto& f : write_campaign_figures(dir, spec, figures, outcomes)) {
      names.push_back(f.filename().string());
    }
  }
  const json cert = certificate_json(spec, figures, names);
  io::write_file_atomic(dir / "certificate.json", cert.dump(2) + "\n");
  if (o.figures) io::write_file_atomic(dir / "certificate.html", certificate_html(cert, dir));
  out.publish();
  fmt::print("{}", summary(spec, figures));
  return cert;
}

}  // namespace gyrorig::app
