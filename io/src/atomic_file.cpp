#include "gyrorig/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/durable.hpp"
#include "gyrorig/io/output_path.hpp"

namespace gyrorig::io {

namespace {

// The data on disk before the rename gives it its name: after a power cut the name must not
// stand for an empty or partial file. `err` gets the errno of a failure.
bool flushed_to_disk(std::FILE* f, const std::filesystem::path& tmp, int& err) {
  if (std::fflush(f) != 0) {
    err = errno;
    return false;
  }
  err = try_sync_fd(::fileno(f), tmp);
  return err == 0;
}

}  // namespace

void write_all(int fd, std::string_view bytes, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  require_replaceable(path);
  // The pid keeps concurrent writers (threads write distinct paths; processes may share a
  // folder) from sharing a temp name.
  const std::filesystem::path tmp =
      path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(errno));
  }
  // A full disk or a file size limit shows as a short write or a failed close (EFBIG,
  // ENOSPC, EDQUOT): keep the first errno for the message.
  bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  int write_errno = ok ? 0 : errno;
  const bool durable = !in_staging_folder(path);  // a staged file is synced when published
  if (ok && durable) ok = flushed_to_disk(f, tmp, write_errno);
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    const int err = write_errno != 0 ? write_errno : errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(err));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
  }
  if (durable) sync_path(path.has_parent_path() ? path.parent_path() : ".");  // the new name
}

void ensure_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    if (!std::filesystem::is_directory(dir, ec)) {
      throw core::InputError("--out " + dir.string() + ": exists and is not a folder");
    }
    return;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw core::InputError("--out " + dir.string() + ": cannot create folder: " + ec.message());
}

}  // namespace gyrorig::io
