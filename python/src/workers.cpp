#include "workers.hpp"

#include <unistd.h>

#include <condition_variable>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace gyrorig::python {

namespace {

class Pool {
 public:
  void post(std::function<void()> job) {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
    // A worker per job waiting, so calls from several Python threads never queue.
    if (idle_ < jobs_.size()) threads_.emplace_back([this] { loop(); });
    wake_.notify_one();
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      ++idle_;
      wake_.wait(lock, [this] { return !jobs_.empty(); });
      --idle_;
      std::function<void()> job = std::move(jobs_.back());
      jobs_.pop_back();
      lock.unlock();
      job();
      job = nullptr;  // its captures released before the worker is idle again
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::function<void()>> jobs_;
  std::vector<std::thread> threads_;
  std::size_t idle_ = 0;
};

// Never destroyed: Python does not unload extension modules, and a worker still running a
// call from a daemon thread at exit must not be joined (a sweep can take minutes) or have its
// pool destroyed under it. The process's exit ends the idle workers. A forked child (Python's
// multiprocessing) has none of its parent's threads: it starts a pool of its own, leaving the
// parent's (whose mutex a parent thread may have held at the fork) untouched. Called with the
// GIL held, which serialises it and which a fork's thread holds too.
Pool& pool() {
  static Pool* p = nullptr;
  static pid_t owner = 0;
  if (p == nullptr || owner != ::getpid()) {
    p = new Pool;
    owner = ::getpid();
  }
  return *p;
}

}  // namespace

void run_on_worker(std::function<void()> job) { pool().post(std::move(job)); }

}  // namespace gyrorig::python
