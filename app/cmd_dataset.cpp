// gyrorig dataset: a synthetic dataset with exact labels (dataset/spec.hpp), every trial in
// memory on all cores and written in trial order: DIR/dataset.h5 and/or DIR/csv/, and
// DIR/DATASHEET.md, published through io::OutputFolder (manifest.json: every file's sha256).
// `gyrorig dataset verify DIR` recomputes those hashes.
#include <fmt/core.h>

#include <chrono>
#include <filesystem>

#include "commands.hpp"
#include "gyrorig/dataset/build.hpp"
#include "gyrorig/dataset/verify.hpp"
#include "gyrorig/io/output_folder.hpp"
#include "gyrorig/io/sha256.hpp"
#include "progress.hpp"

namespace gyrorig::app {

namespace {

struct DatasetArgs {
  std::string spec, out, format = "hdf5", verify_dir;
  int threads = 0;
  bool no_compress = false;
};

dataset::Format format_of(const std::string& f) {
  if (f == "hdf5") return dataset::Format::kHdf5;
  if (f == "csv") return dataset::Format::kCsv;
  return dataset::Format::kBoth;
}

void run_dataset(const DatasetArgs& args) {
  if (args.spec.empty()) throw InputError("gyrorig dataset: give the dataset spec (SPEC.yaml)");
  if (args.out.empty()) throw InputError("gyrorig dataset: give the output folder with --out");
  // Everything is checked before a trial runs or the folder is touched.
  const dataset::DatasetSpec spec = dataset::read_dataset_spec(args.spec);
  io::OutputFolder out(args.out, "dataset", {"--out", {"*"}});
  out.add_input("spec_sha256", io::sha256_hex(spec.text));
  dataset::BuildOptions o;
  o.threads = args.threads;
  o.format = format_of(args.format);
  o.compress = !args.no_compress;
  o.command = fmt::format("gyrorig dataset {} --out {} --format {}{}", args.spec, args.out,
                          args.format, args.no_compress ? " --no-compress" : "");
  const auto start = std::chrono::steady_clock::now();
  dataset::BuildSummary summary;
  {
    Progress progress("dataset " + spec.name, spec.trials);
    o.progress = [&](std::size_t done) { progress.items_done(done); };
    summary = dataset::build_dataset(spec, out.staging(), o);
  }
  out.publish();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(
      "{} trials ({} failed; train {}, val {}, test {}) in {:.1f} s ({:.2f} trials/s; "
      "trials {:.1f} s, writing {:.1f} s) -> {}\n",
      summary.trials, summary.failed, summary.per_split[0], summary.per_split[1],
      summary.per_split[2], s, static_cast<double>(summary.trials) / s, summary.compute_s,
      summary.write_s, args.out);
}

void run_verify(const std::string& dir) {
  const dataset::VerifyReport r = dataset::verify_folder(dir);
  for (const auto& p : r.problems) fmt::print(stderr, "gyrorig: verify: {}\n", p);
  if (!r.ok()) {
    throw std::runtime_error(fmt::format("{}: {} of {} files differ from manifest.json", dir,
                                         r.problems.size(), r.files));
  }
  fmt::print("{}: {} files, {} bytes, every sha256 as manifest.json says\n", dir, r.files, r.bytes);
}

}  // namespace

void add_dataset_command(CLI::App& app) {
  auto args = std::make_shared<DatasetArgs>();
  auto* cmd = app.add_subcommand(
      "dataset",
      "A synthetic dataset with exact labels: every trial of a dataset spec simulated,\n"
      "recorded and calibrated in memory on all cores; DIR/dataset.h5 (or --format csv),\n"
      "DIR/DATASHEET.md and manifest.json. Layout and Python: docs/datasets.md.");
  cmd->add_option("spec", args->spec, "The dataset spec (YAML)")->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", args->out, "Output folder (created if missing)");
  cmd->add_option("--threads", args->threads, "Threads (0: one per core)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--format", args->format, "hdf5 (default), csv or both")
      ->check(CLI::IsMember({"hdf5", "csv", "both"}));
  cmd->add_flag("--no-compress", args->no_compress,
                "Store the recording and truth columns uncompressed (HDF5)");
  auto* verify = cmd->add_subcommand(
      "verify",
      "Recompute the sha256 of every file manifest.json lists; exit 1 naming any "
      "that differs");
  verify->add_option("dir", args->verify_dir, "The dataset folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->callback([args, verify] {
    if (verify->parsed()) {
      run_verify(args->verify_dir);
    } else {
      run_dataset(*args);
    }
  });
}

}  // namespace gyrorig::app
