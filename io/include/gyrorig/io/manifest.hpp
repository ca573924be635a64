#pragma once
// manifest.json: what each command's run published into a folder. A file gyrorig wrote is
// listed under the run that wrote it, with its size and sha256; a run lists the hashes of the
// inputs it was made from (the scene, the motion's physics, the files it read), so a later
// command can tell whether two files of one folder belong to the same trial.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gyrorig::io {

struct ManifestFile {
  std::string path;  // relative to the folder, '/'-separated
  std::uint64_t bytes = 0;
  std::string sha256;
};

struct ManifestRun {
  std::string command;  // simulate, calibrate, render, run, ...
  // Named identities of the inputs, in the order the command added them (e.g. scene_sha256,
  // physics_sha256, recording.csv).
  std::vector<std::pair<std::string, std::string>> inputs;
  std::vector<ManifestFile> files;  // sorted by path

  const std::string* input(const std::string& name) const;
  const ManifestFile* file(const std::string& path) const;
};

struct Manifest {
  std::string gyrorig_version;
  std::vector<ManifestRun> runs;  // in the order they were published

  // The run that published `path` (relative, '/'-separated), or null.
  const ManifestRun* run_of(const std::string& path) const;
};

// The manifest's text (deterministic: no times, no process ids, no absolute paths).
std::string manifest_json(const Manifest& manifest);

// DIR/manifest.json, or nullopt when the folder has none. Throws core::InputError, naming the
// file, if it is not a gyrorig manifest.
std::optional<Manifest> read_manifest(const std::filesystem::path& dir);

// Whether `dir` holds the marker of a publish that never finished (io/formats.hpp).
bool publish_interrupted(const std::filesystem::path& dir);

// Refuses (core::InputError naming `option` and the folder) a folder whose last publish was
// interrupted: its files may come from two runs.
void require_complete_folder(const std::filesystem::path& dir, const std::string& option);

}  // namespace gyrorig::io
