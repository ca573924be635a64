#include "sweep_cases.hpp"

#include <fmt/core.h>

#include "commands.hpp"
#include "gyrorig/sweep/case_record.hpp"
#include "progress.hpp"

namespace gyrorig::app {

std::vector<sweep::CaseResult> run_cases(const sweep::SweepPlan& plan,
                                         std::map<std::size_t, sweep::CaseResult> done,
                                         sweep::CaseJournal& journal, const SweepCommandOptions& o,
                                         const sweep::MpiSession* mpi, std::size_t& simulations) {
  std::vector<sweep::CaseResult> all(plan.cases());
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < all.size(); ++k) {
    all[k].id = plan.case_id(k);
    if (auto it = done.find(k); it != done.end()) {
      all[k] = std::move(it->second);
    } else if (!o.shard || o.shard->contains(k)) {
      todo.push_back(k);
    }
  }
  if (!done.empty())
    fmt::print("resuming: {} cases kept from the journal, {} to run\n", done.size(), todo.size());
  if (todo.empty()) return all;
  Progress progress(fmt::format("sweep {}", plan.spec().name), todo.size());
  if (mpi) {
    std::size_t n = 0;
    pipeline::PhysicsCache cache;  // rank 0 works cases itself only when it is alone
    sweep::mpi_farm(
        *mpi, todo,
        [&](std::size_t k) { return sweep::case_record(sweep::run_case(plan, k, &cache)); },
        [&](std::size_t k, const std::string& text) {
          sweep::CaseResult c = sweep::parse_case_record(text, "MPI rank result");
          journal.append(c);
          all[k] = std::move(c);
          progress.items_done(++n);
        });
    return all;
  }
  sweep::RunOptions ro;
  ro.threads = o.threads;
  ro.only = todo;
  ro.on_case = [&](const sweep::CaseResult& c) { journal.append(c); };
  ro.progress = [&](double, std::size_t finished) { progress.items_done(finished); };
  sweep::SweepRun run = sweep::run_sweep(plan, ro);
  simulations = run.simulations;
  for (const std::size_t k : todo) all[k] = std::move(run.cases[k]);
  return all;
}

}  // namespace gyrorig::app
