#pragma once
// app's name for the project's one thread pool, which lives in sweep/ (its engine runs on it).
#include "gyrorig/sweep/parallel.hpp"

namespace gyrorig::app {

using sweep::parallel_indexed;
using sweep::resolve_threads;

}  // namespace gyrorig::app
