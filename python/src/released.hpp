#pragma once
// Long work with the GIL released, interruptible by Ctrl-C. Python runs its signal handlers
// only in the main thread and only while that thread executes bytecode; a C++ call that just
// computed would keep Ctrl-C waiting until it returned. So the work runs on a kept worker
// thread (workers.hpp) while the calling thread waits in short slices, taking the GIL between them
// to let Python check for signals (PyErr_CheckSignals). On Ctrl-C the work is asked to stop
// (Cancel, which the work polls at its progress points); once it has unwound, KeyboardInterrupt is
// raised. Nothing is written to disk by the module, so nothing is left half written.
#include <chrono>
#include <exception>
#include <future>
#include <memory>
#include <optional>
#include <utility>

#include "common.hpp"
#include "workers.hpp"

namespace gyrorig::python {

template <class Work>
auto run_released(Work&& work) {
  using Result = decltype(work(std::declval<const Cancel&>()));
  Cancel cancel;
  std::optional<Result> result;
  std::exception_ptr failure;
  // The future's shared state outlives both sides, so the worker's last touch of this call
  // (set_value) is safe however soon this frame is gone after it.
  auto finished = std::make_shared<std::promise<void>>();
  std::future<void> done = finished->get_future();
  bool interrupted = false;
  run_on_worker([&, finished] {
    try {
      result.emplace(work(cancel));
    } catch (...) {
      failure = std::current_exception();
    }
    finished->set_value();
  });
  {
    py::gil_scoped_release release;
    while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      if (interrupted) continue;
      py::gil_scoped_acquire acquire;
      // Non-zero: a handler raised (KeyboardInterrupt); its error stays set for below.
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        cancel.requested = true;
      }
    }
  }
  if (interrupted) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace gyrorig::python
