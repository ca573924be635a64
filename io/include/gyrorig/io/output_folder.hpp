#pragma once
// A command's output folder as a transaction. Every file is written into a hidden staging
// folder inside it; publish() moves them into place at once and writes manifest.json last,
// so a folder that has its manifest (and no publishing marker) holds exactly one run's files
// of each command. A run that fails, throws or is interrupted publishes nothing. An exclusive
// lock keeps two runs out of one folder; the next run removes what a killed one left.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gyrorig/io/manifest.hpp"

namespace gyrorig::io {

struct OutputFolderOptions {
  std::string option = "--out";  // how the user named the folder, for messages
  // Commands whose earlier runs this one supersedes: their files are removed unless this run
  // writes them again. The command's own earlier run is always superseded; "*" means every
  // run (a new trial invalidates everything made from the old one).
  std::vector<std::string> supersedes;
};

// Whether `name` is that of a run's staging folder (a run in progress, or one that was
// killed: the next run into the folder removes it).
bool is_staging_folder_name(const std::string& name);

// The journals a batch run keeps in its output folder as cases finish (hidden, beside the
// published files, listed by no manifest): what --resume continues from. Named here, with the
// staging folder, so that whoever checks a published folder knows every file a run keeps.
inline constexpr const char* kSweepJournal = ".gyrorig-sweep-journal.jsonl";
inline constexpr const char* kDatasetJournal = ".gyrorig-dataset-journal.records";
bool is_journal_name(const std::string& name);

class OutputFolder {
 public:
  // Creates `dir` if missing, takes its lock (core::InputError if another run holds it),
  // reads its manifest (InputError if malformed), removes stale staging folders and
  // temporaries of killed runs, and makes an empty staging folder. InputError if the folder
  // cannot be created or written.
  OutputFolder(std::filesystem::path dir, std::string command, OutputFolderOptions options = {});
  // Unpublished: removes the staging folder, and the folder itself if this run created it.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const;
  const std::filesystem::path& staging() const;  // write every output of the run here

  // The manifest the folder had when the run started (nullopt: none).
  const std::optional<Manifest>& previous() const;

  // An identity of an input the run was made from (e.g. "physics_sha256" and its hash).
  void add_input(std::string name, std::string value);

  // Replaces OutputFolderOptions::supersedes (a command may decide after reading previous()).
  void supersede(std::vector<std::string> commands);

  // Moves the staged files into the folder, removes the superseded runs' files that were not
  // written again, and writes manifest.json; returns it. Throws core::Interrupted (nothing
  // published) if a signal arrived, std::runtime_error if a rename fails (the publishing
  // marker then stays, and readers refuse the folder).
  const Manifest& publish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrorig::io
