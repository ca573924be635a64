#pragma once
// The steps of an OutputFolder (private to io/), each small enough to test on its own.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gyrorig/io/manifest.hpp"

namespace gyrorig::io::detail {

inline constexpr const char* kStagingPrefix = ".gyrorig-staging-";

// Creates `dir` and any missing parents; returns the folders created, outermost first.
// core::InputError (naming `name`) if it exists and is not a folder or cannot be made.
std::vector<std::filesystem::path> create_folder(const std::filesystem::path& dir,
                                                 const std::string& name);
// Removes the folders created (innermost first) if they are empty.
void remove_created(const std::vector<std::filesystem::path>& created);

// flock(LOCK_EX | LOCK_NB) on the folder itself; InputError if another process holds it.
int lock_folder(const std::filesystem::path& dir, const std::string& name);
void unlock_folder(int& fd);

// Whether a file name is one of gyrorig's temporaries (name.tmp.PID, name.tmp.PID.png).
bool is_temporary_name(const std::string& name);

// Staging folders of killed runs, and temporaries in the folder and in every subfolder the
// manifest lists files in. Called with the lock held, so none of them is in use.
void remove_stale_temporaries(const std::filesystem::path& dir,
                              const std::optional<Manifest>& manifest);

// Every regular file under `staging`, sorted by path, with size and sha256.
std::vector<ManifestFile> staged_files(const std::filesystem::path& staging);

// The folder's manifest after `run` is published: the previous runs named in `superseded`
// dropped (their files not written again go to `removed`), files written again taken from
// the runs that had them, `run` appended.
Manifest next_manifest(const std::optional<Manifest>& previous, const ManifestRun& run,
                       const std::vector<std::string>& superseded,
                       std::vector<std::string>& removed);

// Renames every staged file over its place in `dir`, making subfolders as needed.
void move_into_place(const std::filesystem::path& staging, const std::filesystem::path& dir,
                     const std::vector<ManifestFile>& files);

// Every staged file's data to disk, before the renames publish them (write_file_atomic leaves
// staged files to this one pass).
void sync_staged(const std::filesystem::path& staging, const std::vector<ManifestFile>& files);

// `dir` and every folder under it that a file was renamed into: their new names to disk,
// before the manifest that lists them is written.
void sync_folders(const std::filesystem::path& dir, const std::vector<ManifestFile>& files);

// The parent of each folder the run created: the folder's own name to disk.
void sync_created(const std::vector<std::filesystem::path>& created);

// Removes dir/path if present, then its parent folders up to `dir` that are left empty.
void remove_listed(const std::filesystem::path& dir, const std::string& path);

}  // namespace gyrorig::io::detail
