#include "output_folder_steps.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <set>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/durable.hpp"
#include "gyrorig/io/sha256.hpp"

namespace gyrorig::io::detail {

namespace fs = std::filesystem;
using core::InputError;

std::vector<fs::path> create_folder(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw InputError(name + ": exists and is not a folder");
    return {};
  }
  std::vector<fs::path> missing;
  for (fs::path p = fs::absolute(dir, ec).lexically_normal(); !p.empty() && !fs::exists(p, ec);
       p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  for (const auto& p : missing) {
    if (!fs::create_directory(p, ec) && ec) {
      remove_created(
          std::vector<fs::path>(missing.begin(), std::find(missing.begin(), missing.end(), p)));
      throw InputError(name + ": cannot create folder " + p.string() + ": " + ec.message());
    }
  }
  return missing;
}

void remove_created(const std::vector<fs::path>& created) {
  std::error_code ec;
  for (auto it = created.rbegin(); it != created.rend(); ++it) {
    if (!fs::is_empty(*it, ec) || ec) return;
    fs::remove(*it, ec);
  }
}

int lock_folder(const fs::path& dir, const std::string& name) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw InputError(name + ": cannot open the folder: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK) {
      throw InputError(name +
                       ": another gyrorig run is writing into this folder; wait for it to "
                       "finish or choose another folder");
    }
    throw InputError(name + ": cannot lock the folder: " + std::strerror(err));
  }
  return fd;
}

void unlock_folder(int& fd) {
  if (fd >= 0) ::close(fd);  // closing the descriptor releases the flock
  fd = -1;
}

bool is_temporary_name(const std::string& name) {
  // write_file_atomic: NAME.tmp.PID; the figures: NAME.tmp.PID.png.
  const auto at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0) return false;
  std::string rest = name.substr(at + 5);
  if (rest.size() > 4 && rest.compare(rest.size() - 4, 4, ".png") == 0)
    rest.resize(rest.size() - 4);
  return !rest.empty() && rest.size() <= 10 &&
         std::all_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; });
}

void remove_stale_temporaries(const fs::path& dir, const std::optional<Manifest>& manifest) {
  std::set<fs::path> folders{dir};
  if (manifest) {
    for (const auto& r : manifest->runs)
      for (const auto& f : r.files)
        for (fs::path p = fs::path(f.path).parent_path(); !p.empty(); p = p.parent_path())
          folders.insert(dir / p);
  }
  std::error_code ec;
  for (const auto& folder : folders) {
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (folder == dir && name.rfind(kStagingPrefix, 0) == 0) {
        std::error_code rm;
        fs::remove_all(it->path(), rm);
      } else if (is_temporary_name(name) && it->is_regular_file(ec)) {
        std::error_code rm;
        fs::remove(it->path(), rm);
      }
    }
    ec.clear();
  }
}

std::vector<ManifestFile> staged_files(const fs::path& staging) {
  std::vector<ManifestFile> out;
  for (const auto& e : fs::recursive_directory_iterator(staging)) {
    if (e.is_directory()) continue;
    if (!e.is_regular_file())
      throw std::runtime_error("not a regular file in the staging folder: " + e.path().string());
    out.push_back({fs::relative(e.path(), staging).generic_string(),
                   static_cast<std::uint64_t>(e.file_size()), sha256_file(e.path())});
  }
  std::sort(out.begin(), out.end(),
            [](const ManifestFile& a, const ManifestFile& b) { return a.path < b.path; });
  return out;
}

Manifest next_manifest(const std::optional<Manifest>& previous, const ManifestRun& run,
                       const std::vector<std::string>& superseded,
                       std::vector<std::string>& removed) {
  std::set<std::string> written;
  for (const auto& f : run.files) written.insert(f.path);
  const bool everything = std::count(superseded.begin(), superseded.end(), "*") > 0;
  Manifest next;
  if (previous) {
    for (ManifestRun r : previous->runs) {
      const bool gone = everything || std::count(superseded.begin(), superseded.end(), r.command);
      std::vector<ManifestFile> kept;
      for (const auto& f : r.files) {
        if (written.count(f.path)) continue;
        if (gone) {
          removed.push_back(f.path);
        } else {
          kept.push_back(f);
        }
      }
      r.files = std::move(kept);
      if (!gone && !r.files.empty()) next.runs.push_back(std::move(r));
    }
  }
  next.runs.push_back(run);
  return next;
}

void move_into_place(const fs::path& staging, const fs::path& dir,
                     const std::vector<ManifestFile>& files) {
  for (const auto& f : files) {
    const fs::path to = dir / f.path;
    std::error_code ec;
    fs::create_directories(to.parent_path(), ec);
    if (!ec) fs::rename(staging / f.path, to, ec);
    if (ec) throw std::runtime_error("cannot publish " + to.string() + ": " + ec.message());
  }
}

void sync_staged(const fs::path& staging, const std::vector<ManifestFile>& files) {
  for (const auto& f : files) sync_path(staging / f.path);
}

void sync_folders(const fs::path& dir, const std::vector<ManifestFile>& files) {
  std::set<fs::path> folders{dir};
  for (const auto& f : files)
    for (fs::path p = fs::path(f.path).parent_path(); !p.empty(); p = p.parent_path())
      folders.insert(dir / p);
  for (const auto& folder : folders) sync_path(folder);
}

void sync_created(const std::vector<fs::path>& created) {
  for (const auto& p : created) sync_path(p.has_parent_path() ? p.parent_path() : ".");
}

void remove_listed(const fs::path& dir, const std::string& path) {
  std::error_code ec;
  fs::remove(dir / path, ec);
  for (fs::path p = fs::path(path).parent_path(); !p.empty(); p = p.parent_path()) {
    if (!fs::is_empty(dir / p, ec) || ec) return;
    fs::remove(dir / p, ec);
  }
}

}  // namespace gyrorig::io::detail
