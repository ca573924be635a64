#pragma once
// Durability against a power cut: a file's data is synced before the rename that publishes
// it, and its folder after, so a folder whose manifest says "published" never lists a file
// that did not reach the disk (docs/reliability.md). Kept apart from the writers so each
// writer adds one call.
#include <filesystem>
#include <functional>

namespace gyrorig::io {

// fsync(2) of an open file (again after EINTR): 0, or the errno it failed with.
int try_sync_fd(int fd, const std::filesystem::path& path);
// The same, throwing std::runtime_error naming `path` with the system's reason.
void sync_fd(int fd, const std::filesystem::path& path);

// Opens `path` (a file or a folder) read-only and fsyncs it.
void sync_path(const std::filesystem::path& path);

// Whether `path` lies in an OutputFolder's staging folder: its files are synced once, when
// the folder is published, not as each is written.
bool in_staging_folder(const std::filesystem::path& path);

// For tests: called with each path synced, just before its fsync (empty: none).
void observe_syncs(std::function<void(const std::filesystem::path&)> observer);

}  // namespace gyrorig::io
