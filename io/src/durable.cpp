#include "gyrorig/io/durable.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "gyrorig/io/output_folder.hpp"

namespace gyrorig::io {

namespace {

std::mutex g_mutex;
std::function<void(const std::filesystem::path&)> g_observer;

void observe(const std::filesystem::path& path) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_observer) g_observer(path);
}

}  // namespace

int try_sync_fd(int fd, const std::filesystem::path& path) {
  observe(path);
  int rc = 0;
  do {
    rc = ::fsync(fd);
  } while (rc != 0 && errno == EINTR);
  return rc == 0 ? 0 : errno;
}

void sync_fd(int fd, const std::filesystem::path& path) {
  if (const int err = try_sync_fd(fd, path); err != 0)
    throw std::runtime_error("cannot sync " + path.string() + " to disk: " + std::strerror(err));
}

void sync_path(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error("cannot sync " + path.string() + " to disk: " + std::strerror(errno));
  }
  try {
    sync_fd(fd, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

bool in_staging_folder(const std::filesystem::path& path) {
  for (const auto& part : path.parent_path()) {
    if (is_staging_folder_name(part.string())) return true;
  }
  return false;
}

void observe_syncs(std::function<void(const std::filesystem::path&)> observer) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_observer = std::move(observer);
}

}  // namespace gyrorig::io
