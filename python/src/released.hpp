#pragma once
// Long work with the GIL released, interruptible by Ctrl-C. Python runs its signal handlers
// only in the main thread and only while that thread executes bytecode; a C++ call that just
// computed would keep Ctrl-C waiting until it returned. So the work runs on a helper thread
// while the calling thread waits in short slices, taking the GIL between them to let Python
// check for signals (PyErr_CheckSignals). On Ctrl-C the work is asked to stop (Cancel, which
// the work polls at its progress points); once it has unwound, KeyboardInterrupt is raised.
// Nothing is written to disk by the module, so nothing is left half written.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "common.hpp"

namespace gyrorig::python {

template <class Work>
auto run_released(Work&& work) {
  using Result = decltype(work(std::declval<const Cancel&>()));
  Cancel cancel;
  std::optional<Result> result;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(work(cancel));
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!done) {
      if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        // Non-zero: a handler raised (KeyboardInterrupt); its error stays set for below.
        if (PyErr_CheckSignals() != 0) interrupted = true;
      }
      if (interrupted) cancel.requested = true;
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace gyrorig::python
