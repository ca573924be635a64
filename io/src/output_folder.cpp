#include "gyrorig/io/output_folder.hpp"

#include <unistd.h>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/interrupt.hpp"
#include "gyrorig/core/version.hpp"
#include "gyrorig/io/atomic_file.hpp"
#include "gyrorig/io/durable.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/output_path.hpp"
#include "output_folder_steps.hpp"

namespace gyrorig::io {

namespace fs = std::filesystem;
using core::InputError;

struct OutputFolder::Impl {
  fs::path dir, staging;
  std::string command;
  OutputFolderOptions options;
  std::vector<fs::path> created;  // folders this run created, outermost first
  int lock_fd = -1;
  std::optional<Manifest> previous;
  std::vector<std::pair<std::string, std::string>> inputs;
  Manifest published;
  bool done = false;
};

bool is_staging_folder_name(const std::string& name) {
  return name.rfind(detail::kStagingPrefix, 0) == 0;
}

bool is_journal_name(const std::string& name) {
  return name == kSweepJournal || name == kDatasetJournal;
}

OutputFolder::OutputFolder(fs::path dir, std::string command, OutputFolderOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.dir = std::move(dir);
  m.command = std::move(command);
  m.options = std::move(options);
  const std::string name = m.options.option + " " + m.dir.string();
  m.created = detail::create_folder(m.dir, name);
  try {
    m.lock_fd = detail::lock_folder(m.dir, name);
    m.previous = read_manifest(m.dir);
    detail::remove_stale_temporaries(m.dir, m.previous);
    m.staging = m.dir / (std::string(detail::kStagingPrefix) + std::to_string(::getpid()));
    std::error_code ec;
    fs::create_directory(m.staging, ec);
    if (ec) throw InputError(name + ": cannot write into the folder: " + ec.message());
  } catch (...) {
    detail::unlock_folder(m.lock_fd);
    detail::remove_created(m.created);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  Impl& m = *impl_;
  std::error_code ec;
  if (!m.staging.empty()) fs::remove_all(m.staging, ec);
  if (!m.done) detail::remove_created(m.created);
  detail::unlock_folder(m.lock_fd);
}

const fs::path& OutputFolder::dir() const { return impl_->dir; }
const fs::path& OutputFolder::staging() const { return impl_->staging; }
const std::optional<Manifest>& OutputFolder::previous() const { return impl_->previous; }

void OutputFolder::add_input(std::string name, std::string value) {
  impl_->inputs.emplace_back(std::move(name), std::move(value));
}

void OutputFolder::supersede(std::vector<std::string> commands) {
  impl_->options.supersedes = std::move(commands);
}

const Manifest& OutputFolder::publish() {
  Impl& m = *impl_;
  if (m.done) throw std::logic_error("OutputFolder::publish called twice");
  core::throw_if_interrupted();
  ManifestRun run;
  run.command = m.command;
  run.inputs = m.inputs;
  run.files = detail::staged_files(m.staging);
  for (const auto& f : run.files) require_replaceable(m.dir / f.path);  // before the marker
  std::vector<std::string> superseded = m.options.supersedes;
  superseded.push_back(m.command);
  std::vector<std::string> removed;
  Manifest next = detail::next_manifest(m.previous, run, superseded, removed);
  next.gyrorig_version = core::kVersion;

  // Durable in order: the files' data, the marker, the files' names, then the manifest
  // (write_file_atomic syncs it and its folder), so a power cut never leaves a manifest
  // listing a file that is not on disk.
  detail::sync_staged(m.staging, run.files);
  write_file_atomic(m.dir / kPublishingMarker, m.command + "\n");
  std::error_code ec;
  fs::remove(m.dir / kManifestJson, ec);
  if (ec) throw std::runtime_error("cannot remove " + (m.dir / kManifestJson).string());
  detail::move_into_place(m.staging, m.dir, run.files);
  for (const auto& p : removed) detail::remove_listed(m.dir, p);
  detail::sync_folders(m.dir, run.files);
  write_file_atomic(m.dir / kManifestJson, manifest_json(next));
  fs::remove(m.dir / kPublishingMarker, ec);
  if (ec) throw std::runtime_error("cannot remove " + (m.dir / kPublishingMarker).string());
  sync_path(m.dir);
  detail::sync_created(m.created);
  m.published = std::move(next);
  m.done = true;
  return m.published;
}

}  // namespace gyrorig::io
