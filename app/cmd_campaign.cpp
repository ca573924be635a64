// gyrorig campaign: a calibration campaign (the campaign file: campaign/campaign_file.hpp)
// run in memory on all cores and combined per gyro axis into a certificate.
#include <memory>

#include "campaign_stage.hpp"
#include "commands.hpp"

namespace gyrorig::app {

void add_campaign_command(CLI::App& app) {
  struct Args {
    std::string file;
    CampaignCommandOptions run;
    bool no_figures = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "campaign",
      "A calibration campaign: every session of a campaign file (the rate table at its\n"
      "mountings, the pendulum at its release angles, each repeated) simulated, recorded and\n"
      "calibrated in memory, then combined per gyro axis. Publishes DIR/campaign.json (the\n"
      "file as read, every trial's fits), DIR/certificate.json (device, procedure, reference,\n"
      "results with expanded uncertainties at 95.45 %, and against the truth), "
      "DIR/certificate.html\n"
      "and the figures DIR/campaign_<gyro>.png. Keys: scenes/campaigns/README.md; "
      "docs/campaigns.md.");
  cmd->add_option("campaign", args->file, "The campaign file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->run.out, "Output folder (created if missing)")->required();
  cmd->add_option("--threads", args->run.threads, "Threads (0: one per core)")
      ->check(whole_number_validator(0, 1024));
  cmd->add_option("--seed", args->run.seed, "The campaign's seed instead of the file's")
      ->check(seed_validator());
  cmd->add_flag("--no-figures", args->no_figures, "No PNG figures or certificate.html");
  cmd->callback([args] {
    args->run.figures = !args->no_figures;
    run_campaign_command(args->file, args->run);
  });
}

}  // namespace gyrorig::app
