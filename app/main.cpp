#include <cstdio>
#include <cstdlib>

#include "commands.hpp"
#include "gyrorig/core/allocator.hpp"
#include "gyrorig/dataset/hdf5_writer.hpp"

int main(int argc, char** argv) {
  // Before any work: a sweep's trials otherwise fault their freed megabyte buffers in again,
  // a quarter of its CPU (docs/performance.md). Refused only by a libc without mallopt.
  gyrorig::core::keep_freed_buffers_for_reuse();
  const int status = gyrorig::app::run_cli(argc, argv);
  // A dataset.h5 whose close failed (a full disk): its error is reported and nothing was
  // published, but HDF5's exit handler would crash on the file left in its tables. Every
  // output is written and closed by now; only the exit handlers are skipped.
  if (gyrorig::dataset::hdf5_file_left_open()) {
    std::fflush(nullptr);
    std::_Exit(status);
  }
  return status;
}
