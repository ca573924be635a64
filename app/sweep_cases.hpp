#pragma once
// A sweep's cases that are still to run, on this process's threads or across MPI ranks,
// each written to the journal as it finishes (so an interrupted run resumes from there).
#include <cstddef>
#include <map>
#include <vector>

#include "gyrorig/sweep/case_journal.hpp"
#include "gyrorig/sweep/mpi_farm.hpp"
#include "sweep_stage.hpp"

namespace gyrorig::app {

// Every case of the sweep by index: those of `done` as they are, the others of the shard
// run now, the rest "not_run". `simulations` counts the rig simulations made here.
std::vector<sweep::CaseResult> run_cases(const sweep::SweepPlan& plan,
                                         std::map<std::size_t, sweep::CaseResult> done,
                                         sweep::CaseJournal& journal,
                                         const SweepCommandOptions& options,
                                         const sweep::MpiSession* mpi, std::size_t& simulations);

}  // namespace gyrorig::app
