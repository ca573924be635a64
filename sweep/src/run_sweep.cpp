// Every case of a sweep on the project's thread pool: one case per task, each written to its
// own slot, so the order in which cases finish changes nothing.
#include <mutex>

#include "gyrorig/sweep/engine.hpp"
#include "gyrorig/sweep/parallel.hpp"

namespace gyrorig::sweep {

SweepRun run_sweep(const SweepPlan& plan, const RunOptions& options) {
  SweepRun run;
  run.cases.resize(plan.cases());
  for (std::size_t k = 0; k < run.cases.size(); ++k) run.cases[k].id = plan.case_id(k);
  std::vector<std::size_t> todo = options.only;
  if (options.only.empty()) {
    todo.resize(plan.cases());
    for (std::size_t k = 0; k < todo.size(); ++k) todo[k] = k;
  }
  const std::size_t n = todo.size();
  pipeline::PhysicsCache cache;
  std::atomic<std::size_t> done{0};
  std::atomic<bool> skipped{false};
  std::mutex progress_mutex;
  parallel_indexed(n, options.threads, [&](std::size_t i) {
    if (options.cancel && options.cancel->load()) {
      skipped = true;
      return;
    }
    const std::size_t k = todo[i];
    run.cases[k] = run_case(plan, k, &cache);
    const std::size_t d = ++done;
    const std::lock_guard lock(progress_mutex);
    if (options.on_case) options.on_case(run.cases[k]);
    if (options.progress) options.progress(static_cast<double>(d) / static_cast<double>(n), d);
  });
  run.simulations = cache.simulations();
  run.cancelled = skipped;
  return run;
}

}  // namespace gyrorig::sweep
