#pragma once
// The threads long calls run on (released.hpp), kept between calls. A thread started per call
// begins each trial in a fresh thread whose memory (its malloc arena) the trial's large
// buffers have to fault in again; kept threads keep theirs warm (docs/performance.md, "From
// Python"). A call takes an idle worker or starts one, so calls from several Python threads
// still run at once; the workers live as long as the process.
#include <functional>

namespace gyrorig::python {

// Runs `job` on a worker thread and returns at once; the job must not throw. Call it with
// the GIL held.
void run_on_worker(std::function<void()> job);

}  // namespace gyrorig::python
